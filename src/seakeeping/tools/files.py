"""Writing result files atomically: a reader (or a killed job) never sees half a file."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def atomic_write(path: str | os.PathLike, write: Callable[[str], None]) -> None:
    """Call ``write(tmp)`` on a temporary file beside ``path``, then rename it over ``path``.

    The parent directory is created if missing; the file gets mode 0644 (``mkstemp`` makes
    0600, which would hide results from the other users of a shared results directory). If
    ``write`` raises, the temporary file is removed and ``path`` is left as it was.

    Parameters
    ----------
    path : the target file
    write : called with the temporary file's name; writes the whole content there
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (:func:`atomic_write`)."""
    atomic_write(path, lambda tmp: Path(tmp).write_bytes(data))


def write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` atomically (:func:`atomic_write`), ``\\n`` line ends kept."""
    atomic_write(path, lambda tmp: Path(tmp).write_text(text, encoding=encoding, newline=""))


def csv_text(frame) -> str:
    """``frame.to_csv(index=False)`` of a pandas DataFrame, the same text, ~2x faster for numbers.

    pandas formats a float column through ``numpy.ndarray.astype(str)`` (NumPy's shortest
    round-trip repr, the same digits as Python's ``repr``) and writes the rows with the ``csv``
    module; here each value is Python's ``repr`` (``str`` for integers and booleans), NaN
    pandas' empty ``na_rep``, rows joined by ``os.linesep`` (pandas' default line end). Any other
    column type, a non-string column name, a name that CSV would quote, or a frame of fewer than
    two columns (the ``csv`` module quotes a row that is one empty field) goes to ``frame.to_csv``
    itself. The sectional coefficient tables (8,200 rows x 7 columns per speed,
    22 MB in the shipped run) were most of their jobs' CPU.
    """
    import math

    names = list(frame.columns)
    if len(names) < 2 or any(not isinstance(n, str) or any(c in n for c in ',"\r\n') or n != n.strip() for n in names):
        return frame.to_csv(index=False)
    columns = []
    for name in names:
        values = frame[name].to_numpy()
        kind = values.dtype.kind
        if kind == "f" and values.dtype.itemsize == 8:
            columns.append(["" if math.isnan(v) else repr(v) for v in values.tolist()])
        elif kind in "iub":
            columns.append(list(map(str, values.tolist())))
        else:
            return frame.to_csv(index=False)
    end = os.linesep
    return end.join([",".join(names), *map(",".join, zip(*columns))]) + end


def write_csv_frame(path: str | os.PathLike, frame) -> None:
    """Write ``frame`` as ``frame.to_csv(path, index=False)`` would (:func:`csv_text`), atomically."""
    write_text(path, csv_text(frame))

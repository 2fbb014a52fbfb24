"""Provenance of a result: which code, which settings and which input files produced it.

Every result file of the pipeline carries (in a JSON sidecar, or inside its JSON) a record::

    {"package": "seakeeping", "version": "0.1.0",
     "git_commit": "19bec0c...", "git_dirty": false,      # null outside a git checkout
     "config_hash": "sha256 of the config entries used",  "config": {...those entries...},
     "inputs": [{"path": "data/offsets/amecrc-01.xlsx", "sha256": "..."}],
     "created_utc": "2026-12-13T13:40:00+00:00", "python": "3.11.9"}

The config hash is the SHA-256 of the entries' canonical JSON (keys sorted, no whitespace), so
it does not depend on the order or comments of the YAML file, only on the values.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import platform
import subprocess
from collections.abc import Iterable, Mapping
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from seakeeping import __version__
from seakeeping.tools.files import write_bytes

logger = logging.getLogger(__name__)

_PACKAGE_DIR = Path(__file__).resolve().parent.parent


def canonical_json(value: Any) -> str:
    """JSON text with sorted keys and no whitespace: equal values give equal text."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=_to_jsonable)


def config_hash(entries: Mapping[str, Any]) -> str:
    """SHA-256 (hex) of the canonical JSON of ``entries`` (a hull's config and the globals it uses)."""
    return hashlib.sha256(canonical_json(entries).encode("utf-8")).hexdigest()


def file_sha256(path: str | os.PathLike, *, chunk: int = 1 << 20) -> str:
    """SHA-256 (hex) of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(chunk), b""):
            digest.update(block)
    return digest.hexdigest()


#: What :func:`source_digest` reads: code, templates, shipped data (not bytecode, editors' files).
_SOURCE_SUFFIXES = frozenset({".py", ".j2", ".csv", ".json", ".yaml", ".yml", ".txt", ".typed"})


def source_digest() -> str:
    """SHA-256 over the package's own files (under ``seakeeping/``: the code, the report templates,
    the shipped data; not bytecode, hidden or editor files), their relative paths included.

    The workflow gives it to every rule as a param (``workflow/rules/common.smk``, rule_params), so
    a result computed by other code (an upgrade, an edited module or template) is out of date for
    Snakemake ("params changed: seakeeping_source") and recomputed, as an edited config value or
    script is. ~100 files, ~1 MB: a few ms, once per Snakemake process.
    """
    digest = hashlib.sha256()
    files = sorted(p for p in _PACKAGE_DIR.rglob("*")
                   if p.is_file() and p.suffix in _SOURCE_SUFFIXES and not p.name.startswith(".")
                   and "__pycache__" not in p.parts)
    for path in files:
        digest.update(path.relative_to(_PACKAGE_DIR).as_posix().encode("utf-8") + b"\0")
        digest.update(path.read_bytes() + b"\0")
    return digest.hexdigest()


def git_state(path: str | os.PathLike | None = None) -> tuple[str | None, bool | None]:
    """(commit, dirty) of the git checkout holding ``path`` (default: this package's source).

    ``dirty`` is True when tracked files under ``path`` differ from the commit. Returns
    ``(None, None)`` when there is no git, no checkout holding tracked files there (e.g. an
    installed wheel) or git fails: provenance must never stop a run.
    """
    where = Path(path) if path is not None else _PACKAGE_DIR

    def git(*args: str) -> subprocess.CompletedProcess:
        # --no-optional-locks: `git status` otherwise takes the index lock to refresh it, and a run
        # killed by the timeout (a loaded machine) leaves index.lock behind, blocking the user's commits
        return subprocess.run(["git", "--no-optional-locks", *args], cwd=where, capture_output=True, text=True,
                              timeout=10)

    try:
        commit = git("rev-parse", "HEAD")
        # The directory must be tracked: a package installed into a venv that happens to sit
        # inside some checkout is not that checkout's code.
        if commit.returncode != 0 or not git("ls-files", "--", ".").stdout.strip():
            return None, None
        status = git("status", "--porcelain", "--untracked-files=no", "--", ".")
    except (OSError, subprocess.SubprocessError) as err:
        logger.debug("no git state for %s: %s", where, err)
        return None, None
    dirty = bool(status.stdout.strip()) if status.returncode == 0 else None
    return commit.stdout.strip(), dirty


def provenance(config: Mapping[str, Any], inputs: Iterable[str | os.PathLike] = (),
               upstream: Iterable[Mapping[str, str]] = ()) -> dict[str, Any]:
    """The provenance record of one result (see the module docstring for its keys).

    Parameters
    ----------
    config : the config entries that produced the result (hashed and stored verbatim)
    inputs : the input files; each is stored with its path as given and its SHA-256
    upstream : ``{"path", "sha256"}`` records of the files the inputs were derived from (the
        ``inputs`` of an input's own provenance), listed first so that a result names its
        original sources (e.g. the offsets behind the geometry job's sections) with checksums
    """
    commit, dirty = git_state()
    return {
        "package": "seakeeping",
        "version": __version__,
        "git_commit": commit,
        "git_dirty": dirty,
        "config_hash": config_hash(config),
        "config": json.loads(canonical_json(config)),
        "inputs": [*({"path": str(r["path"]), "sha256": str(r["sha256"])} for r in upstream),
                   *({"path": str(p), "sha256": file_sha256(p)} for p in inputs)],
        "created_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "python": platform.python_version(),
    }


def write_json(path: str | os.PathLike, payload: Mapping[str, Any]) -> None:
    """Write ``payload`` as indented JSON, atomically (a temporary file renamed into place).

    numpy scalars and arrays, paths and objects with ``as_dict()`` are converted; NaN and
    infinity are written as ``null`` so that every JSON reader accepts the file.
    """
    text = json.dumps(_finite(json.loads(canonical_json(payload))), indent=2, allow_nan=False)
    write_bytes(path, (text + "\n").encode("utf-8"))


def read_json(path: str | os.PathLike) -> dict[str, Any]:
    """Read a JSON file written by :func:`write_json`.

    Raises
    ------
    ValueError naming the file, line and column if it is not valid JSON (e.g. a sidecar cut
    short or edited by hand).
    """
    with open(path, encoding="utf-8") as handle:
        try:
            return json.load(handle)
        except json.JSONDecodeError as err:
            raise ValueError(f"{os.fspath(path)}: line {err.lineno}, column {err.colno}: not valid JSON ({err.msg})") from err


def _to_jsonable(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if hasattr(value, "as_dict"):
        return value.as_dict()
    if isinstance(value, (set, frozenset, tuple)):
        return list(value)
    raise TypeError(f"cannot write {type(value).__name__} to JSON: {value!r}")


def _finite(value: Any) -> Any:
    if isinstance(value, float) and not np.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite(v) for v in value]
    return value

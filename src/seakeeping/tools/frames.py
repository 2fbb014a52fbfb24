"""pandas helpers with no physics.

:func:`without_attrs`: a table's columns without its ``.attrs``. pandas deep-copies a frame's
attrs into every column (Series) it hands out (``frame[name]``, ``frame.loc``, ``iloc``); the
strip-theory tables carry their Diagnostic records there (hundreds of small dicts), so reading a
few columns of them cost more than the arithmetic on the numbers (measured: ~0.01 s for the four
columns of one RAO table read in the reconstruction band). Read the numbers from the view instead.
"""

from __future__ import annotations

import pandas as pd


def without_attrs(frame: pd.DataFrame) -> pd.DataFrame:
    """``frame``'s columns as a new frame with empty ``.attrs``, sharing the data (no copy; under
    pandas' copy-on-write a write to either never shows in the other). ``frame`` is unchanged."""
    return pd.DataFrame(frame, copy=False)

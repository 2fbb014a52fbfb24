"""seakeeping.tools.files.csv_text: the text of pandas' ``to_csv(index=False)``, written faster."""

import numpy as np
import pandas as pd
import pytest

from seakeeping.tools.files import csv_text, write_csv_frame


def awkward_floats(rng, n):
    """Floats whose text is easy to get wrong: every binade from 1e-300 to 1e300, both signs,
    round values, integers beyond 2**53, the switch to exponents at 1e16 and 1e-4, subnormals,
    -0.0, inf and NaN."""
    mags = 10.0 ** rng.uniform(-300, 300, n)
    values = np.concatenate([
        rng.standard_normal(n), mags, -mags, np.round(rng.uniform(-1e4, 1e4, n), 3),
        [0.0, -0.0, 1e16, 9999999999999998.0, 1e-4, 9.999e-5, 1e15, 2.0**53 + 2, 5e-324, 2.2250738585072014e-308,
         np.inf, -np.inf, np.nan, 0.1, 1 / 3, 123456789.123456789],
    ])
    return rng.permutation(values)


def test_the_text_is_pandas_to_the_byte_for_floats_ints_and_booleans():
    rng = np.random.default_rng(20261215)
    values = awkward_floats(rng, 4000)
    frame = pd.DataFrame({
        "section": np.arange(values.size),
        "omega [rad/s]": values,
        "a33 [kg/m]": rng.permutation(values),
        "ok": rng.integers(0, 2, values.size).astype(bool),
        "n": rng.integers(-2**62, 2**62, values.size, dtype=np.int64),
        "u8": rng.integers(0, 255, values.size).astype(np.uint8),
    })
    assert csv_text(frame) == frame.to_csv(index=False)


@pytest.mark.parametrize("frame", [
    pd.DataFrame({"a": [1.0, np.nan]}),                                  # one column: csv quotes an empty row
    pd.DataFrame({"a": [1.5], "b": ["x,y"]}),                            # strings: quoting
    pd.DataFrame({"a,b": [1.0], "c": [2.0]}),                            # a name csv quotes
    pd.DataFrame({"a": np.array([0.1], dtype=np.float32), "b": [1]}),   # float32: pandas' own digits
    pd.DataFrame({0: [1.0], 1: [2.0]}),                                  # names that are not text
    pd.DataFrame({"a": pd.Series([], dtype=float), "b": pd.Series([], dtype=int)}),  # no rows
])
def test_other_frames_get_pandas_own_text(frame):
    assert csv_text(frame) == frame.to_csv(index=False)


def test_write_csv_frame_reads_back_equal(tmp_path):
    frame = pd.DataFrame({"x": [0.1, 2.5e-17, np.nan], "k": [1, 2, 3]})
    write_csv_frame(tmp_path / "t.csv", frame)
    pd.testing.assert_frame_equal(pd.read_csv(tmp_path / "t.csv"), frame)
    assert (tmp_path / "t.csv").read_bytes() == frame.to_csv(index=False).encode()

"""The layers' cheaper code paths give the old paths' results.

layers.cached_selections: the measured rows selected once per data table give the same points.

method_comparison scores every combination of methods against the same measurements; inside
:func:`seakeeping.validation.layers.cached_selections` the selections of measured rows are made
once per table. Checked here on the shipped Journée (1992) Wigley III files: the points are equal
(exactly) with and without the cache, the cached arrays are read-only and each call gets its own
dict, another table object is selected afresh, and nothing is kept after the block.

layers._group_codes (group_rows without pandas groupby): the numbers of
``groupby(keys, sort=False).ngroup()`` (missing keys -1) on random tables with missing keys,
-0.0 beside 0.0 and every prefix of the metric keys.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from seakeeping.validation import layers
from seakeeping.validation.captive import read_captive
from seakeeping.validation.experiments import read_experiment

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data/experiments"


def _raos() -> pd.DataFrame:
    """A smooth stand-in RAO table over the measured wave lengths (the points need a computed curve)."""
    x = np.linspace(0.3, 3.0, 60)  # lambda/L [-]
    return pd.DataFrame({"wavelength_over_L": x, "heave": np.tanh(x), "pitch": x / (1 + x**2),
                         "heave_phase_deg": -30 * x, "pitch_phase_deg": -60 * x, "added_resistance": np.exp(-x)})


def _coefficients() -> pd.DataFrame:
    """A stand-in coefficient table (omega [rad/s], complex F3, F5 [N/m, N m/m])."""
    w = np.linspace(2.0, 12.0, 80)
    return pd.DataFrame({"omega": w, "F3_re": 1e3 / w, "F3_im": 2e2 * np.sin(w), "F5_re": 3e2 * np.cos(w),
                         "F5_im": 1e2 / w})


def _all_points(motions, waves) -> list[pd.DataFrame]:
    return [layers.motion_points(_raos(), motions), layers.excitation_points(_coefficients(), waves)]


def test_points_are_the_same_with_the_cache():
    motions = read_experiment(DATA / "wigley-III_fn-0.200_journee1992.csv")
    waves = read_captive(DATA / "wigley-III_fn-0.200_journee1992_waveloads.csv")
    plain = _all_points(motions, waves)
    assert all(len(p) for p in plain)  # the files hold points of both kinds
    with layers.cached_selections():
        first, again = _all_points(motions, waves), _all_points(motions, waves)
    for a, b, c in zip(plain, first, again):
        pd.testing.assert_frame_equal(a, b, check_exact=True)
        pd.testing.assert_frame_equal(a, c, check_exact=True)


def test_cached_rows_are_read_only_and_each_call_gets_its_own_dict():
    table = read_experiment(DATA / "wigley-III_fn-0.200_journee1992.csv").data
    wanted = {"wavelength_over_L": float, "value": float}
    with layers.cached_selections():
        a = layers._selected(table, "quantity", "heave", wanted)
        b = layers._selected(table, "quantity", "heave", wanted)
        assert a is not b and a.keys() == b.keys()
        assert all(a[k] is b[k] for k in a)  # computed once
        with pytest.raises(ValueError, match="read-only"):
            a["value"] *= 2.0
        a["value"] = np.zeros(1)  # replacing an entry of one's own dict leaves the cache alone
        c = layers._selected(table, "quantity", "heave", wanted)
        assert c["value"] is b["value"]
        copy = table.copy()  # another object (even with equal content) is selected afresh
        d = layers._selected(copy, "quantity", "heave", wanted)
        assert d["value"] is not b["value"] and np.array_equal(d["value"], b["value"])
        assert layers._selected(table, "quantity", "no such quantity", wanted) is None
    outside = layers._selected(table, "quantity", "heave", wanted)
    assert outside["value"] is not b["value"] and outside["value"].flags.writeable


def test_nested_blocks_keep_the_outer_cache():
    table = read_experiment(DATA / "wigley-III_fn-0.200_journee1992.csv").data
    wanted = {"value": float}
    with layers.cached_selections():
        outer = layers._selected(table, "quantity", "pitch", wanted)
        with layers.cached_selections():
            inner = layers._selected(table, "quantity", "pitch", wanted)
        after = layers._selected(table, "quantity", "pitch", wanted)
    assert inner["value"] is outer["value"] is after["value"]


def test_group_codes_are_groupby_ngroup():
    rng = np.random.default_rng(9)
    for _ in range(200):
        n = int(rng.integers(1, 60))
        frame = pd.DataFrame({
            "layer": rng.choice(["radiation", "excitation", "motions", None], n, p=[0.3, 0.3, 0.3, 0.1]),
            "hull": rng.choice(["wigley-I", "wigley-III"], n),
            "froude": rng.choice([0.2, 0.3, 0.4, np.nan, -0.0, 0.0], n),
            "quantity": rng.choice(["A33", "B33", "heave", "pitch_phase"], n)})
        keys = ["layer", "hull", "froude", "quantity"][: int(rng.integers(1, 5))]
        expected = frame.groupby(keys, sort=False).ngroup().to_numpy(dtype=float)  # NaN: a missing key
        expected = np.where(np.isnan(expected), -1, expected).astype(int)
        assert np.array_equal(layers._group_codes(frame, keys), expected)


def test_group_rows_of_an_empty_table_and_of_all_missing_keys():
    assert layers.group_rows(pd.DataFrame({"a": []}), ["a"]) == []
    assert layers.group_rows(pd.DataFrame({"a": [None, None]}), ["a"]) == []


def test_added_resistance_points_are_the_filtered_rows():
    from seakeeping.validation.method_comparison import added_resistance_points

    motions = read_experiment(DATA / "wigley-III_fn-0.200_journee1992.csv")
    rows = motions.data[motions.data["quantity"] == "added_resistance"]  # the selection as it was written before
    assert len(rows)
    raos = _raos()
    x = rows["wavelength_over_L"].to_numpy(float)
    value, inside = layers._interp(x, raos["wavelength_over_L"].to_numpy(float), raos["added_resistance"].to_numpy(float))
    expected = layers._frame("motions", motions.hull, motions.froude, "added_resistance", x,
                             rows["value"].to_numpy(float), value, inside, rows["suspect"],
                             rows["wave_amplitude_m"].to_numpy(float), rows["source_ref"].to_numpy())
    pd.testing.assert_frame_equal(added_resistance_points(raos, motions), expected, check_exact=True)
    with layers.cached_selections():
        added_resistance_points(raos, motions)
        pd.testing.assert_frame_equal(added_resistance_points(raos, motions), expected, check_exact=True)


def _clusters_before(x):
    """layers._clusters as it was (numpy scalars), the reference of the faster loop."""
    order = np.argsort(x)
    labels = np.empty(x.size, dtype=int)
    label, last = 0, None
    for i in order:
        if last is not None and x[i] > last * (1 + layers.REPEAT_TOLERANCE):
            label += 1
        labels[i] = label
        last = x[i] if last is None or x[i] > last * (1 + layers.REPEAT_TOLERANCE) else last
    return labels


def test_clusters_and_their_means_are_the_masked_means():
    rng = np.random.default_rng(21)
    for _ in range(300):
        n = int(rng.integers(1, 40))
        # abscissae with repeats closer than REPEAT_TOLERANCE, exact duplicates and spread values
        # (1 to n/3 distinct values: clusters of up to 40 points, past numpy's 8-element pairwise blocks)
        base = rng.choice(rng.uniform(0.2, 3.0, int(rng.integers(1, max(1, n // 3) + 1))), n)
        x = base * (1 + rng.choice([0.0, 0.3, 0.9, 3.0], n) * layers.REPEAT_TOLERANCE)
        m = rng.normal(size=n) * 10.0 ** rng.integers(-3, 4)
        labels = layers._clusters(x)
        assert np.array_equal(labels, _clusters_before(x))
        means, xs = layers._cluster_means(labels, m, x)
        assert np.array_equal(means, np.array([m[labels == j].mean() for j in range(labels.max() + 1)]))
        assert np.array_equal(xs, np.array([x[labels == j].mean() for j in range(labels.max() + 1)]))

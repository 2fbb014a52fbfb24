"""The reconstruction band's cheaper code paths give the old paths' numbers, bit for bit.

- :func:`seakeeping.geometry.hull.volume_and_wetted_surface` (the AMECRC fit's residual) against
  :func:`seakeeping.geometry.hydrostatics` on the shipped tables, on AMECRC forms across the fitted
  parameters' bounds and on odd and even grids (Simpson's end correction), and its errors;
- :func:`seakeeping.tools.frames.without_attrs` (columns read without pandas deep-copying a
  table's attrs): same numbers, the caller's table and its attrs untouched.

Equality is exact (==, not a tolerance): the fast paths do the same floating-point operations in
the same order, so any difference means they compute something else.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from seakeeping.geometry import hydrostatics, read_offsets
from seakeeping.geometry.hull import volume_and_wetted_surface
from seakeeping.geometry.hullforms import AMECRC_FITTED, AmecrcForm, wigley_table
from seakeeping.geometry.offsets.grid import OffsetsError
from seakeeping.geometry.table import OffsetTable
from seakeeping.tools.frames import without_attrs
from seakeeping.validation.envelope import band_summary, curve_numbers, rao_envelope

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted((ROOT / "data/offsets").glob("*.xlsx")) + sorted((ROOT / "data/offsets").glob("*.csv"))


def _same(table: OffsetTable) -> None:
    h = hydrostatics(table)
    assert volume_and_wetted_surface(table) == (h.volume, h.wetted_surface)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_volume_and_wetted_surface_is_hydrostatics_on_the_shipped_tables(path):
    assert len(SHIPPED) == 11  # 7 AMECRC + 4 Wigley: the test covers what ships
    _same(read_offsets(path))


@pytest.mark.parametrize("stations, waterlines", [(101, 51), (100, 50), (61, 26), (40, 11)])
def test_volume_and_wetted_surface_is_hydrostatics_across_the_fitted_parameters(stations, waterlines):
    (b_low, b_high), (e_low, e_high) = AMECRC_FITTED["bilge_mid"], AMECRC_FITTED["entrance_exponent"]
    rng = np.random.default_rng(15)
    points = [(b_low, e_low), (b_high, e_high), *zip(rng.uniform(b_low, b_high, 6), rng.uniform(e_low, e_high, 6))]
    for bilge, entrance in points:
        form = AmecrcForm(1.6, 0.2, 0.08, bilge_mid=float(bilge), entrance_exponent=float(entrance),
                          garboard_mid=float(rng.uniform(0.6, 1.0)), transom_immersion=float(rng.uniform(0.2, 0.6)))
        _same(form.table(stations=stations, waterlines=waterlines))


def test_volume_and_wetted_surface_is_hydrostatics_on_a_wigley_hull():
    _same(wigley_table(3.0, 0.3, 0.1875, 1.0, stations=41, waterlines=20))


def test_volume_and_wetted_surface_raises_what_hydrostatics_raises():
    empty = OffsetTable(np.array([0.0, 1.0, 2.0]), np.array([0.0, 0.5, 1.0]), np.zeros((3, 3)))
    with pytest.raises(OffsetsError, match="enclose no volume"):
        hydrostatics(empty)
    with pytest.raises(OffsetsError, match="enclose no volume"):
        volume_and_wetted_surface(empty)
    # breadth below the waterline only: no waterplane
    y = np.array([[0.1, 0.1, 0.1], [0.1, 0.1, 0.1], [0.0, 0.0, 0.0]])
    no_waterplane = OffsetTable(np.array([0.0, 1.0, 2.0]), np.array([0.0, 0.5, 1.0]), y)
    with pytest.raises(OffsetsError, match="no waterplane"):
        volume_and_wetted_surface(no_waterplane)


def _raos(scale: float) -> pd.DataFrame:
    f = np.linspace(0.5, 1.5, 11)  # [Hz]
    table = pd.DataFrame({"frequency_hz": f, "omega": 2 * np.pi * f, "wavelength_over_L": 1.0 / f,
                          "omega_sqrt_L_over_g": f, "heave": scale * np.sin(f), "pitch": scale * np.cos(f),
                          "accel_nd": scale * f})
    return table


def test_without_attrs_drops_the_attrs_only():
    table = _raos(1.0)
    table.attrs["diagnostics"] = [{"kind": "lewis", "section": i} for i in range(50)]
    bare = without_attrs(table)
    assert bare.attrs == {} and len(table.attrs["diagnostics"]) == 50
    pd.testing.assert_frame_equal(bare, table, check_flags=False)
    assert np.shares_memory(bare["heave"].to_numpy(), table["heave"].to_numpy())  # a view, no copy


def test_envelope_and_numbers_do_not_depend_on_the_variants_attrs():
    shipped, plain = _raos(1.0), [_raos(0.9), _raos(1.2)]
    heavy = [t.copy() for t in plain]
    for n, t in enumerate(heavy):
        t.attrs.update(variant=f"v{n}", diagnostics=[{"section": i} for i in range(100)])
    a, b = rao_envelope(shipped, plain), rao_envelope(shipped, heavy)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    assert band_summary(a, shipped, plain) == band_summary(b, shipped, heavy)
    assert [curve_numbers(t) for t in plain] == [curve_numbers(t) for t in heavy]
    assert all(len(t.attrs["diagnostics"]) == 100 for t in heavy)

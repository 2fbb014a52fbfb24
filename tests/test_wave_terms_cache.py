"""excitation.cached_wave_terms: pressure-integration wave terms computed once give the same motions.

Inside :func:`seakeeping.strip.excitation.cached_wave_terms` the motions reuse the wave terms of
equal inputs (the reconstruction band computes each variant at every speed, method_comparison
every combination of methods). Checked on the shipped AMECRC #07 sections: the RAO and
coefficient tables equal (exactly) those without the cache at two speeds, the terms are computed
once per distinct input, each call gets its own copy, a reuse warns again, and nothing is kept
after the block.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from seakeeping.diagnostics import Diagnostic, GeometryWarning
from seakeeping.geometry import read_offsets
from seakeeping.geometry.results import hull_geometry
from seakeeping.strip import compute_motions, excitation

ROOT = Path(__file__).resolve().parents[1]
OMEGA = np.linspace(2.0, 12.0, 25)  # [rad/s]


@pytest.fixture(scope="module")
def geometry():
    return hull_geometry(read_offsets(ROOT / "data/offsets/amecrc-07.xlsx"), n_sections=41, rho=1000.0)


def _motions(geometry, fn):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return compute_motions(geometry, froude=fn, omega=OMEGA, kyy=0.4, kg=0.1, rho=1000.0,
                               excitation="pressure_integration")


def test_cached_wave_terms_give_the_same_motions(geometry, monkeypatch):
    plain = [_motions(geometry, fn) for fn in (0.3, 0.6)]
    calls = []
    original = excitation.pressure_integration_wave_terms

    def counting(*args, **kwargs):
        calls.append(1)
        return original(*args, **kwargs)

    monkeypatch.setattr(excitation, "pressure_integration_wave_terms", counting)
    with excitation.cached_wave_terms():
        cached = [_motions(geometry, fn) for fn in (0.3, 0.6)]
    assert len(calls) == 1  # one hull, one wave grid: computed once for both speeds
    for a, b in zip(plain, cached):
        pd.testing.assert_frame_equal(a.raos, b.raos, check_exact=True)
        pd.testing.assert_frame_equal(a.coefficients, b.coefficients, check_exact=True)
        assert a.diagnostics == b.diagnostics
    _motions(geometry, 0.3)
    assert len(calls) == 2  # outside the block: computed again


def test_each_call_gets_its_own_terms_and_other_inputs_are_computed(geometry):
    secs, k = geometry.sections, OMEGA**2 / 9.81
    with excitation.cached_wave_terms():
        first = excitation.pressure_integration_once(secs, k, kg=0.1)
        first.froude_krylov[:] = 0.0  # spoiling one's copy leaves the cache alone
        second = excitation.pressure_integration_once(secs, k, kg=0.1)
        fresh = excitation.pressure_integration_wave_terms(secs, k, kg=0.1)
        assert np.array_equal(second.froude_krylov, fresh.froude_krylov)
        assert np.array_equal(second.pitch_lever, fresh.pitch_lever)
        higher = excitation.pressure_integration_once(secs, k, kg=0.2)  # another KG: its own terms
        assert not np.array_equal(higher.pitch_lever, second.pitch_lever)
        shorter = excitation.pressure_integration_once(secs, k[:5], kg=0.1)  # another wave grid
        assert shorter.froude_krylov.shape[1] == 5


def test_a_reuse_warns_again(geometry, monkeypatch):
    record = Diagnostic("attenuation_not_positive", "section 3: doubtful (a test record)", {"section": 3})

    def with_a_record(sections, wavenumber, *, kg, rho=1000.0, g=9.81):
        return excitation.IncidentWaveTerms(np.ones((1, 1)), np.ones((1, 1)), None, [record])

    monkeypatch.setattr(excitation, "pressure_integration_wave_terms", with_a_record)
    with excitation.cached_wave_terms():
        excitation.pressure_integration_once(geometry.sections, np.ones(1), kg=0.1)
        with pytest.warns(GeometryWarning, match="a test record"):
            again = excitation.pressure_integration_once(geometry.sections, np.ones(1), kg=0.1)
    assert again.diagnostics == [record]

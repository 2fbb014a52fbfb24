"""closefit.cached_close_fits: a set of sections' conformal maps fitted once give the same coefficients.

Inside :func:`seakeeping.sectional.closefit.cached_close_fits`, :func:`close_fit_coefficients`
reuses the fit of equal inputs (method_comparison solves a hull's sections at the wave and the
forced-oscillation frequencies of every Froude number). Checked on the shipped Wigley III and
AMECRC #07 sections: the coefficients and diagnostics equal (exactly) those without the cache,
the fit runs once per distinct input, every call gets its own copy, and nothing is kept after the
block. Exact equality: the same fit, the same arithmetic afterwards.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

from seakeeping.geometry import cut_sections, read_offsets
from seakeeping.sectional import closefit
from seakeeping.sectional.contour import section_contours

ROOT = Path(__file__).resolve().parents[1]
OMEGA_A = np.linspace(2.0, 12.0, 30)  # [rad/s]
OMEGA_B = np.linspace(3.0, 9.0, 17)  # [rad/s], another grid on the same sections


def _inputs(name: str):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        secs = cut_sections(read_offsets(ROOT / "data/offsets" / name), n=21)
    return section_contours(secs), secs.beam, secs.draft, secs.area


def _solve(inputs, omega):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the close-fit fallback warnings, the same either way
        return closefit.close_fit_coefficients(*inputs, omega, rho=1000.0, terms=7, n_params=10)


def _same(a, b):
    for key in ("added_mass", "damping", "wave_ratio", "energy_residual", "fallback"):
        assert np.array_equal(getattr(a, key), getattr(b, key)), key
    assert a.diagnostics == b.diagnostics


@pytest.mark.parametrize("name", ["wigley-III.csv", "amecrc-07.xlsx"])
def test_cached_fits_give_the_same_coefficients(name, monkeypatch):
    inputs = _inputs(name)
    plain = [_solve(inputs, OMEGA_A), _solve(inputs, OMEGA_B)]
    fits = []
    original = closefit.close_fit

    def counting(*args, **kwargs):
        fits.append(1)
        return original(*args, **kwargs)

    monkeypatch.setattr(closefit, "close_fit", counting)
    with closefit.cached_close_fits():
        cached = [_solve(inputs, OMEGA_A), _solve(inputs, OMEGA_B), _solve(inputs, OMEGA_A)]
    assert len(fits) == 1  # fitted once for three solves
    for a, b in zip(plain + plain[:1], cached):
        _same(a, b)
    _solve(inputs, OMEGA_A)
    assert len(fits) == 2  # outside the block: fitted again


def test_each_call_gets_its_own_fit_and_other_inputs_are_fitted():
    contours, beam, draft, area = _inputs("wigley-III.csv")
    with closefit.cached_close_fits():
        first = closefit._close_fit_once(contours, beam, draft, area, 10)
        first.coefficients[:] = 0.0  # spoiling one's copy leaves the cache alone
        first.diagnostics.append("spoilt")
        second = closefit._close_fit_once(contours, beam, draft, area, 10)
        assert second is not first and np.any(second.coefficients != 0.0) and "spoilt" not in second.diagnostics
        fresh = closefit.close_fit(contours, beam, draft, area, n_params=10)
        assert np.array_equal(second.coefficients, fresh.coefficients)
        fewer = closefit._close_fit_once(contours, beam, draft, area, 6)  # another N: its own fit
        assert fewer.coefficients.shape[1] == 7
        wider = closefit._close_fit_once(contours, 1.1 * np.asarray(beam), draft, area, 10)  # another B
        assert not np.array_equal(wider.scale, second.scale)
        with pytest.raises(ValueError, match="n_params"):  # close_fit's own error, not the cache's
            closefit._close_fit_once(contours, beam, draft, area, 1)

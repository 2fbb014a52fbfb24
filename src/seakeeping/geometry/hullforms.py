"""Parametric hull forms: the Wigley hulls and the AMECRC reconstruction.

Both return an :class:`~seakeeping.geometry.table.OffsetTable` in the project's axes (x [m] from the
AP, z [m] above the baseline, half-breadths y [m]); ``scripts/make_offsets.py`` writes them to
``data/offsets/``.

Wigley hulls (Journee 1992): the analytic surface of the report,

    eta = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4,

with xi = 2x/L - 1 (x from the AP, so xi = -1 at the AP and +1 at the FP), eta = 2y/B and
zeta = (T - z)/T the depth below the design waterline over the draft.

AMECRC models (reconstruction): no offsets of the AMECRC tank models are public, only Table 1 of
the seed paper (L, L/B, B/T, CB, displacement, wetted surface). :class:`AmecrcForm` is a
documented parametric family of round-bilge, transom-stern high-speed displacement hulls and
:func:`amecrc_reconstructed_table` fits two of its shape parameters so that the offsets reproduce a
model's displacement and wetted surface; every fixed parameter and why it has its value is in
``docs/amecrc-reconstruction.md``. These tables are NOT the tank models' lines.

References
----------
.. [1] Journee, J.M.J. (1992). Experiments and calculations on four Wigley hullforms. Delft
   University of Technology, Ship Hydromechanics Laboratory, report 0909.
.. [2] Bojovic, P. (1995). Regression analysis of AMECRC systematic series calm water testing
   results. Australian Maritime Engineering CRC, report IR 95/25 (cited by the seed paper).
"""

from __future__ import annotations

import logging
from dataclasses import asdict, dataclass, replace

import numpy as np
from scipy.optimize import least_squares

from .hull import volume_and_wetted_surface
from .table import OffsetTable

logger = logging.getLogger(__name__)

WIGLEY_FORMULA = (
    "eta = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4; "
    "xi = 2x/L - 1 (x from AP), eta = 2y/B, zeta = (T - z)/T"
)
WIGLEY_SOURCE = (
    "Journee, J.M.J. (1992), Experiments and calculations on four Wigley hullforms, "
    "TU Delft Ship Hydromechanics Laboratory report 0909"
)
AMECRC_SOURCE = (
    "reconstructed from principal particulars (Table 1 of the PRADS 2022 paper); "
    "NOT the tank models' lines"
)
#: Offsets are rounded to this many decimals of a metre (1 micrometre) when tables are written.
DECIMALS = 6


def wigley_table(
    length: float,
    beam: float,
    draft: float,
    alpha: float,
    *,
    stations: int = 61,
    waterlines: int = 26,
    name: str = "wigley",
    metadata: dict[str, str] | None = None,
) -> OffsetTable:
    """Offsets of a Wigley hull from its analytic surface (Journee 1992 [1]_).

    Parameters
    ----------
    length : L [m], AP to FP
    beam : B [m], waterline beam at midship
    draft : T [m], design draft
    alpha : [-], the report's bilge-fullness term: 1 for Wigley I and II, 0 for III and IV
    stations : number of equally spaced stations from the AP (x = 0) to the FP (x = L) [-]
    waterlines : number of equally spaced waterlines from the keel (z = 0) to T [-]
    name : the hull name written to the metadata
    metadata : extra metadata items

    Returns
    -------
    OffsetTable with half-breadths rounded to 1 micrometre; metadata names the source, the formula
    and ``lines: analytic``.

    Notes
    -----
    With the defaults (dx = L/60, dz = T/25) the grid holds every cell of Table 1-III that the
    repository's tests check (xi = 0, 0.5, 0.8, 0.9, 1 at the waterline; xi = 0.5 at zeta = 0.04).
    """
    x = np.round(np.linspace(0.0, length, stations), DECIMALS)
    z = np.round(np.linspace(0.0, draft, waterlines), DECIMALS)
    xi = np.clip(2.0 * x / length - 1.0, -1.0, 1.0)[None, :]
    zeta = ((draft - z) / draft)[:, None]
    ends = 1.0 - xi**2
    eta = (1.0 - zeta**2) * ends * (1.0 + 0.2 * xi**2) + alpha * zeta**2 * (1.0 - zeta**8) * ends**4
    y = np.round(np.clip(0.5 * beam * eta, 0.0, None), DECIMALS)
    meta = {
        "hull": name,
        "source": WIGLEY_SOURCE,
        "lines": "analytic",
        "note": "analytic hull surface",
        "formula": WIGLEY_FORMULA,
        "length_m": f"{length:g}",
        "beam_m": f"{beam:g}",
        "draft_m": f"{draft:g}",
        "alpha": f"{alpha:g}",
    }
    meta.update(metadata or {})
    return OffsetTable(x, z, y, metadata=meta)


@dataclass(frozen=True)
class AmecrcForm:
    """A round-bilge, transom-stern high-speed displacement hull in closed form.

    Lengths: ``length`` L, ``beam`` B, ``draft`` T [m]. Every other parameter is a fraction or an
    exponent [-]; u = x/L from the AP (u = 0, the transom) to the FP (u = 1, the stem). The hull's
    half-breadth is

        y(u, z) = (B/2) w(u) [1 - (d / D(u))^q(u)]^(1/p(u))   for d = (T - z)/T <= D(u), else 0,

    with

    - waterline w(u): from ``transom_beam`` at the AP rising as 1 - (1 - w_t)((u_m - u)/u_m)^m_a to
      1 at ``u_max_beam`` = u_m, then falling as 1 - ((u - u_m)/(1 - u_m))^m_f to 0 at the stem
      (``aft_waterline_exponent`` m_a, ``entrance_exponent`` m_f; both > 1, so the waterline is
      smooth at u_m and the entrance angle is finite);
    - section depth D(u) (keel height = T (1 - D)): ``transom_immersion`` D_t at the AP, rising as
      a parabola to 1 at ``u_max_draft`` = u_k, then 1 - ((u - u_k)/(1 - u_k))^k_f to 0 at the stem
      (``forefoot_exponent`` k_f: large = a deep forefoot cut up close to the stem);
    - section shape: q = bilge exponent (1 = straight side, larger = fuller, wall-sided bilge), p =
      garboard exponent (1 = straight deadrise at the keel, < 1 hollow garboard, > 1 round,
      flat bottom); each varies from its transom value through its midship value (at u_m) to its
      bow value with quadratic blends.

    The section area coefficient is sigma = B(1/q, 1 + 1/p)/q (B the beta function) times the
    depth's share; ``docs/amecrc-reconstruction.md`` gives the reasons for every default.
    """

    length: float
    beam: float
    draft: float
    u_max_beam: float = 0.48
    transom_beam: float = 0.80
    aft_waterline_exponent: float = 3.0
    entrance_exponent: float = 2.3
    transom_immersion: float = 0.40
    u_max_draft: float = 0.40
    forefoot_exponent: float = 8.0
    garboard_transom: float = 0.7
    garboard_mid: float = 0.7
    garboard_bow: float = 0.7
    bilge_transom: float = 2.0
    bilge_mid: float = 1.6
    bilge_bow: float = 1.6

    def _blend(self, u: np.ndarray, at_transom: float, mid: float, at_bow: float) -> np.ndarray:
        um = self.u_max_beam
        aft = mid + (at_transom - mid) * (np.clip(um - u, 0.0, None) / um) ** 2
        fwd = mid + (at_bow - mid) * (np.clip(u - um, 0.0, None) / (1.0 - um)) ** 2
        return np.where(u <= um, aft, fwd)

    def waterline(self, u: np.ndarray) -> np.ndarray:
        """w(u) = 2 y / B at the design waterline [-]."""
        um, wt = self.u_max_beam, self.transom_beam
        aft = 1.0 - (1.0 - wt) * (np.clip(um - u, 0.0, None) / um) ** self.aft_waterline_exponent
        fwd = 1.0 - (np.clip(u - um, 0.0, None) / (1.0 - um)) ** self.entrance_exponent
        return np.clip(np.where(u <= um, aft, fwd), 0.0, 1.0)

    def depth(self, u: np.ndarray) -> np.ndarray:
        """D(u) = local section depth / T [-] (keel at z = T (1 - D))."""
        uk, dt = self.u_max_draft, self.transom_immersion
        aft = dt + (1.0 - dt) * (1.0 - (np.clip(uk - u, 0.0, None) / uk) ** 2)
        fwd = 1.0 - (np.clip(u - uk, 0.0, None) / (1.0 - uk)) ** self.forefoot_exponent
        return np.clip(np.where(u <= uk, aft, fwd), 0.0, 1.0)

    def half_breadths(self, x: np.ndarray, z: np.ndarray) -> np.ndarray:
        """y [m] on the grid of waterlines z [m above base] (rows) and stations x [m from AP]."""
        u = np.asarray(x, dtype=float) / self.length
        w, depth = self.waterline(u), self.depth(u)
        p = self._blend(u, self.garboard_transom, self.garboard_mid, self.garboard_bow)
        q = self._blend(u, self.bilge_transom, self.bilge_mid, self.bilge_bow)
        d = ((self.draft - np.asarray(z, dtype=float)) / self.draft)[:, None]
        hull = (depth > 0.0) & (w > 0.0)
        r = d / np.where(hull, depth, 1.0)[None, :]
        shape = np.clip(1.0 - np.clip(r, 0.0, 1.0) ** q[None, :], 0.0, 1.0) ** (1.0 / p[None, :])
        return np.where(hull[None, :] & (r <= 1.0), 0.5 * self.beam * w[None, :] * shape, 0.0)

    def table(self, *, stations: int = 101, waterlines: int = 51, decimals: int | None = None) -> OffsetTable:
        """The offsets on a grid (no metadata; see :func:`amecrc_reconstructed_table`).

        Stations and waterlines are equally spaced, from the transom (x = 0) to the stem (x = L)
        and from the baseline to T: the keel height varies from 0 to T along the hull, so no part
        of the depth deserves finer spacing than another. With the default 101 stations the
        station u = 0.48 (largest beam) is on the grid, so the table's waterline beam is B exactly.
        """
        x = np.linspace(0.0, self.length, stations)
        z = np.linspace(0.0, self.draft, waterlines)
        y = self.half_breadths(x, z)
        if decimals is not None:
            y = np.round(y, decimals)
            x[1:-1] = np.round(x[1:-1], decimals)
            z[1:-1] = np.round(z[1:-1], decimals)
        return OffsetTable(x, z, y)


#: The two parameters fitted per model and their bounds (lower, upper).
AMECRC_FITTED = {"bilge_mid": (1.0, 4.0), "entrance_exponent": (1.3, 4.5)}


def fit_amecrc_form(
    length: float,
    l_over_b: float,
    b_over_t: float,
    displacement: float,
    wetted_surface: float,
    *,
    rho: float = 1000.0,
    base: AmecrcForm | None = None,
    stations: int = 101,
    waterlines: int = 51,
) -> AmecrcForm:
    """Fit the bilge exponent amidships and the entrance exponent to a model's particulars.

    Parameters
    ----------
    length : L [m]
    l_over_b, b_over_t : L/B and B/T [-]; B = L/(L/B) and T = B/(B/T) are kept exactly
    displacement : [kg] (Table 1)
    wetted_surface : [m^2] (Table 1)
    rho : water density [kg/m^3] (the AMECRC tank is fresh water)
    base : the fixed parameters (defaults of :class:`AmecrcForm`)
    stations, waterlines : the grid the fit is made on, the same as the written table's

    Returns
    -------
    AmecrcForm whose table's volume and wetted surface (computed by
    :func:`seakeeping.geometry.hydrostatics`) match the targets in the least-squares sense
    (relative residuals); with the defaults both residuals reach ~1e-9 for all seven models.
    """
    beam = length / l_over_b
    draft = beam / b_over_t
    start = replace(base or AmecrcForm(length, beam, draft), length=length, beam=beam, draft=draft)
    volume = displacement / rho
    names = list(AMECRC_FITTED)

    def form_of(v: np.ndarray) -> AmecrcForm:
        return replace(start, **dict(zip(names, map(float, v))))

    def residuals(v: np.ndarray) -> list[float]:
        # hydrostatics' volume and wetted surface, bit for bit, without its other particulars
        v_table, s_table = volume_and_wetted_surface(form_of(v).table(stations=stations, waterlines=waterlines))
        return [v_table / volume - 1.0, s_table / wetted_surface - 1.0]

    lower, upper = zip(*AMECRC_FITTED.values())
    x0 = [getattr(start, n) for n in names]
    result = least_squares(residuals, x0, bounds=(lower, upper), x_scale=1.0, xtol=1e-12, ftol=1e-12)
    logger.debug("AMECRC fit L/B=%g B/T=%g: %s -> residuals %s", l_over_b, b_over_t, result.x, result.fun)
    return form_of(result.x)


def amecrc_reconstructed_table(
    model: str,
    length: float,
    l_over_b: float,
    b_over_t: float,
    displacement: float,
    wetted_surface: float,
    *,
    rho: float = 1000.0,
    base: AmecrcForm | None = None,
    stations: int = 101,
    waterlines: int = 51,
    metadata: dict[str, str] | None = None,
) -> OffsetTable:
    """Reconstructed offsets of an AMECRC model from its principal particulars (Table 1).

    Parameters
    ----------
    model : the model number as printed, e.g. ``"01"``
    length : L [m] (1.6 for all models)
    l_over_b, b_over_t : [-]
    displacement : [kg]
    wetted_surface : [m^2]
    rho : [kg/m^3], fresh water 1000
    base : fixed shape parameters (defaults documented in docs/amecrc-reconstruction.md)
    stations, waterlines : grid size [-]
    metadata : extra metadata items

    Returns
    -------
    OffsetTable (offsets rounded to 1 micrometre) whose metadata says ``source:
    reconstructed from principal particulars (Table 1 of the PRADS 2022 paper); NOT the tank
    models' lines`` and lists the targets and every form parameter, so the file alone rebuilds it.
    """
    form = fit_amecrc_form(
        length, l_over_b, b_over_t, displacement, wetted_surface,
        rho=rho, base=base, stations=stations, waterlines=waterlines,
    )
    table = form.table(stations=stations, waterlines=waterlines, decimals=DECIMALS)
    meta = {
        "hull": f"amecrc-{model}",
        "title": f"AMECRC model #{model} (reconstructed)",
        "source": AMECRC_SOURCE,
        "lines": "reconstructed from principal particulars",
        "method": "seakeeping.geometry.hullforms.AmecrcForm fitted by fit_amecrc_form; see docs/amecrc-reconstruction.md",
        "target_displacement_kg": f"{displacement:g}",
        "target_wetted_surface_m2": f"{wetted_surface:g}",
        "l_over_b": f"{l_over_b:g}",
        "b_over_t": f"{b_over_t:g}",
        "rho_kg_m3": f"{rho:g}",
    }
    meta.update({f"form_{k}": repr(float(v)) for k, v in asdict(form).items()})
    meta.update(metadata or {})
    return OffsetTable(table.stations, table.waterlines, table.half_breadths, metadata=meta)

"""Sections and hydrostatics of a hull given by an offset table.

Axes (docs/conventions.md): x [m] from the aft perpendicular, positive forward; z [m] up from the
baseline; half-breadths y >= 0 [m]. The design waterline is the table's last waterline.

Numerical schemes (chosen for the non-uniform grids offset tables come on):

- along x, between stations: monotone piecewise-cubic Hermite interpolation (PCHIP, Fritsch &
  Carlson 1980) of every waterline. It never overshoots, so interpolated half-breadths are never
  negative and never exceed the neighbouring offsets; the price is accuracy next to extrema,
  where its node slopes (harmonic means) flatten the curve: second-order there (measured in
  ``tests/test_sections_cut.py``: 5e-4 of B/2 with stations L/20 apart);
- integrals over z (sectional area and its moment) and over x (volume, waterplane, moments):
  composite Simpson's rule for unequal intervals (:mod:`seakeeping.tools.numerics`, the same
  rule as ``scipy.integrate.simpson`` with Cartwright's last-interval formula), exact for
  quadratics on any spacing and fourth-order accurate on smooth integrands.
  Measured errors on analytic hulls are in ``tests/test_hydrostatics.py``.
- wetted surface: the girth of each station's contour (polyline through the offsets, from the
  keel on the centreline to the design waterline) integrated along x with the surface-element
  slope correction, see :func:`_wetted_surface`.

References
----------
.. [1] Fritsch, F.N. and Carlson, R.E. (1980). Monotone piecewise cubic interpolation. SIAM J.
   Numer. Anal. 17(2), 238-246.
.. [2] Cartwright, K.V. (2017). Simpson's rule cumulative integration with MS Excel and irregularly
   spaced data. J. Math. Sci. Math. Educ. 12(2), 1-9 (the unequal-interval rule in SciPy).
.. [3] Rawson, K.J. and Tupper, E.C. (2001). Basic Ship Theory, 5th ed., vol. 1, ch. 2-4
   (hydrostatic particulars, form coefficients, wetted surface from girths).
"""

from __future__ import annotations

import logging
import warnings
from dataclasses import dataclass, field, fields

import numpy as np
from ..diagnostics import Diagnostic, GeometryWarning
from seakeeping.tools.numerics import hermite, pchip, pchip_slopes, simpson, simpson_weights
from .offsets.grid import OffsetsError
from seakeeping.tools.textfiles import file_error
from .table import OffsetTable

logger = logging.getLogger(__name__)

#: Stations of the dense longitudinal grid on which the largest sectional area is searched.
_DENSE_STATIONS = 801
#: Interpolated offsets below this fraction of the largest half-breadth are round-off, set to 0.
_ROUNDOFF = 1e-12


@dataclass(frozen=True, eq=False)
class Sections:
    """The hull cut into strips for strip theory (docs/architecture.md).

    number        (n,) int, 1 = bow ... n = stern
    x             (n,) [m from AP], descending, equally spaced from stations.max() to stations.min()
    beam          (n,) waterline beam B [m] (full breadth at the design waterline)
    draft         (n,) sectional draft T [m], design waterline to the section's lowest immersed point
    area          (n,) immersed area A [m^2]
    sigma         (n,) A/(B T) [-], 0 where B*T == 0
    design_draft  [m], the table's last waterline
    table         the OffsetTable the sections were cut from (None when read back from a
                  sections.csv by :func:`seakeeping.geometry.results.read_geometry`)
    half_breadths (nz, n) [m], the interpolated offsets of every section on the table's waterlines:
                  the section contours (pressure integration, close-fit methods). Read back from
                  the geometry job's half_breadths.csv when given, else None
    waterlines    (nz,) [m above base], the heights of the rows of ``half_breadths`` (the table's
                  waterlines, baseline first, design waterline last); None with ``half_breadths``
    diagnostics   Diagnostic records of doubtful sections (e.g. sigma > 1)
    """

    number: np.ndarray
    x: np.ndarray
    beam: np.ndarray
    draft: np.ndarray
    area: np.ndarray
    sigma: np.ndarray
    design_draft: float
    table: OffsetTable | None
    half_breadths: np.ndarray | None
    waterlines: np.ndarray | None = None
    diagnostics: list[Diagnostic] = field(default_factory=list)

    def to_frame(self):
        """One row per section (1 = bow): the columns of :data:`seakeeping.conventions.SECTIONS_UNITS`.

        ``section``, ``x_m`` [m from AP], ``beam_m`` = B [m], ``draft_m`` = T [m], ``area_m2`` = A
        [m^2], ``sigma`` = A/(B T) [-]; the content of ``results/geometry/{hull}/sections.csv``.
        """
        import pandas as pd

        return pd.DataFrame({"section": self.number, "x_m": self.x, "beam_m": self.beam,
                             "draft_m": self.draft, "area_m2": self.area, "sigma": self.sigma})

    def half_breadths_frame(self):
        """The section contours as a grid: one row per waterline, ``z_m`` then ``section_1`` ... ``section_n``.

        ``z_m`` [m above base] are :attr:`waterlines` (baseline first), ``section_<i>`` [m] the
        half-breadths of section i (1 = bow) there (:data:`seakeeping.conventions.HALF_BREADTHS_UNITS`);
        the content of ``results/geometry/{hull}/half_breadths.csv``, read back by :meth:`from_frame`.

        Raises
        ------
        ValueError
            When these sections carry no half-breadths (read back without the grid).
        """
        import pandas as pd

        from seakeeping.conventions import HALF_BREADTHS_SECTION_PREFIX, HALF_BREADTHS_Z_COLUMN

        if self.half_breadths is None or self.waterlines is None:
            raise ValueError("these sections were read back without their half-breadths; nothing to write")
        grid = pd.DataFrame(np.asarray(self.half_breadths, dtype=float),
                            columns=[f"{HALF_BREADTHS_SECTION_PREFIX}{i}" for i in self.number])
        grid.insert(0, HALF_BREADTHS_Z_COLUMN, np.asarray(self.waterlines, dtype=float))
        return grid

    @classmethod
    def from_frame(cls, frame, *, design_draft: float, diagnostics=(), source: str = "sections table",
                   half_breadths=None, half_breadths_source: str = "half-breadths table") -> Sections:
        """Sections from a :meth:`to_frame` table (e.g. read from sections.csv), checked.

        Parameters
        ----------
        frame : DataFrame with the :data:`~seakeeping.conventions.SECTIONS_COLUMNS`, one row per
            section in order 1 = bow ... n = stern
        design_draft : the design draft [m] (``Hydrostatics.draft``)
        diagnostics : Diagnostic records (or their dicts) of the sections, as the geometry job wrote them
        source : what the frame was read from, for error messages
        half_breadths : optional :meth:`half_breadths_frame` table (e.g. read from half_breadths.csv):
            restores :attr:`half_breadths` and :attr:`waterlines`, checked against ``frame``
            (same sections, last row at the design draft, 2 y there = the beam)
        half_breadths_source : what ``half_breadths`` was read from, for error messages

        The result has ``table = None`` (the frames hold no offset table), and ``half_breadths =
        waterlines = None`` without the grid; everything strip theory uses (x, B, T, A, sigma and
        the contours) is the geometry job's, to the last bit.
        """
        from seakeeping.conventions import SECTIONS_COLUMNS

        missing = [c for c in SECTIONS_COLUMNS if c not in frame.columns]
        if missing:
            raise ValueError(f"{source}: lacks column(s) {missing}; expected {list(SECTIONS_COLUMNS)}")
        number = frame["section"].to_numpy(dtype=int)
        if len(number) < 2 or not np.array_equal(number, np.arange(1, len(number) + 1)):
            raise ValueError(f"{source}: sections must be numbered 1, 2, ..., n (n >= 2) in order")
        values = {c: frame[c].to_numpy(dtype=float) for c in SECTIONS_COLUMNS[1:]}
        for column, v in values.items():
            if not np.all(np.isfinite(v)):
                row = int(np.argmax(~np.isfinite(v)))
                raise ValueError(f"{source}: section {number[row]}: {column} is not a finite number")
        records = [d if isinstance(d, Diagnostic) else Diagnostic(**d) for d in diagnostics]
        z = y = None
        if half_breadths is not None:
            z, y = _half_breadth_grid(half_breadths, number, values["beam_m"], float(design_draft),
                                      half_breadths_source)
        return cls(number=number, x=values["x_m"], beam=values["beam_m"], draft=values["draft_m"],
                   area=values["area_m2"], sigma=values["sigma"], design_draft=float(design_draft),
                   table=None, half_breadths=y, waterlines=z, diagnostics=records)

    def half_breadth_curve(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Interpolated offsets of section number ``i`` (1 = bow ... n = stern), as for Figure 3.

        Parameters
        ----------
        i : section number [-], 1-based as in ``number`` and in the seed paper's figures.

        Returns
        -------
        z : [m above base], from the keel point up to the design waterline
        y : [m], half-breadths; the curve starts on the centreline (y = 0) at the keel, so a
            flat-bottomed section is drawn with its bottom.
        """
        n = self.number.size
        if not 1 <= int(i) <= n:
            raise IndexError(f"section number {i} outside 1..{n}")
        col = int(i) - 1
        if self.half_breadths is None or self.waterlines is None:
            raise ValueError("these sections were read back without their half-breadths; cut them from "
                             "the offset table (cut_sections) or read them with the geometry job's "
                             "half_breadths.csv (read_geometry) to get their curves")
        z = self.waterlines
        y = self.half_breadths[:, col]
        keel = int(_keel_rows(y[:, None])[0])
        if keel < 0:  # breadth at the baseline: close the flat bottom on the centreline
            return np.concatenate([[z[0]], z]), np.concatenate([[0.0], y])
        return z[keel:].copy(), y[keel:].copy()


@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic particulars at the design waterline (docs/architecture.md).

    volume [m^3], displacement [kg], lcb [m from AP], kb [m above base], waterplane_area [m^2],
    lcf [m from AP], i_l [m^4, longitudinal second moment of the waterplane about the LCF],
    bm_l [m], wetted_surface [m^2] (bottom and sides below the design waterline, without the
    immersed transom face), cb, cp, cm, cwp [-], length [m] (the table's extent), beam [m]
    (largest waterline beam), draft [m] (design draft), rho [kg/m^3].
    """

    volume: float
    displacement: float
    lcb: float
    kb: float
    waterplane_area: float
    lcf: float
    i_l: float
    bm_l: float
    wetted_surface: float
    cb: float
    cp: float
    cm: float
    cwp: float
    length: float
    beam: float
    draft: float
    rho: float

    def as_dict(self) -> dict[str, float]:
        """The particulars as a plain dict of floats (for JSON)."""
        return {f.name: float(getattr(self, f.name)) for f in fields(self)}

    @classmethod
    def from_dict(cls, values, source: str = "hydrostatics") -> Hydrostatics:
        """The inverse of :meth:`as_dict` (e.g. the ``hydrostatics`` entry of hydrostatics.json)."""
        names = [f.name for f in fields(cls)]
        missing = [n for n in names if n not in values]
        if missing:
            raise ValueError(f"{source}: lacks {missing}")
        return cls(**{n: float(values[n]) for n in names})


def _half_breadth_grid(frame, number: np.ndarray, beam: np.ndarray, design_draft: float,
                       source: str) -> tuple[np.ndarray, np.ndarray]:
    """Waterlines (nz,) and half-breadths (nz, n) [m] from a :meth:`Sections.half_breadths_frame` table, checked.

    Errors are ``source:line: what`` (line 1 = the header): missing or extra section columns,
    fewer than two waterlines, a cell that is not a finite number (half-breadths also >= 0),
    waterlines not strictly ascending or not ending at the design draft, or a waterline beam
    2 y that is not the sections table's (the files must come from the same geometry job).
    """
    import pandas as pd

    from seakeeping.conventions import HALF_BREADTHS_SECTION_PREFIX, HALF_BREADTHS_Z_COLUMN

    expected = [HALF_BREADTHS_Z_COLUMN, *(f"{HALF_BREADTHS_SECTION_PREFIX}{i}" for i in number)]
    if list(frame.columns) != expected:
        missing = [c for c in expected if c not in frame.columns]
        extra = [c for c in frame.columns if c not in expected]
        raise file_error(source, 1, f"columns must be {expected[0]}, {expected[1]} ... {expected[-1]} in order "
                                    f"(one per section of the sections table); missing {missing}, unexpected {extra}")
    if len(frame) < 2:
        raise file_error(source, None, f"needs at least two waterlines, got {len(frame)}")
    values = frame.apply(pd.to_numeric, errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(values)
    bad[:, 1:] |= values[:, 1:] < 0.0
    if bad.any():
        row, col = (int(i) for i in np.argwhere(bad)[0])
        what = "height [m]" if col == 0 else "half-breadth >= 0 [m]"
        cell = frame.iat[row, col]
        text = repr(cell) if isinstance(cell, str) else repr(float(cell))  # an empty cell reads as nan
        raise file_error(source, row + 2, f"column '{expected[col]}': {text} is not a finite {what}")
    z, y = values[:, 0], values[:, 1:]
    if not np.all(np.diff(z) > 0.0):
        row = int(np.argmax(np.diff(z) <= 0.0)) + 1
        raise file_error(source, row + 2, f"column '{expected[0]}': waterlines must ascend strictly (baseline first)")
    if z[-1] != design_draft:
        raise file_error(source, len(z) + 1, f"the last waterline {expected[0]} = {float(z[-1])!r} m is not the "
                                             f"design draft {float(design_draft)!r} m of the hydrostatics")
    # Both files are written from the same arrays (beam = 2 y at the design waterline) in
    # shortest round-trip form, so any difference means they come from different geometry runs.
    mismatch = np.flatnonzero(2.0 * y[-1] != beam)
    if mismatch.size:
        i = int(mismatch[0])
        raise file_error(source, len(z) + 1,
                         f"column '{expected[1 + i]}': 2 y = {float(2.0 * y[-1, i])!r} m at the design waterline, "
                         f"but the sections table gives the beam {float(beam[i])!r} m (files of different geometry runs?)")
    return z, y


def _keel_rows(y: np.ndarray) -> np.ndarray:
    """Row index of each column's keel point: the top of the run of zero offsets at the bottom.

    ``y`` is (nz, m). Returns (m,) ints: k >= 0 when rows 0..k are zero (the hull meets the
    centreline at waterline k, e.g. 0 for a Wigley keel on the baseline, higher under a raised
    forefoot or an immersed transom's edge); -1 when the bottom row already has breadth (a flat
    bottom on the baseline). Columns with no breadth at all get the last row.
    """
    nonzero = y > 0.0
    first = np.where(nonzero.any(axis=0), np.argmax(nonzero, axis=0), y.shape[0])
    return first - 1


def _section_properties(
    y: np.ndarray, z: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Waterline beam, sectional draft, area and vertical area moment of sections (columns of y).

    Parameters
    ----------
    y : (nz, m) half-breadths [m] on the waterlines ``z``
    z : (nz,) waterlines [m above base], baseline first, design draft last

    Returns
    -------
    beam [m], draft [m], area [m^2], moment of area about the baseline [m^3], each (m,)
    """
    beam = 2.0 * y[-1]
    area = 2.0 * simpson(y, z, axis=0)
    moment = 2.0 * simpson(z[:, None] * y, z, axis=0)
    keel = _keel_rows(y)
    z_keel = z[np.clip(keel, 0, z.size - 1)]
    draft = np.where(keel < z.size - 1, z[-1] - z_keel, 0.0)
    return beam, draft, area, moment


def _interpolate_stations(table: OffsetTable, x: np.ndarray) -> np.ndarray:
    """Half-breadths [m] of every waterline at positions ``x`` [m from AP], (nz, len(x)).

    PCHIP along x on each waterline (monotone, no overshoot, so never negative).
    """
    inside = np.clip(x, table.stations[0], table.stations[-1])
    y = pchip(table.stations, table.half_breadths, inside, axis=1)
    # Round-off of the cubic at a node with zero offsets leaves ~1e-19 m; that is no breadth.
    floor = _ROUNDOFF * float(table.half_breadths.max(initial=0.0))
    return np.where(y > floor, y, 0.0)


def cut_sections(table: OffsetTable, n: int = 41) -> Sections:
    """Cut the hull into ``n`` equally spaced sections, section 1 at the bow.

    Parameters
    ----------
    table : the hull's offsets
    n : number of sections [-], at least 2 (the seed paper uses 41)

    Returns
    -------
    Sections with, per section, the waterline beam B [m], the draft T [m] from the design
    waterline to the section's lowest immersed point, the immersed area A [m^2] (Simpson over
    the table's waterlines) and sigma = A/(B T) (0 where B T = 0).

    Notes
    -----
    A section wider below the waterline than at it (sigma > 1) is physically possible
    (tumblehome, bulb) but outside the Lewis-form range; each such section is reported as a
    :class:`~seakeeping.diagnostics.GeometryWarning` and a Diagnostic record.
    """
    if n < 2:
        raise ValueError(f"cut_sections needs n >= 2 sections, got {n}")
    x = np.linspace(table.stations.max(), table.stations.min(), n)
    y = _interpolate_stations(table, x)
    beam, draft, area, _ = _section_properties(y, table.waterlines)
    bt = beam * draft
    sigma = np.divide(area, bt, out=np.zeros_like(area), where=bt > 0.0)
    number = np.arange(1, n + 1)
    diagnostics = []
    for k in np.flatnonzero(sigma > 1.0):
        msg = (
            f"{table.name}: section {number[k]} at x = {x[k]:.4g} m has area coefficient "
            f"sigma = {sigma[k]:.3f} > 1 (wider below the waterline than at it: B = {beam[k]:.4g} m, "
            f"T = {draft[k]:.4g} m, A = {area[k]:.4g} m^2)"
        )
        diagnostics.append(
            Diagnostic("sigma_above_one", msg, {"section": int(number[k]), "x_m": float(x[k])})
        )
        warnings.warn(msg, GeometryWarning, stacklevel=2)
    return Sections(
        number=number,
        x=x,
        beam=beam,
        draft=draft,
        area=area,
        sigma=sigma,
        design_draft=table.draft,
        table=table,
        half_breadths=y,
        waterlines=table.waterlines,
        diagnostics=diagnostics,
    )


def _wetted_surface(x: np.ndarray, z: np.ndarray, y: np.ndarray) -> float:
    """Wetted surface [m^2] below the design waterline, both sides, without end faces.

    Each station's contour is the polyline from the keel point on the centreline through the
    offsets up to the design waterline (a flat bottom on the baseline is closed to the
    centreline, so it counts). Its segments, of length ds, give the girth G = sum ds. The
    surface y = f(x, z) has the element dS = sqrt(1 + f_x^2 + f_z^2) dx dz, which along the
    contour (ds = sqrt(1 + f_z^2) dz) is

        dS = sqrt(1 + b^2) ds dx,   b = f_x dz/ds,

    b being the normal velocity of the contour as x advances (f_x at fixed z times the cosine
    of the contour's inclination; 0 on a flat bottom). So S = 2 int G_c(x) dx with the
    slope-corrected girth G_c = sum ds sqrt(1 + b^2), b from the mean f_x of the segment's two
    offsets (second-order differences on the non-uniform stations, ``numpy.gradient``) and
    Simpson's rule along x. An empty station (all offsets zero, e.g. the stem or the sternpost
    of a Wigley hull) is the limit of its neighbour: its contour is the centreline from the
    neighbour's keel height to the waterline, so the integrand does not drop to zero at the ends.
    A box gives L (B + 2T) exactly. The immersed transom face and any other end face are
    excluded (the convention for resistance data of transom-stern hulls).
    """
    nz, nx = y.shape
    keel = _keel_rows(y)
    empty = keel == nz - 1
    if empty.all():
        return 0.0
    full = np.flatnonzero(~empty)
    nearest = full[np.abs(np.arange(nx)[:, None] - full[None, :]).argmin(axis=1)]
    keel = np.where(empty, keel[nearest], keel)
    z_keel = z[np.clip(keel, 0, nz - 1)]
    below = np.arange(nz)[:, None] <= keel[None, :]
    ys = np.vstack([np.zeros(nx), np.where(below, 0.0, y)])
    zs = np.vstack([z_keel, np.where(below, z_keel[None, :], z[:, None])])
    dy, dz = np.diff(ys, axis=0), np.diff(zs, axis=0)
    ds = np.hypot(dy, dz)
    fx = np.gradient(y, x, axis=1)
    fx_seg = np.vstack([fx[:1], 0.5 * (fx[1:] + fx[:-1])])
    b = fx_seg * np.divide(dz, ds, out=np.zeros_like(ds), where=ds > 0.0)
    girth = np.sum(ds * np.sqrt(1.0 + b**2), axis=0)
    return float(2.0 * simpson(girth, x))


def _dense_area(table: OffsetTable) -> np.ndarray:
    """Sectional areas A(x) = 2 int y dz [m^2] on _DENSE_STATIONS equally spaced stations.

    The sections :func:`cut_sections` would cut there (PCHIP along x on every waterline, Simpson
    over z), but as one cubic: Simpson's rule is a weighted sum over the waterlines, and a
    weighted sum of cubic Hermite interpolants is the Hermite interpolant of the summed values
    and slopes (equal to round-off, ~40 times fewer operations than interpolating every waterline).
    """
    x, z, y = table.stations, table.waterlines, table.half_breadths
    weights = 2.0 * simpson_weights(z)  # (nz,) [m]
    area = np.einsum("j,ji->i", weights, y)
    slope = np.einsum("j,ji->i", weights, pchip_slopes(x, y, axis=1))
    return hermite(x, area, slope, np.linspace(x[0], x[-1], _DENSE_STATIONS))


def _where(table: OffsetTable) -> str:
    return str(table.source) if table.source is not None else table.name


def _check_volume(table: OffsetTable, volume: float, awp: float) -> None:
    """Refuse a table without volume [m^3] or waterplane [m^2] (:func:`hydrostatics`)."""
    if not volume > 0.0:
        raise OffsetsError(_where(table), "", "the offsets enclose no volume (all half-breadths zero?)")
    if not awp > 0.0:
        raise OffsetsError(_where(table), "", "no waterplane: the design waterline (last row) has no breadth")


def _check_form(table: OffsetTable, cb: float, wetted: float) -> None:
    """Refuse a table whose CB [-] lies outside (0, 1] or whose wetted surface [m^2] is not finite."""
    if not 0.0 < cb <= 1.0 + 1e-9:  # 1e-9: round-off of a box, whose CB is exactly 1
        raise OffsetsError(_where(table), "", f"computed block coefficient CB = {cb:.6g} lies outside (0, 1]: the "
                                              "offsets do not describe a hull (stations or waterlines out of order "
                                              "or mistyped?)")
    if not np.isfinite(wetted):
        raise OffsetsError(_where(table), "", "the wetted surface is not finite (stations or waterlines at round-off "
                                              "spacing?)")


def volume_and_wetted_surface(table: OffsetTable) -> tuple[float, float]:
    """Volume [m^3] and wetted surface [m^2] of :func:`hydrostatics` of ``table``, bit for bit,
    without the other particulars (for a fit that needs only these two, e.g.
    :func:`seakeeping.geometry.hullforms.fit_amecrc_form`: ~half the work).

    The same arithmetic as :func:`hydrostatics`: the sectional areas by Simpson over z, their
    integral along x (the Simpson rows of a stacked call are row by row the arithmetic of one
    call each), the girth integral of :func:`_wetted_surface`; a table :func:`hydrostatics`
    rejects (no volume, no waterplane, CB outside (0, 1], a wetted surface not finite) gets the same
    error (the same checks, :func:`_check_volume` and :func:`_check_form`).
    """
    x, z, y = table.stations, table.waterlines, table.half_breadths
    beam_x = 2.0 * y[-1]
    area_x = 2.0 * simpson(y, z, axis=0)
    volume, awp = (float(v) for v in simpson(np.stack([area_x, beam_x]), x))
    _check_volume(table, volume, awp)
    cb = volume / (table.length * float(beam_x.max()) * table.draft)
    wetted = _wetted_surface(x, z, y)
    _check_form(table, cb, wetted)
    return volume, wetted


def hydrostatics(table: OffsetTable, rho: float = 1000.0) -> Hydrostatics:
    """Hydrostatic particulars of the hull at its design waterline.

    Parameters
    ----------
    table : the hull's offsets (design waterline = last waterline)
    rho : water density [kg/m^3]; 1000 for the fresh-water tanks here

    Returns
    -------
    Hydrostatics. Integrals run over the table's own grid with Simpson's rule for unequal
    intervals: sectional area A(x) = 2 int y dz, volume V = int A dx, LCB = int x A dx / V,
    KB = int int 2 z y dz dx / V, waterplane area Aw = int b dx (b = 2 y at the design
    waterline), LCF = int x b dx / Aw, I_L = int (x - LCF)^2 b dx, BM_L = I_L / V [3]_.
    Form coefficients use L = the table's extent, B = the largest waterline beam, T = the
    design draft: CB = V/(L B T), CM = A_max/(B T) with A_max the largest sectional area
    (searched on a dense PCHIP-interpolated set of sections), CP = V/(A_max L), CWP = Aw/(L B).

    Raises
    ------
    ValueError if the table encloses no volume (all half-breadths zero).
    """
    x, z, y = table.stations, table.waterlines, table.half_breadths
    beam_x, _, area_x, moment_x = _section_properties(y, z)
    # the integrals along x in one Simpson call (row by row the same arithmetic as one call each)
    volume, awp, first_area, first_moment, first_beam = (
        float(v) for v in simpson(np.stack([area_x, beam_x, x * area_x, moment_x, x * beam_x]), x))
    _check_volume(table, volume, awp)
    lcb = first_area / volume
    kb = first_moment / volume
    lcf = first_beam / awp
    i_l = float(simpson((x - lcf) ** 2 * beam_x, x))

    a_max = float(max(_dense_area(table).max(), area_x.max()))

    length, beam, draft = table.length, float(beam_x.max()), table.draft
    wetted = _wetted_surface(x, z, y)
    cb = volume / (length * beam * draft)
    _check_form(table, cb, wetted)
    logger.debug("%s: V = %.6g m^3, S = %.6g m^2", table.name, volume, wetted)
    return Hydrostatics(
        volume=volume,
        displacement=rho * volume,
        lcb=lcb,
        kb=kb,
        waterplane_area=awp,
        lcf=lcf,
        i_l=i_l,
        bm_l=i_l / volume,
        wetted_surface=wetted,
        cb=cb,
        cp=volume / (a_max * length),
        cm=a_max / (beam * draft),
        cwp=awp / (length * beam),
        length=length,
        beam=beam,
        draft=draft,
        rho=float(rho),
    )


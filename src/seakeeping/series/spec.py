"""A ``series:`` config entry expanded into numbered variants and fixed-size batches.

Variant order (what makes batches stable): the Cartesian product of the parameter axes with
``cb`` (or ``alpha``) as the OUTERMOST loop, then ``lcb_over_length``, ``b_over_t`` and
``l_over_b`` innermost. Variant ``v00012`` is the 13th of that order, and batch i holds variants
``i*batch .. (i+1)*batch - 1``. A batch's settings (:func:`batch_settings`) list its own variants
and the computation settings only, so appending values to the outermost axis (or raising a
range's ``stop`` with ``num`` on that axis) leaves every full earlier batch unchanged: Snakemake
(rerun trigger ``params``) recomputes only the new batches and the last, partial one. Any other
change (a value inserted on an inner axis, another ``froude`` list) renumbers the variants and
recomputes every batch, as it must.

Nothing here is expensive: the Snakefile calls it at parse time to know how many batches exist.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from seakeeping.conventions import fn_tag

#: Parameter axes in loop order, outermost first (see the module docstring).
AXES = ("cb", "alpha", "lcb_over_length", "b_over_t", "l_over_b")
#: Per-form axes: required, optional.
FORM_AXES = {
    "amecrc": (("l_over_b", "b_over_t", "cb"), ("lcb_over_length",)),
    "wigley": (("l_over_b", "b_over_t"), ("cb", "alpha")),
}
#: Keys of a series entry that its results depend on (``title`` and ``write_offsets`` do not).
COMPUTE_KEYS = ("form", "length", "froude", "frequency_hz", "kyy_over_length", "kg_over_draft", "rho")
#: Global config keys that the series results depend on (as for the hulls).
GLOBAL_KEYS = ("g", "sections", "terms", "theory", "transom", "frequencies", "excitation", "section_method")


class SeriesError(ValueError):
    """A ``series:`` entry that passed the schema but is inconsistent (message names the key).

    A ValueError like ``seakeeping.io.config.ConfigError`` (this layer is below ``io``)."""


def axis_values(spec: Sequence[float] | Mapping[str, Any] | None) -> list[float] | None:
    """The values of one parameter axis: a list as given, or ``{start, stop, num}`` equally spaced.

    Values are rounded to 12 significant digits so that 0.1 + 0.2 noise does not enter file
    contents or hashes. None (axis not given) stays None.
    """
    if spec is None:
        return None
    if isinstance(spec, Mapping):
        values = np.linspace(float(spec["start"]), float(spec["stop"]), int(spec["num"]))
    else:
        values = np.asarray(list(spec), dtype=float)
    return [float(f"{v:.12g}") for v in values]


def reference_sea_state(config: Mapping[str, Any], entry: Mapping[str, Any]) -> dict[str, Any] | None:
    """The ``seastate:`` block's reference sea state as a series' batches use it, or None without one.

    ``{"hs_m" [m], "tp_s" [s], "spectrum", "gamma" [-], "scale" [-]}``: Hs and Tp at full scale,
    the spectrum of the block, and λ = ``full_scale_length_m`` / ``length`` of the series entry
    (1 when it is null: the variants are taken as they are configured).
    """
    block = config.get("seastate") or {}
    reference = block.get("reference")
    if not reference:
        return None
    full = entry.get("full_scale_length_m")
    return {"hs_m": float(reference["hs_m"]), "tp_s": float(reference["tp_s"]),
            "spectrum": block.get("spectrum", "jonswap"), "gamma": float(block.get("gamma", 3.3)),
            "scale": 1.0 if full is None else float(full) / float(entry["length"])}


def check_series(name: str, entry: Mapping[str, Any], seastate: Mapping[str, Any] | None = None) -> list[str]:
    """Cross-field problems of one series entry, each naming ``series.<name>.<key>``.

    ``seastate`` is :func:`reference_sea_state` of the entry: its peak frequency 2π/Tp must lie
    inside the series' wave-frequency range at full scale (2π f / √λ) [rad/s].
    """
    where = f"series.{name}"
    problems = []
    form = entry["form"]
    required, optional = FORM_AXES[form]
    allowed = set(required) | set(optional)
    for key in AXES:
        if entry.get(key) is not None and key not in allowed:
            problems.append(f"{where}.{key}: not a parameter of form {form!r} "
                            f"(its parameters: {', '.join(sorted(allowed))})")
    for key in required:
        if entry.get(key) is None:
            problems.append(f"{where}.{key}: required for form {form!r}")
    if form == "wigley" and (entry.get("cb") is None) == (entry.get("alpha") is None):
        problems.append(f"{where}: form 'wigley' needs exactly one of cb and alpha "
                        "(CB = 0.4622 + 0.0985 alpha for the Wigley surface)")
    for key in AXES:
        values = axis_values(entry.get(key))
        if values is None:
            continue
        if len(set(values)) != len(values):
            problems.append(f"{where}.{key}: repeats a value ({values})")
        low_ok = {"l_over_b": 0.0, "b_over_t": 0.0, "cb": 0.0, "lcb_over_length": 0.0}.get(key)
        for v in values:
            if low_ok is not None and not (v > low_ok and (key not in ("cb", "lcb_over_length") or v < 1.0)):
                bound = "(0, 1)" if key in ("cb", "lcb_over_length") else "> 0"
                problems.append(f"{where}.{key}: {v:g} is outside {bound}")
                break
    low, high = entry["frequency_hz"]
    if not low < high:
        problems.append(f"{where}.frequency_hz: [{low}, {high}] must be ascending (f_min < f_max) [Hz]")
    if seastate is not None and low < high:
        wp, root = 2.0 * np.pi / seastate["tp_s"], np.sqrt(seastate["scale"])
        w_low, w_high = 2.0 * np.pi * low / root, 2.0 * np.pi * high / root
        if not w_low <= wp <= w_high:
            problems.append(
                f"{where}.full_scale_length_m: the reference sea state's peak frequency 2 pi/Tp = {wp:.3g} rad/s "
                f"(seastate.reference.tp_s = {seastate['tp_s']:g} s) lies outside the series' wave-frequency "
                f"range at full scale, {w_low:.3g}-{w_high:.3g} rad/s (frequency_hz / sqrt(lambda), "
                f"lambda = {seastate['scale']:.4g}): set full_scale_length_m or widen frequency_hz")
    tags = [fn_tag(fn) for fn in entry["froude"]]
    if len(set(tags)) != len(tags):
        problems.append(f"{where}.froude: {entry['froude']} repeats a Froude number at three decimals")
    if entry["kyy_over_length"] > 0.5:
        problems.append(f"{where}.kyy_over_length: {entry['kyy_over_length']} > 0.5 "
                        "(a radius of gyration of mass within the hull cannot exceed L/2)")
    return problems


def check_all_series(config: Mapping[str, Any]) -> None:
    """Raise :class:`SeriesError` listing every problem of the config's ``series:`` block."""
    problems = [p for name, entry in (config.get("series") or {}).items()
                for p in check_series(name, entry, reference_sea_state(config, entry))]
    if problems:
        raise SeriesError("invalid config:\n  " + "\n  ".join(problems))


def series_variants(name: str, entry: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Every variant of a series in the stable order of the module docstring.

    Returns
    -------
    list of dicts: ``variant`` (id ``v00000``...), ``index`` [-], and each axis of :data:`AXES`
    (None where the series does not vary it): ``l_over_b``, ``b_over_t`` [-], ``cb`` [-],
    ``alpha`` [-] (Wigley), ``lcb_over_length`` [-, LCB from the AP over L] (AMECRC-like form).
    """
    del name  # the id does not carry the series name (files are under results/series/<name>/)
    axes = {key: axis_values(entry.get(key)) or [None] for key in AXES}
    variants = []
    for index, combo in enumerate(itertools.product(*(axes[key] for key in AXES))):
        variants.append({"variant": f"v{index:05d}", "index": index, **dict(zip(AXES, combo))})
    return variants


def batch_count(entry: Mapping[str, Any]) -> int:
    """Number of batches (jobs) of a series: ceil(variants / batch)."""
    total = int(np.prod([len(axis_values(entry.get(k)) or [None]) for k in AXES]))
    return -(-total // int(entry["batch"]))


def batch_settings(config: Mapping[str, Any], name: str, batch: int) -> dict[str, Any]:
    """Everything batch ``batch`` of series ``name`` depends on, keys sorted (a rule param).

    ``{"series", "batch", "entry": {COMPUTE_KEYS}, "global": {GLOBAL_KEYS}, "variants": [...]}``;
    it depends on the batch's own variants only, never on the series' total size.
    """
    entry = config["series"][name]
    size = int(entry["batch"])
    variants = series_variants(name, entry)[batch * size:(batch + 1) * size]
    if not variants:
        raise SeriesError(f"series.{name}: batch {batch} is empty (the series has "
                          f"{batch_count(entry)} batches of {size})")
    settings = {
        "series": name,
        "batch": batch,
        "entry": {key: entry[key] for key in COMPUTE_KEYS},
        "global": {key: config.get(key) for key in GLOBAL_KEYS},  # None: a key before the schema default
        "variants": variants,
        "seastate": reference_sea_state(config, entry),
    }
    return json.loads(json.dumps(settings, sort_keys=True))  # plain, key-sorted (a rule param)


def amecrc_models(config: Mapping[str, Any]) -> list[str]:
    """The configured AMECRC models that a series' design charts place among their variants: the
    hulls ``amecrc-*`` whose ``published`` entry gives beam_m and draft_m (for L/B and B/T), in
    config order (:func:`seakeeping.report.series.amecrc_points`; rule figures_series' inputs)."""
    out = []
    for hull, entry in config.get("hulls", {}).items():
        published = entry.get("published") or {}
        if hull.startswith("amecrc-") and published.get("beam_m") and published.get("draft_m"):
            out.append(hull)
    return out


def batch_tag(batch: int) -> str:
    """The batch number as it appears in file names: ``0003``."""
    return f"{int(batch):04d}"

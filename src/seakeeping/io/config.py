"""The pipeline's configuration: the checks a JSON schema cannot express, and the derived values.

The schema (``workflow/schemas/config.schema.yaml``) checks types, ranges, required and unknown
keys. :func:`check_config` adds the cross-field checks (ascending frequency range, distinct
Froude-number tags, files that exist, radius of gyration and LCG inside the hull, ...), each
message naming the hull and the key. Relative paths in a config are relative to the working
directory the pipeline runs in (Snakemake's ``--directory``, by default the current directory).

:data:`RULE_KEYS` lists per rule the config keys its script reads; :func:`rule_settings` gives a
job exactly those (its params carry one text per key, :func:`rule_param_texts`), so a job is out
of date only when a key it reads changed. :func:`hull_settings` (a hull's entry plus the global
keys in :data:`HULL_JOB_KEYS`) remains for provenance records. :func:`wave_frequencies` is the single definition of the
frequency grid, used by every job that needs it.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from seakeeping.conventions import fn_tag  # re-exported: seakeeping.io.config.fn_tag keeps working
from seakeeping.io.provenance import canonical_json

#: Global config keys that a hull's results depend on (``report:`` only shapes the report).
#: ``preset`` is kept so each result records that it was made with it (its keys are filled in
#: by :func:`apply_preset` before validation, so they are hashed as well).
HULL_JOB_KEYS = ("g", "sections", "terms", "theory", "transom", "frequencies", "excitation",
                 "section_method", "mapping_terms", "frank_segments", "preset")

#: Named presets: the global keys each one fixes. ``paper`` is the seed paper's method (Ölmez &
#: Çakıcı 2022): Lewis sections, Ursell–Tasai with M = 7, Salvesen–Tuck–Faltinsen with transom
#: terms and the head-seas approximation of the excitation, so that Figures 4–45 can always be
#: regenerated as the paper made them, whatever the defaults become.
PRESETS: dict[str, dict[str, Any]] = {
    "paper": {
        "section_method": "lewis",
        "terms": 7,
        "theory": "stf",
        "transom": True,
        "excitation": "head_sea_approximation",
    },
}


#: The config keys each per-hull job reads: (keys of the hull's entry, global keys). A rule's
#: params carry exactly these, one param per key (``rule_settings``, common.smk ``rule_params``),
#: so an edit reruns only the jobs that read the edited key (``kg`` reruns motions, not geometry
#: or the sectional coefficients) and ``snakemake -n`` names the key in its reason. A script that
#: reads a key not listed here fails with KeyError: add the key to its rule's list.
#: RULE_KEYS marker: every key present (the report reads the whole config).
EVERY_KEY = ("*",)

RULE_KEYS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    # per-hull jobs ({hull} wildcard, or one rule per hull): entry keys of that hull only
    "geometry": (("length", "offsets", "rho", "source", "title"), ("sections",)),
    "figures_geometry": (("source", "title"), ("sections",)),
    # sectional_coefficients, motions, compare: one rule per hull (<rule>_<hull>), all the hull's
    # speeds in one job, so they read froude (the speeds to compute, in the order of the outputs)
    "sectional_coefficients": (
        ("frequency_hz", "froude", "length", "rho"),
        ("frank_segments", "frequencies", "g", "mapping_terms", "section_method", "terms"),
    ),
    "motions": (
        ("displacement", "frequency_hz", "froude", "kg", "kyy", "lcg", "length", "rho", "source", "title"),
        ("excitation", "frequencies", "g", "section_method", "terms", "theory", "transom"),
    ),
    "compare": (("froude", "group", "length", "source", "tested_range_hz", "title"), ("g", "groups", "report")),
    "speed_validation": (
        ("length", "lcg", "rho", "title"),
        ("frank_segments", "g", "mapping_terms", "section_method", "sections", "terms", "theory", "transom"),
    ),
    "seastate": (("frequency_hz", "length"), ("g", "seastate")),
    "reconstruction": (
        ("displacement", "frequency_hz", "froude", "kg", "kyy", "lcg", "length", "published", "rho"),
        ("excitation", "frank_segments", "frequencies", "g", "mapping_terms", "reconstruction",
         "section_method", "sections", "terms", "theory", "transom"),
    ),
    # jobs over all hulls (hull=None): the entry keys of every hull
    "particulars": (("published",), ()),
    "figures_sections": ((), ("terms",)),
    "metrics_summary": ((), ()),
    "report_pdf": ((), ()),
    # the report's sea-state figures (per sea-state hull: g scales the accelerations) and series
    # design charts (per series: the series: block, and the AMECRC models placed on them)
    "figures_seastate": ((), ("g",)),
    "figures_series": (("froude", "length", "published"), ("series",)),
    # the report is written from the whole config (build_context and the section builders read
    # every hull's entry and every block): EVERY key, so any config edit redoes the report only
    "report_html": (EVERY_KEY, EVERY_KEY),
    # series jobs read their own batch of the series: block (series_common.smk: batch_settings,
    # a param of its own) and no hull entry
    "series_batch": ((), ()),
    "series_offsets": ((), ()),
    "series_summary": ((), ()),
    # the appendix "Choice of methods" reads the whole entries of the hulls with tank data and the
    # method keys (common.smk comparison_settings, a param of its own)
    "method_comparison": ((), ()),
}


def _keys(keys: tuple[str, ...], mapping: Mapping[str, Any], exclude: tuple[str, ...] = ()) -> list[str]:
    return sorted(k for k in mapping if k not in exclude) if keys == EVERY_KEY else list(keys)


def rule_settings(config: Mapping[str, Any], hull: str | None, rule: str) -> dict[str, Any]:
    """The part of the config that ``rule``'s job reads (:data:`RULE_KEYS`), keys sorted:
    ``{"hull": id, "entry": {key: value}, "global": {key: value}}`` for a per-hull job (the layout
    of :func:`hull_settings`); ``hull=None`` (a job over all hulls): ``"entry"`` maps every hull id
    to its ``{key: value}``. A key not in RULE_KEYS is absent, so a script reading it fails."""
    entry_keys, global_keys = RULE_KEYS[rule]

    def entry_of(name: str) -> dict[str, Any]:
        entry = config["hulls"][name]
        return {key: entry.get(key) for key in _keys(entry_keys, entry)}

    entry = entry_of(hull) if hull is not None else {name: entry_of(name) for name in config["hulls"]}
    settings = {
        "hull": hull,
        "entry": entry,
        "global": {key: config.get(key) for key in _keys(global_keys, config, exclude=("hulls",))},
    }
    return json.loads(canonical_json(settings))


def rule_config(config: Mapping[str, Any], hull: str | None, rule: str) -> dict[str, Any]:
    """:func:`rule_settings` in the config's own layout, ``{**globals, "hulls": {id: entry}}``, for
    library functions that take a config (seastate, the report)."""
    settings = rule_settings(config, hull, rule)
    hulls = {hull: settings["entry"]} if hull is not None else settings["entry"]
    return {**settings["global"], "hulls": hulls}


def rule_param_texts(config: Mapping[str, Any], hull: str | None, rule: str) -> dict[str, str]:
    """One text per key of :func:`rule_settings`, ``"hulls.<id>.kg = 0.05"`` / ``"g = 9.81"``, by param
    name (``kg``, ``global_g``): as Snakemake params, a changed value is named in the rerun reason.
    For a job over all hulls (``hull=None``) an entry key's text lists every hull's value."""
    settings = rule_settings(config, hull, rule)
    if hull is not None:
        texts = {key: f"hulls.{hull}.{key} = {canonical_json(value)}" for key, value in settings["entry"].items()}
    else:
        keys = sorted({key for entry in settings["entry"].values() for key in entry})
        texts = {key: "; ".join(f"hulls.{name}.{key} = {canonical_json(entry.get(key))}"
                                for name, entry in settings["entry"].items()) for key in keys}
    texts.update({f"global_{key}": f"{key} = {canonical_json(value)}" for key, value in settings["global"].items()})
    return texts


class ConfigError(ValueError):
    """A config that passed the schema but is inconsistent; the message lists every problem."""


def hull_settings(config: Mapping[str, Any], hull: str) -> dict[str, Any]:
    """The config entries that produce ``hull``'s results: its ``hulls:`` entry and the globals.

    Keys are sorted at every level, so that reordering keys in the YAML file changes neither the
    settings nor (as a Snakemake rule param) makes a job look out of date.
    """
    settings = {
        "hull": hull,
        "entry": config["hulls"][hull],
        "global": {key: config.get(key) for key in HULL_JOB_KEYS},
    }
    return json.loads(canonical_json(settings))


def apply_preset(config: dict[str, Any], source: str = "config") -> dict[str, Any]:
    """Fill in the keys of the config's ``preset`` (in place, before schema validation).

    A key the config sets to the preset's value is fine; a key it sets to another value is a
    :class:`ConfigError` naming both (``preset: paper`` fixes ``theory: stf``, the config says
    ``theory: ordinary``), listing every conflict. Must run on the config as written, before
    the schema fills in defaults (a default is no contradiction). No preset, or ``null``: the
    config is returned unchanged. An unknown preset name is left for the schema to reject.

    Parameters
    ----------
    config : the configuration as read from YAML (mutated and returned)
    source : how to name the config in messages (e.g. its file name)
    """
    name = config.get("preset")
    if name is None or name not in PRESETS:
        return config
    problems = [
        f"{source}: preset: {name} fixes {key}: {_yaml(value)}, but the config says "
        f"{key}: {_yaml(config[key])} (remove one of the two)"
        for key, value in PRESETS[name].items()
        if key in config and config[key] != value
    ]
    if problems:
        raise ConfigError("invalid config:\n  " + "\n  ".join(problems))
    config.update(PRESETS[name])
    return config


def _yaml(value: Any) -> str:
    return json.dumps(value) if isinstance(value, bool) or value is None else str(value)


def wave_frequencies(frequency_hz: tuple[float, float], count: int) -> np.ndarray:
    """Wave frequencies [Hz]: ``count`` values equally spaced from ``frequency_hz[0]`` to ``[1]``.

    Parameters
    ----------
    frequency_hz : (f_min, f_max) [Hz], the hull's ``frequency_hz`` config entry
    count : number of frequencies, the global ``frequencies`` config entry
    """
    low, high = (float(f) for f in frequency_hz)
    return np.linspace(low, high, int(count))


def wave_omega(frequency_hz: tuple[float, float], count: int) -> np.ndarray:
    """Wave circular frequencies omega = 2 pi f [rad/s] of :func:`wave_frequencies`."""
    return 2.0 * np.pi * wave_frequencies(frequency_hz, count)


def check_config(config: Mapping[str, Any], base: str | os.PathLike | None = None) -> None:
    """Raise :class:`ConfigError` listing every cross-field problem of a schema-valid config.

    Parameters
    ----------
    config : the config after schema validation (defaults filled in)
    base : directory that relative paths are resolved against (default: the working directory)
    """
    root = Path(base) if base is not None else Path.cwd()
    problems: list[str] = []
    for hull, entry in config["hulls"].items():
        problems.extend(f"hulls.{hull}.{msg}" for msg in _hull_problems(entry, root))
    problems.extend(_report_problems(config.get("report", {}), config["hulls"]))
    from seakeeping.report.groups import group_problems

    problems.extend(group_problems(config))  # hulls.<id>.group names a defined group (issue 12)
    if config.get("seastate"):
        from seakeeping.seastate.pipeline import seastate_problems

        problems.extend(seastate_problems(config, root))
    if problems:
        raise ConfigError("invalid config:\n  " + "\n  ".join(problems))


def _hull_problems(entry: Mapping[str, Any], root: Path) -> list[str]:
    from seakeeping.report.groups import tested_range_problem  # the groups' check too

    problems = []
    low, high = entry["frequency_hz"]
    if not low < high:
        problems.append(f"frequency_hz: [{low}, {high}] must be ascending (f_min < f_max) [Hz]")
    tags = [fn_tag(fn) for fn in entry["froude"]]
    repeated = sorted({t for t in tags if tags.count(t) > 1})
    if repeated:
        problems.append(
            f"froude: {entry['froude']} repeats Fn {', '.join(repeated)} at three decimals "
            "(file names carry Fn as fn-X.XXX)"
        )
    length = entry["length"]
    if entry["kyy"] > length / 2:
        problems.append(
            f"kyy: {entry['kyy']} m exceeds half the length L/2 = {length / 2} m "
            "(a radius of gyration of mass within the hull cannot)"
        )
    tested = tested_range_problem(entry.get("tested_range_hz"))
    if tested:
        problems.append(f"tested_range_hz: {tested}")
    lcg = entry.get("lcg")
    if lcg is not None and not 0.0 <= lcg <= length:
        problems.append(f"lcg: {lcg} m from AP lies outside the hull, [0, L = {length}] m")
    if not (root / entry["offsets"]).is_file():
        problems.append(f"offsets: file {entry['offsets']!r} not found (relative to {root})")
    for i, path in enumerate(entry.get("experiments", [])):
        if not (root / path).is_file():
            problems.append(f"experiments[{i}]: file {path!r} not found (relative to {root})")
    return problems


def _report_problems(report: Mapping[str, Any], hulls: Mapping[str, Any]) -> list[str]:
    problems = []
    if "tested_range_hz" in report:
        low, high = report["tested_range_hz"]
        if not low < high:
            problems.append(
                f"report.tested_range_hz: [{low}, {high}] must be ascending (f_min < f_max) [Hz]"
            )
    lewis = report.get("lewis_fit_hull")
    if lewis is not None and lewis not in hulls:
        problems.append(f"report.lewis_fit_hull: {lewis!r} is not a configured hull")
    for hull in report.get("figure_order", []):
        if hull not in hulls:
            problems.append(f"report.figure_order: {hull!r} is not a configured hull")
    return problems

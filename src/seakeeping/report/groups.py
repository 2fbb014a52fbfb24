"""Report groups (issue 12, item 1): the report's hull sections are written for whatever the config holds.

Each hull's ``group`` names an entry of the top-level ``groups:`` block (title, text, tested range,
where its body plans go); the report has one section per group that has hulls, in the order of
``groups:``, headed by the group's title and opened by its text. A hull without ``group`` is in
:data:`DEFAULT_GROUP` (``other``: "Other hulls", no text, its body plan in Figure 2, no tested
range) unless the config defines that group itself. So a user's own hull gets a section of its own
(or the default one), never the shipped series' prose or their tank's tested range.

Within a group the hulls follow ``report.figure_order`` (those listed first, in its order), then
the config's order; figures are numbered on across the groups from ``report.first_figure_number``.

The tested range shaded on a hull's RAO figures (:func:`tested_range_hz`): the hull's own
``tested_range_hz``, else its group's; a hull without ``group`` (when ``groups.other`` is not
defined) keeps the rule from before groups (``report.tested_range_hz`` when it is listed in
``report.figure_order``), so an older config draws the same figures.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

#: The group of a hull without ``group:``.
DEFAULT_GROUP = "other"

#: The default group's entry when the config does not define it (schema defaults otherwise).
_DEFAULTS = {"title": "", "text": "", "tested_range_hz": None, "bodyplans": "figure_2"}
_OTHER = {**_DEFAULTS, "title": "Other hulls"}


@dataclass
class Group:
    """One report group: its id, entry (defaults filled in) and hulls in report order."""

    id: str
    title: str
    text: str
    tested_range_hz: list[float] | None
    bodyplans: str  # "figure_2" or "section"
    hulls: list[str] = field(default_factory=list)

    @property
    def paragraphs(self) -> list[str]:
        """The text's paragraphs (one per non-blank line)."""
        return [p.strip() for p in self.text.splitlines() if p.strip()]


def group_of(config: Mapping[str, Any], hull: str) -> str:
    """The group id of ``hull`` (its ``group``, else :data:`DEFAULT_GROUP`)."""
    return config["hulls"][hull].get("group") or DEFAULT_GROUP


def group_entry(config: Mapping[str, Any], group: str) -> dict[str, Any]:
    """The ``groups.<group>`` entry with its defaults (the built-in one for an undefined ``other``)."""
    defined = (config.get("groups") or {}).get(group)
    if defined is None:
        if group != DEFAULT_GROUP:
            raise KeyError(f"group {group!r} is not in groups (known: {', '.join(known_groups(config))})")
        return dict(_OTHER)
    return {**_DEFAULTS, **defined}


def known_groups(config: Mapping[str, Any]) -> list[str]:
    """The ids a hull's ``group`` may name: the ``groups:`` block's, then :data:`DEFAULT_GROUP`."""
    ids = list(config.get("groups") or {})
    return ids + ([DEFAULT_GROUP] if DEFAULT_GROUP not in ids else [])


def group_problems(config: Mapping[str, Any]) -> list[str]:
    """Config errors of the groups: a hull naming a group that is not defined, one line each."""
    known = known_groups(config)
    problems = []
    for hull, entry in config["hulls"].items():
        group = entry.get("group")
        if group is not None and group not in known:
            problems.append(f"hulls.{hull}.group: {group!r} is not in groups (known: {', '.join(known)})")
    for group, entry in (config.get("groups") or {}).items():
        problem = tested_range_problem((entry or {}).get("tested_range_hz"))
        if problem:
            problems.append(f"groups.{group}.tested_range_hz: {problem}")
    return problems


def tested_range_problem(tested) -> str | None:
    """What is wrong with a ``tested_range_hz`` value (a hull's or a group's), None if nothing:
    it must be empty or an ascending pair [f_min, f_max] [Hz]."""
    if tested and (len(tested) != 2 or not tested[0] < tested[1]):
        return f"{tested} must be [] or ascending [f_min, f_max] [Hz]"
    return None


def report_groups(config: Mapping[str, Any]) -> list[Group]:
    """The groups that have hulls, in the order of ``groups:`` (an undefined ``other`` last), each
    with its hulls in report order (``report.figure_order`` first, then the config's order)."""
    order = list((config.get("report") or {}).get("figure_order") or [])
    hulls = sorted(config["hulls"], key=lambda h: order.index(h) if h in order else len(order))  # stable: config order
    members: dict[str, list[str]] = {}
    for hull in hulls:
        members.setdefault(group_of(config, hull), []).append(hull)
    ids = [g for g in known_groups(config) if g in members]
    out = []
    for gid in ids:
        entry = group_entry(config, gid)
        out.append(Group(gid, entry["title"] or gid, entry["text"] or "", entry["tested_range_hz"] or None,
                         entry["bodyplans"] or "figure_2", members[gid]))
    return out


def tested_range_hz(config: Mapping[str, Any], hull: str) -> list[float] | None:
    """Wave-frequency range [Hz] shaded on ``hull``'s RAO figures, or None (module docstring).

    Reads ``hulls.<hull>.tested_range_hz`` and ``group``, ``groups.<group>.tested_range_hz`` and,
    for a hull without ``group``, ``report.tested_range_hz`` and ``report.figure_order``.
    """
    entry = config["hulls"][hull]
    own = entry.get("tested_range_hz")
    if own is not None:
        return list(own) or None
    if entry.get("group") or DEFAULT_GROUP in (config.get("groups") or {}):
        return group_entry(config, group_of(config, hull))["tested_range_hz"] or None
    report = config.get("report") or {}  # no group: the rule from before groups
    order = report.get("figure_order") or []
    tested = report.get("tested_range_hz")
    return list(tested) if tested and (not order or hull in order) else None

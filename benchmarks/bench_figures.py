"""CPU of the figure-drawing jobs (compare_<hull>, speed_validation, figures_geometry, figures_sections), per figure kind.

Run by hand from the repository root after ``.venv/bin/snakemake -j2`` (not a test)::

    .venv/bin/python benchmarks/bench_figures.py                 # capture the jobs, time them, 3 rounds
    .venv/bin/python benchmarks/bench_figures.py --profile compare_wigley_iii   # cProfile one job
    git archive 67d663d src | tar -x -C /tmp/before                      # an older commit's code,
    .venv/bin/python benchmarks/bench_figures.py --reuse --src /tmp/before/src  # on the same jobs

It reruns the jobs once through Snakemake, in this process, with ``ScriptRunner.run`` replaced by
one that keeps each job's ``snakemake`` object (the one :mod:`seakeeping.io.jobs` gives the script)
and runs it inline (``--forcerun <jobs> --until <jobs>``: their outputs are then rewritten by
this script, not Snakemake, so its next run may redo the jobs after them once). Then it runs each
job's unchanged script in this process (``runpy``, as a pool worker does) ``--rounds`` times and
prints the median CPU seconds per rule and per figure kind: the time spent inside
``save_svg`` (layout + SVG + PDF), split from the rest (building the figure, metrics, reading).
CPU seconds, not wall: the 2-core machine is shared, so wall times depend on the other users.
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pickle
import pstats
import resource
import runpy
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The rules timed here (a ``compare_<hull>`` per hull, the rest one job each or per hull).
RULES = ("compare_", "speed_validation", "figures_geometry", "figures_sections")
CAPTURE = ROOT / "benchmarks" / "out" / "figure_jobs.pickle"


def _cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def capture() -> dict[str, tuple[str, object]]:
    """``{job name: (script, snakemake object)}`` of every job of :data:`RULES`, from one Snakemake run."""
    from seakeeping.io import jobs

    os.chdir(ROOT)
    kept: dict[str, tuple[str, object]] = {}

    def keep(self, job):
        script, smk = self.script_and_snakemake(job)
        name = f"{job['rule']}:{job['wildcards'].get('hull', '') if hasattr(job['wildcards'], 'get') else ''}"
        kept[name] = (script, smk)
        outcome = jobs.execute(script, smk, os.getcwd(), "inline")  # Snakemake removed its outputs
        if outcome["status"] != "ok":
            raise jobs.JobError(f"{name}: {outcome}")

    from snakemake.cli import main

    rules = _rule_names()
    jobs.ScriptRunner.run = keep
    try:
        main(["-j1", "-q", "--forcerun", *rules, "--until", *rules, "--force-use-threads"])
    except SystemExit as stop:
        if stop.code not in (None, 0):
            sys.exit(f"snakemake failed ({stop.code}): run `.venv/bin/snakemake -j2` first")
    CAPTURE.parent.mkdir(parents=True, exist_ok=True)
    CAPTURE.write_bytes(pickle.dumps(kept))
    return kept


def _rule_names() -> list[str]:
    import subprocess

    listed = subprocess.run([str(Path(sys.executable).with_name("snakemake")), "--list-rules"], cwd=ROOT,
                            capture_output=True, text=True, check=True).stdout.split()
    return [r for r in listed if r.startswith(RULES)]


class _SaveTimer:
    """CPU seconds spent in ``save_svg`` per figure kind (the output file's name after its ``fn-<tag>_``)."""

    def __init__(self):
        from seakeeping.report import figures

        self.figures, self.original = figures, figures.save_svg
        self.seconds: dict[str, float] = defaultdict(float)
        self.count: dict[str, int] = defaultdict(int)

    def __enter__(self):
        original = self.original

        def timed(fig, path, *args, **kwargs):
            start = _cpu()
            try:
                return original(fig, path, *args, **kwargs)
            finally:
                kind = _kind(path)
                self.seconds[kind] += _cpu() - start
                self.count[kind] += 1

        from seakeeping.report import speed  # imports save_svg by name

        self.modules = (self.figures, speed)
        for module in self.modules:
            module.save_svg = timed
        return self

    def __exit__(self, *exc):
        for module in self.modules:
            module.save_svg = self.original


def _kind(path) -> str:
    stem = Path(path).stem
    stem = stem.split("_", 1)[1] if stem.startswith("fn-") and "_" in stem else stem
    return stem


def run_job(script: str, smk) -> float:
    from seakeeping.io.jobs import _matplotlib_state

    start = _cpu()
    with _matplotlib_state():
        runpy.run_path(script, init_globals={"snakemake": smk}, run_name="__main__")
    return _cpu() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--src", type=Path, default=ROOT / "src",
                        help="the package's source to time, e.g. an older commit's (git archive <commit> src)")
    parser.add_argument("--reuse", action="store_true", help="reuse the captured jobs of the last run")
    parser.add_argument("--profile", metavar="RULE", help="cProfile the jobs of rules starting with RULE")
    parser.add_argument("--filter", help="regular expression on the function names --profile prints")
    parser.add_argument("--sort", default="cumulative", help="pstats sort key of --profile (cumulative, tottime)")
    args = parser.parse_args()
    os.chdir(ROOT)
    sys.path.insert(0, str(args.src.resolve()))
    kept = pickle.loads(CAPTURE.read_bytes()) if args.reuse and CAPTURE.exists() else capture()
    import matplotlib
    import pandas  # noqa: F401 (preloaded in the pool's workers too)

    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401 (imported once, as the pool's forkserver does)

    if args.profile:
        chosen = {k: v for k, v in kept.items() if k.startswith(args.profile)}
        profile = cProfile.Profile()
        profile.enable()
        for script, smk in chosen.values():
            run_job(script, smk)
        profile.disable()
        stats = pstats.Stats(profile).sort_stats(args.sort)
        stats.print_stats(args.filter or "", 45) if args.filter else stats.print_stats(45)
        return
    for script, smk in kept.values():  # warm: imports and font caches, as in a worker after its first job
        run_job(script, smk)
        break
    per_rule: dict[str, list[float]] = defaultdict(list)
    per_kind: dict[str, list[float]] = defaultdict(list)
    counts: dict[str, int] = {}
    for _ in range(args.rounds):
        totals: dict[str, float] = defaultdict(float)
        with _SaveTimer() as saves:
            for name, (script, smk) in kept.items():
                rule = name.split(":")[0]
                rule = "compare_<hull>" if rule.startswith("compare_") else rule
                totals[rule] += run_job(script, smk)
        for rule, seconds in totals.items():
            per_rule[rule].append(seconds)
        for kind, seconds in saves.seconds.items():
            per_kind[kind].append(seconds)
            counts[kind] = saves.count[kind]
    load = os.getloadavg()[0]
    print(f"code: {sys.modules['seakeeping.report.figures'].__file__}")
    print(f"{len(kept)} jobs, {args.rounds} rounds, load average {load:.2f} (2 cores, shared: pessimistic)")
    print(f"{'rule':<24} {'CPU [s] (median, all its jobs)':>32}")
    for rule, values in sorted(per_rule.items()):
        print(f"{rule:<24} {statistics.median(values):>32.3f}")
    print(f"\n{'figure kind (save_svg)':<24} {'n':>5} {'CPU [s] total':>14} {'[ms] each':>10}")
    for kind, values in sorted(per_kind.items()):
        median = statistics.median(values)
        print(f"{kind:<24} {counts[kind]:>5} {median:>14.3f} {1000 * median / counts[kind]:>10.1f}")
    print(f"\nsave_svg total {sum(statistics.median(v) for v in per_kind.values()):.3f} s CPU; "
          f"{time.strftime('%H:%M:%S')}")


if __name__ == "__main__":
    main()

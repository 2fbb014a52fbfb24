"""Time the whole pipeline: `snakemake -j2` from a clean results/ and a no-op rerun.

Run by hand from the repository root (not a test)::

    .venv/bin/python benchmarks/bench_pipeline.py                 # the shipped config, to the report
    .venv/bin/python benchmarks/bench_pipeline.py --configfile tests/data/tiny/config.yaml

It copies the workflow and the data to a temporary directory (the repository's results/ are left
alone), runs `snakemake -j2` there twice and prints both wall-clock times with the targets of
issues 14 and 10: <= 25 s from clean, <= 3 s for the rerun that has nothing to do, then per rule
the jobs' summed wall and CPU seconds and the load average. "CPU of all its processes" counts
Snakemake, its jobs and the worker pool (this script adopts the pool's forkserver when Snakemake
exits, Linux's child subreaper, so its CPU counts too): on the shared 2-core machine the wall
times depend on the other users, the CPU seconds much less. A validation job runs in a persistent
worker (seakeeping.io.jobs), which measures its wall and CPU itself (no start-up to include) into
benchmarks/out/<log path>.tsv; a `script:` rule a user adds gets Snakemake's TSV (its process
start-up included; the shipped workflow has none).
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COPIED = ("Snakefile", "workflow", "profiles", "config", "data", "tests/data")
TARGETS_S = {"clean": 25.0, "no-op": 3.0}  # issue 14 item 5 (all hulls, figures, HTML, PDF); issue 10


def _children_cpu() -> float:
    """CPU seconds [s] of every waited-for descendant so far (user + system)."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _adopt_orphans() -> None:
    """Become the subreaper of the run (Linux): the worker pool's forkserver, which Snakemake does
    not wait for, is re-parented here when Snakemake exits, so its CPU (and its workers') counts."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER
    except (OSError, AttributeError):
        pass


def _reap(timeout_s: float = 10.0) -> None:
    """Wait for the adopted processes (the forkserver exits when Snakemake has)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            pid, _ = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            time.sleep(0.02)


def run(workdir: Path, args: list[str]) -> tuple[float, float, str]:
    """Wall-clock seconds, CPU seconds of all its processes and output of one snakemake run in
    ``workdir`` (fails loudly)."""
    command = [str(Path(sys.executable).with_name("snakemake")), *args]
    cpu = _children_cpu()
    start = time.perf_counter()
    done = subprocess.run(command, cwd=workdir, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    _reap()
    if done.returncode != 0:
        sys.exit(f"snakemake failed ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return elapsed, _children_cpu() - cpu, done.stdout + done.stderr


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configfile", help="config relative to the repository root (default: the shipped one)")
    parser.add_argument("--jobs", "-j", type=int, default=2)
    parser.add_argument("--keep", type=Path, help="run in this (new) directory and keep it, results included")
    parser.add_argument("targets", nargs="*", help="snakemake targets (default: rule all)")
    options = parser.parse_args()

    with tempfile.TemporaryDirectory(prefix="bench_pipeline_") as tmp:
        workdir = options.keep or Path(tmp)
        if options.keep:
            workdir.mkdir(parents=True)
        for name in COPIED:
            source, dest = ROOT / name, workdir / name
            if source.is_dir():
                shutil.copytree(source, dest, ignore=shutil.ignore_patterns("__pycache__"))
            elif source.exists():
                dest.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(source, dest)
        args = [f"-j{options.jobs}", *options.targets]
        if options.configfile:
            args += ["--configfile", options.configfile]
        _adopt_orphans()
        times, cpus = {}, {}
        times["clean"], cpus["clean"], _ = run(workdir, args)
        times["no-op"], cpus["no-op"], output = run(workdir, args)
        if "Nothing to be done" not in output:
            sys.exit(f"the rerun was not a no-op:\n{output[-3000:]}")
        jobs = sum(1 for _ in (workdir / "logs").rglob("*.log"))
        print(f"config: {options.configfile or 'config/config.yaml'}, -j{options.jobs}, {jobs} job logs")
        for name, seconds in times.items():
            verdict = "ok" if seconds <= TARGETS_S[name] else "OVER TARGET"
            print(f"{name:>6}: {seconds:6.1f} s  (target <= {TARGETS_S[name]:.0f} s: {verdict}); "
                  f"CPU of all its processes {cpus[name]:6.1f} s")
        print_rule_times(workdir / "benchmarks")
        print("load average (1, 5, 15 min) at the end: " + ", ".join(f"{x:.2f}" for x in os.getloadavg()))


def print_rule_times(folder: Path) -> None:
    """Per benchmark folder (the rule's stage): jobs, summed wall-clock and CPU seconds of its jobs."""
    import pandas as pd

    by_rule: dict[str, list] = {}
    for tsv in folder.rglob("*.tsv"):
        parts = tsv.relative_to(folder).parts
        parts = parts[1:] if parts[0] == "out" else parts
        rule = parts[0].removesuffix(".tsv")
        by_rule.setdefault(rule, []).append(pd.read_csv(tsv, sep="\t", na_values=["NA"]))
    totals = [0, 0.0, 0.0]
    for rule, frames in sorted(by_rule.items()):
        table = pd.concat(frames)
        runner = "/".join(sorted(set(table["runner"].fillna("script")))) if "runner" in table else "script"
        print(f"  {rule:>17}: {len(frames):3d} jobs, wall {table['s'].sum():6.1f} s, "
              f"cpu {table['cpu_time'].sum():6.1f} s  ({runner})")
        totals = [totals[0] + len(frames), totals[1] + table["s"].sum(), totals[2] + table["cpu_time"].sum()]
    print(f"  {'all':>17}: {totals[0]:3d} jobs, wall {totals[1]:6.1f} s, cpu {totals[2]:6.1f} s "
          "(pool: measured in the worker; script: Snakemake's benchmark, start-up included)")


if __name__ == "__main__":
    main()

"""Time the pipeline's serial tail, report_html then report_pdf, and the figure jobs moved out of it.

Run by hand from the repository root after ``.venv/bin/snakemake -j2`` (not a test)::

    .venv/bin/python benchmarks/bench_report.py                   # 3 rounds of each job
    .venv/bin/python benchmarks/bench_report.py --profile 25      # and a cProfile of each, top 25

The jobs run their scripts in the worker pool (seakeeping.io.jobs), so this reruns them once
through Snakemake (``--forcerun``) with the pool's ``ScriptRunner.run`` wrapped to keep each job's
``snakemake`` object (pickled, as the pool sends it). Then each job's script runs again, in its own
Python process that first imports what a pool worker has imported (``seakeeping.io.jobs.PRELOAD``),
so the numbers are the job's own cost in a worker: its wall-clock and CPU seconds (the process and
the children it waited for: report_pdf's layout process, report_html's figure PDFs before issue 14
item 5) around the script alone. Prints per job the median and the load average: on the shared
2-core machine wall times depend on the other users, CPU seconds much less. The outputs are
rewritten by each run, outside Snakemake (same bytes but the report's generated time): the next
``snakemake`` run redoes report_pdf once.
"""

from __future__ import annotations

import argparse
import os
import pickle
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The jobs timed, in run order (the HTML reads the figures, the PDF the HTML): rule -> one job's wildcards.
JOBS = ("figures_seastate", "figures_series", "report_html", "report_pdf")

_CAPTURE = r"""
import os, pickle, sys
from seakeeping.io import jobs

original = jobs.ScriptRunner.run
out = sys.argv[1]

def run(self, job):
    script, smk = self.script_and_snakemake(job)
    name = job["rule"] + "".join("." + str(v) for v in job["wildcards"])
    with open(os.path.join(out, name + ".pickle"), "wb") as handle:
        pickle.dump((script, smk, os.getcwd()), handle)
    return original(self, job)

jobs.ScriptRunner.run = run
from snakemake.cli import main
main(sys.argv[2:])
"""

_RUN = r"""
import cProfile, importlib, io, pickle, pstats, runpy, sys, time
from seakeeping.io.jobs import PRELOAD, _cpu_seconds as cpu
for name in PRELOAD:
    importlib.import_module(name)
with open(sys.argv[1], "rb") as handle:
    script, smk, cwd = pickle.load(handle)
top = int(sys.argv[2])

profile = cProfile.Profile() if top else None
start, cpu_start = time.perf_counter(), cpu()
if profile:
    profile.enable()
runpy.run_path(script, init_globals={"snakemake": smk}, run_name="__main__")
if profile:
    profile.disable()
wall, used = time.perf_counter() - start, cpu() - cpu_start
if profile:
    text = io.StringIO()
    pstats.Stats(profile, stream=text).sort_stats("cumulative").print_stats(top)
    print(text.getvalue(), file=sys.stderr)
print(f"{wall:.4f} {used:.4f}")
"""


def capture(into: Path) -> dict[str, Path]:
    """Each job's pickled ``snakemake`` object (its first job per rule), from one real run."""
    command = [sys.executable, "-c", _CAPTURE, str(into), "-j1", "-q", "--forcerun", *JOBS, "--until", "report_pdf"]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"snakemake failed ({done.returncode}); run `snakemake -j2` first:\n{done.stderr[-3000:]}")
    found = {}
    for path in sorted(into.glob("*.pickle")):
        rule = path.name.split(".")[0]
        if rule in JOBS and rule not in found:
            found[rule] = path
    return found


def run(job: Path, top: int = 0) -> tuple[float, float, str]:
    """Wall-clock and CPU seconds of one job's script in a fresh, preloaded process (and its profile)."""
    done = subprocess.run([sys.executable, "-c", _RUN, str(job), str(top)], cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{job.name} failed ({done.returncode}):\n{done.stderr[-3000:]}")
    wall, cpu = map(float, done.stdout.split()[-2:])
    return wall, cpu, done.stderr


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--profile", type=int, default=0, metavar="N", help="print each job's cProfile, top N")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench_report_") as tmp:
        jobs = capture(Path(tmp))
        times: dict[str, list[tuple[float, float]]] = {rule: [] for rule in jobs}
        for _ in range(options.rounds):
            for rule, job in jobs.items():
                times[rule].append(run(job)[:2])
        profiles = {rule: run(job, options.profile)[2] for rule, job in jobs.items()} if options.profile else {}
    print(f"median of {options.rounds} runs each, in a preloaded process [s] (load average {os.getloadavg()[0]:.2f}):")
    for rule, runs in times.items():
        print(f"  {rule:18s} wall {statistics.median(w for w, _ in runs):6.2f}  "
              f"cpu {statistics.median(c for _, c in runs):6.2f}  (one job)")
    tail = [rule for rule in ("report_html", "report_pdf") if rule in times]
    print(f"  serial tail ({' + '.join(tail)}): wall "
          f"{sum(statistics.median(w for w, _ in times[r]) for r in tail):.2f}")
    for rule, text in profiles.items():
        print(f"\n=== {rule} ===\n{text}")


if __name__ == "__main__":
    main()

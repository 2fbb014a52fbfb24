"""Time a systematic series through `snakemake -j2`: clean run, no-op rerun, appended variants.

Run by hand from the repository root (not a test)::

    .venv/bin/python benchmarks/bench_series.py                                   # 1,000 variants
    .venv/bin/python benchmarks/bench_series.py --configfile config/examples/series-10000.yaml

The workflow and data are copied to a temporary directory (the repository's results/ are left
alone). Prints the wall time [s] of the clean run, of the no-op rerun, and the peak resident
memory [MB] of the whole process tree (snakemake and its jobs, sampled every 0.2 s), then appends
one value to the series' outermost axis (cb) and counts the batch jobs a dry run would start
(only the new batches and the last, partial one may rerun). Targets of issue 14 on the 2-core
machine: 1,000 variants x 2 speeds x 200 frequencies <= 60 s, <= 2 GB; 10,000 <= 480 s;
no-op <= 3 s. A shared machine makes the numbers pessimistic.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil
import yaml

from seakeeping.series.spec import axis_values, batch_count

ROOT = Path(__file__).resolve().parents[1]
COPIED = ("Snakefile", "workflow", "profiles", "config", "data")
TARGETS = {"config/examples/series-1000.yaml": 60.0, "config/examples/series-10000.yaml": 480.0}


def run(workdir: Path, args: list[str]) -> tuple[float, float, str]:
    """Wall seconds, peak tree RSS [MB] and output of one snakemake run (fails loudly)."""
    command = [str(Path(sys.executable).with_name("snakemake")), *args]
    start = time.perf_counter()
    proc = subprocess.Popen(command, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    top, peak = psutil.Process(proc.pid), 0.0
    while proc.poll() is None:
        try:
            rss = sum(p.memory_info().rss for p in [top, *top.children(recursive=True)])
            peak = max(peak, rss / 1e6)
        except psutil.Error:
            pass
        time.sleep(0.2)
    elapsed = time.perf_counter() - start
    out = proc.stdout.read()
    if proc.returncode != 0:
        sys.exit(f"snakemake failed ({proc.returncode}):\n{out[-4000:]}")
    return elapsed, peak, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configfile", default="config/examples/series-1000.yaml")
    parser.add_argument("--jobs", "-j", type=int, default=2)
    options = parser.parse_args()
    config = yaml.safe_load((ROOT / options.configfile).read_text())
    (name, entry), = config["series"].items()
    target = f"results/series/{name}/summary.csv"
    with tempfile.TemporaryDirectory(prefix="bench_series_") as tmp:
        work = Path(tmp)
        for item in COPIED:
            (shutil.copytree if (ROOT / item).is_dir() else shutil.copy)(ROOT / item, work / item)
        args = ["-j", str(options.jobs), target, "--configfile", options.configfile]
        clean, peak, _ = run(work, args)
        noop, _, _ = run(work, args)
        batches = sorted((work / "benchmarks/out/series" / name).glob("*.tsv"))
        rows = [b.read_text().splitlines()[1].split("\t") for b in batches]
        job_rss = max(float(r[2]) for r in rows)
        cpu = sum(float(r[9]) for r in rows)
        old = {**entry}
        cb = entry["cb"]
        values = axis_values(cb)
        entry["cb"] = [*values, values[-1] + (values[-1] - values[-2])]
        grown = work / "grown.yaml"
        grown.write_text(yaml.safe_dump(config))
        _, _, dry = run(work, ["-n", "-j", str(options.jobs), target, "--configfile", str(grown)])
        rerun = re.search(r"^series_batch\s+(\d+)", dry, re.M)
    size = int(old.get("batch", 250))
    total_old = len(values) * len(axis_values(old["l_over_b"])) * len(axis_values(old["b_over_t"]))
    expected = batch_count(entry) - total_old // size  # new batches plus a partial last one
    print(f"config {options.configfile}: series {name}, {len(batches)} batch jobs of {size} variants")
    print(f"clean run      {clean:7.1f} s   (target {TARGETS.get(options.configfile, float('nan')):.0f} s)")
    print(f"batch jobs' CPU time {cpu:7.1f} s in total ({cpu / (total_old * len(old['froude'])) * 1e3:.1f} ms per "
          f"variant and speed, measured in the pool's workers: no start-up)")
    print(f"no-op rerun    {noop:7.1f} s   (target 3 s)")
    print(f"peak memory    {peak:7.0f} MB  (process tree; largest job {job_rss:.0f} MB; target 2000 MB)")
    print(f"append one cb value ({total_old // len(values)} variants): the dry run starts "
          f"{rerun.group(1) if rerun else 0} series_batch job(s); {expected} expected (new batches only)")


if __name__ == "__main__":
    main()

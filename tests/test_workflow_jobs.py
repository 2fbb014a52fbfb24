"""The validation jobs in persistent workers, in a real run of the tiny config (issue 14, item 5).

The pipeline layer of the tiny config (geometry, sectional coefficients, motions, particulars and
the geometry figures): every job ran in the worker pool, in at most `-j` processes, its benchmark
measured there; editing a script reruns exactly the jobs that run it.
"""

import os
import re
import time

import pandas as pd
import pytest

from test_workflow import TINY, copy_workflow, snakemake

HULLS = ("tiny-wigley", "tiny-transom")
TARGETS = ["results/particulars.csv"] + [f"results/figures/{hull}/bodyplan.svg" for hull in HULLS] + [
    f"results/rao/{hull}/fn-{fn}.csv" for hull, fn in zip(HULLS, ("0.200", "0.285"))]
# "job geometry: wall 0.042 s, cpu 0.014 s (pool, pid 27422)", the runner's last line of a job's log
STAMP = re.compile(r"INFO seakeeping\.io\.jobs: job (\w+): wall [\d.]+ s, cpu [\d.]+ s \((\w+), pid (\d+)\)$", re.M)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    workdir = copy_workflow(tmp_path_factory.mktemp("jobs"))
    done = snakemake(workdir, *TARGETS, "-j2", "--configfile", TINY)
    return workdir, done.stdout


def test_every_job_ran_in_one_of_two_persistent_workers(run):
    workdir, _ = run
    stamps = [STAMP.search(path.read_text()) for path in sorted((workdir / "logs").rglob("*.log"))]
    assert stamps and all(stamps), [path for path, s in zip(sorted((workdir / "logs").rglob("*.log")), stamps) if not s]
    # 2 geometry + 2 sectional + 2 motions + 2 figures_geometry + particulars
    assert len(stamps) == 9
    assert {s.group(2) for s in stamps} == {"pool"}
    # -j2: two workers at most ran the nine jobs (a process per job would show nine pids)
    assert len({s.group(3) for s in stamps}) <= 2


def test_the_worker_writes_each_jobs_benchmark(run):
    workdir, _ = run
    for name in ("geometry", "sectional", "motions", "figures/geometry"):
        for hull in HULLS:
            table = pd.read_csv(workdir / f"benchmarks/out/{name}/{hull}.tsv", sep="\t")
            assert list(table["runner"]) == ["pool"]
            # the job's own seconds, > 0 and finite (30 s: loose on purpose, for a loaded machine; it
            # does not show that start-up is excluded, the runner column does); CPU <= wall up to the
            # clock's resolution (1 ms) and children's time (none here)
            assert 0 < table["s"].iloc[0] < 30 and table["cpu_time"].iloc[0] <= table["s"].iloc[0] + 0.01
    assert (workdir / "benchmarks/out/particulars.tsv").is_file()


def test_editing_a_script_reruns_its_jobs_only(run):
    workdir, _ = run
    script = workdir / "workflow/scripts/motions.py"
    script.write_text(script.read_text() + "# an edit\n")  # a touch alone reruns nothing (same checksum)
    later = time.time() + 5
    os.utime(script, (later, later))
    dry = snakemake(workdir, *TARGETS, "-n", "--configfile", TINY)
    rules = set(re.findall(r"^(?:local)?rule (\w+):", dry.stdout, flags=re.M))
    assert rules == {"motions_tiny_wigley", "motions_tiny_transom"}, dry.stdout[-3000:]
    assert "workflow/scripts/motions.py" in dry.stdout

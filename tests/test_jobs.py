"""seakeeping.io.jobs: the validation rules' scripts run in persistent workers (issue 14, item 5).

The scripts here are small stand-ins written to tmp_path; the real workflow scripts run through
the same code in tests/test_workflow.py.
"""

import os
import textwrap
from pathlib import Path

import pytest
from snakemake.iocontainers import InputFiles, Log, OutputFiles, Params, ResourceList, Wildcards

from seakeeping.io import jobs


def job(tmp_path, script_text, name="job", **params):
    """The locals() of a run: block whose input.script is a script with ``script_text``."""
    script = tmp_path / f"{name}.py"
    script.write_text(textwrap.dedent(script_text), encoding="utf-8")
    return {
        "input": InputFiles(fromdict={"script": str(script)}),
        "output": OutputFiles(fromdict={"out": f"results/{name}.txt"}),
        "params": Params(fromdict=params),
        "wildcards": Wildcards(fromdict={"hull": "h"}),
        "threads": 1,
        "resources": ResourceList(fromdict={"tmpdir": str(tmp_path)}),
        "log": Log(fromdict={"log": f"logs/{name}/h.log"}),
        "rule": name,
        "bench_iteration": None,
    }


# A thin script as in workflow/scripts: job_log around the work, the snakemake object injected.
WRITES = """
    from pathlib import Path
    from seakeeping.io.joblog import job_log
    with job_log(snakemake.log[0]) as log:
        Path(snakemake.output.out).parent.mkdir(parents=True, exist_ok=True)
        Path(snakemake.output.out).write_text(f"{snakemake.wildcards.hull} {snakemake.params.value} {snakemake.config['g']}")
        log.info("wrote %s", snakemake.output.out)
"""

BAD_INPUT = """
    from seakeeping.io.config import ConfigError
    from seakeeping.io.joblog import job_log
    with job_log(snakemake.log[0]):
        raise ConfigError("data/h.csv: line 7, column 4: '0.07o' is not a number")
"""


@pytest.fixture
def here(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "logs" / "job").mkdir(parents=True)
    return tmp_path


@pytest.mark.parametrize("pool", [False, True])
def test_a_job_runs_its_script_with_the_snakemake_object_and_benchmarks_it(here, pool):
    runner = jobs.ScriptRunner({"g": 9.81}, pool=pool, cores=2)
    try:
        runner.run(job(here, WRITES, value=3))
    finally:
        jobs.shutdown_pool()
    assert (here / "results/job.txt").read_text() == "h 3 9.81"
    log = (here / "logs/job/h.log").read_text().splitlines()
    assert "wrote results/job.txt" in log[0]
    assert f"job job: wall " in log[1] and ("pool" if pool else "inline") in log[1]
    header, row = (here / "benchmarks/out/job/h.tsv").read_text().splitlines()
    values = dict(zip(header.split("\t"), row.split("\t")))
    # the job's own seconds: a few ms for this script (5 s: loose on purpose, for a loaded machine)
    assert 0 < float(values["s"]) < 5 and 0 <= float(values["cpu_time"]) < 5
    assert values["rule"] == "job" and values["runner"] == ("pool" if pool else "inline")


@pytest.mark.parametrize("pool", [False, True])
def test_bad_input_fails_the_job_with_the_message_once_in_the_log(here, pool):
    runner = jobs.ScriptRunner({}, pool=pool, cores=1)
    try:
        with pytest.raises(jobs.JobError) as info:
            runner.run(job(here, BAD_INPUT))
    finally:
        jobs.shutdown_pool()
    # the scheduler's message points at the log; the log holds the one-line message, no traceback
    assert "stopped with exit status 1" in str(info.value) and "logs/job/h.log" in str(info.value)
    assert "0.07o" not in str(info.value)
    text = (here / "logs/job/h.log").read_text()
    assert text.count("'0.07o' is not a number") == 1 and "Traceback" not in text
    assert not (here / "benchmarks/out/job/h.tsv").exists()


def test_a_bug_keeps_its_traceback_in_the_log_even_before_the_log_was_opened(here):
    runner = jobs.ScriptRunner({}, pool=False)
    with pytest.raises(jobs.JobError, match="ZeroDivisionError"):
        runner.run(job(here, "x = 1 / 0\n"))
    text = (here / "logs/job/h.log").read_text()
    assert "Traceback" in text and "ZeroDivisionError" in text
    # inside job_log, the script's own traceback is the only one
    with pytest.raises(jobs.JobError, match="ZeroDivisionError"):
        runner.run(job(here, "from seakeeping.io.joblog import job_log\nwith job_log(snakemake.log[0]):\n    1 / 0\n"))
    assert (here / "logs/job/h.log").read_text().count("Traceback") == 1


LEAKY = """
    import logging, sys, warnings
    import matplotlib
    import matplotlib.pyplot as plt
    from seakeeping.io.joblog import job_log
    with job_log(snakemake.log[0]) as log:
        log.info("rc %s figures %d", matplotlib.rcParams["lines.linewidth"], len(plt.get_fignums()))
        # as a library module warns: its registry outlives the job (Python shows it once per place)
        library = sys.modules["seakeeping.io.config"].__dict__.setdefault("__warningregistry__", {})
        warnings.warn_explicit("the same warning in every job", UserWarning, "config.py", 1, registry=library)
        matplotlib.rcParams["lines.linewidth"] = 7.0  # a script that forgets rc_context
        plt.figure()  # and leaves a figure open
        logging.getLogger().addHandler(logging.FileHandler(snakemake.log[0] + ".extra"))
"""


def test_jobs_in_one_worker_do_not_see_each_others_state(here):
    """rcParams, open figures, logging handlers and once-only warnings are the first job's only."""
    import matplotlib

    runner = jobs.ScriptRunner({}, pool=True, cores=1)  # one worker: both jobs run in it
    default = matplotlib.rcParams["lines.linewidth"]
    try:
        for _ in range(2):
            runner.run(job(here, LEAKY))
            text = (here / "logs/job/h.log").read_text()
            assert f"rc {default} figures 0" in text, text
            assert text.count("UserWarning: the same warning in every job") == 1, text
    finally:
        jobs.shutdown_pool()
    # the handler a job added went away with it: the second job's lines are not in the first's file
    assert (here / "logs/job/h.log.extra").read_text().count("figures 0") <= 1


def test_a_dead_worker_fails_its_job_and_the_next_job_gets_a_new_pool(here):
    runner = jobs.ScriptRunner({"g": 9.81}, pool=True, cores=1)
    try:
        with pytest.raises(jobs.JobError, match="died"):
            runner.run(job(here, "import os, signal\nos.kill(os.getpid(), signal.SIGKILL)\n", name="killed"))
        runner.run(job(here, WRITES, value=4))
    finally:
        jobs.shutdown_pool()
    assert (here / "results/job.txt").read_text() == "h 4 9.81"


def test_benchmark_path_follows_the_log_path():
    assert jobs.benchmark_path("logs/geometry/amecrc-01.log") == Path("benchmarks/out/geometry/amecrc-01.tsv")
    assert jobs.benchmark_path("logs/particulars.log") == Path("benchmarks/out/particulars.tsv")
    assert jobs.benchmark_path("elsewhere/x.log") == Path("benchmarks/out/elsewhere/x.tsv")


def test_worker_count_is_the_runs_cores_within_the_machines_cpus():
    assert jobs.worker_count(None) == 1 and jobs.worker_count(1) == 1
    assert jobs.worker_count(10_000) == os.cpu_count()


def test_workers_do_not_rerun_the_main_script(here):
    """A worker does not re-run the scheduler's __main__ (Snakemake's command line: importing
    snakemake.cli costs ~0.7 s of CPU per worker)."""
    runner = jobs.ScriptRunner({}, pool=True, cores=2)
    try:
        runner.run(job(here, """
            import sys
            from pathlib import Path
            Path("main.txt").write_text(repr(getattr(sys.modules.get("__mp_main__"), "__file__", None)))
        """))
    finally:
        jobs.shutdown_pool()
    assert (here / "main.txt").read_text() == "None"  # else the path of the scheduler's main script


def test_cancelling_the_rescheduling_timers_lets_the_process_exit_at_once():
    """Snakemake's scheduler leaves a non-daemon 1 s Timer per scheduling round (the run's exit
    joined the last one); after the cancel a pending timer ends without calling its function."""
    import threading

    fired = []
    timer = threading.Timer(60.0, lambda: fired.append(True))  # 60 s: far beyond the join below
    timer.start()
    assert jobs.cancel_rescheduling_timers() >= 1
    timer.join(timeout=5.0)  # the thread ends as soon as it sees the cancel (5 s: a slow, loaded machine)
    assert not timer.is_alive() and fired == []


def test_the_server_started_before_the_pool_serves_its_workers_with_the_preload_imported(here):
    """start_worker_server (the Snakefile, before the DAG) starts the forkserver the pool uses later:
    one server, and its workers have the preload (WeasyPrint among it) imported before any job."""
    from multiprocessing import forkserver

    jobs.start_worker_server()
    server = forkserver._forkserver._forkserver_pid
    assert server is not None
    jobs.start_worker_server()  # idempotent: the same server
    assert forkserver._forkserver._forkserver_pid == server
    runner = jobs.ScriptRunner({}, pool=True, cores=1)
    try:
        runner.run(job(here, """
            import sys
            from pathlib import Path
            Path("loaded.txt").write_text(" ".join(m for m in ("pandas", "matplotlib.pyplot", "weasyprint")
                                                   if m in sys.modules))
        """))
    finally:
        jobs.shutdown_pool()
    assert forkserver._forkserver._forkserver_pid == server
    assert (here / "loaded.txt").read_text() == "pandas matplotlib.pyplot weasyprint"


def test_the_pdf_preload_survives_a_weasyprint_that_cannot_load_its_libraries(monkeypatch):
    """WeasyPrint without Pango raises OSError at import; the forkserver would die of it (it skips
    only ImportError), so the preload module swallows it and the PDF job reports it itself."""
    import builtins
    import importlib

    import seakeeping.report.pdf_preload as preload

    real_import = builtins.__import__

    def no_pango(name, *args, **kwargs):
        if name == "weasyprint":
            raise OSError("cannot load library 'libpango-1.0-0'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_pango)
    importlib.reload(preload)  # does not raise


def test_the_job_rate_limit_goes_for_local_runs_only():
    """onstart's drop_local_job_rate_limit: off for the local executor, kept for a cluster's."""
    from types import SimpleNamespace

    local = SimpleNamespace(local_exec=True, scheduler=SimpleNamespace(job_rate_limiter=object()))
    assert jobs.drop_local_job_rate_limit(local) and local.scheduler.job_rate_limiter is None
    assert not jobs.drop_local_job_rate_limit(local)  # nothing left to drop
    limiter = object()
    cluster = SimpleNamespace(local_exec=False, scheduler=SimpleNamespace(job_rate_limiter=limiter))
    assert not jobs.drop_local_job_rate_limit(cluster) and cluster.scheduler.job_rate_limiter is limiter


def test_snakemakes_scheduler_still_has_the_rate_limit_the_hook_drops():
    """The hook relies on JobScheduler.job_rate_limiter (None: no limit, no re-evaluation timers);
    a Snakemake that renames it would make the hook a silent no-op: this says so instead."""
    import inspect

    from snakemake.scheduling.job_scheduler import JobScheduler

    source = inspect.getsource(JobScheduler)
    assert "self.job_rate_limiter = (" in source
    assert "if self.job_rate_limiter is not None:\n" in source and "self._schedule_reevalutation(" in source


def test_a_server_no_pool_used_ends_with_the_process_not_after_its_imports(tmp_path):
    """`snakemake -n` or a no-op run starts the server but hands out no job: at exit the server is
    stopped, so a reader of the run's output (a pipe: here capture_output) is not kept waiting
    while the server finishes importing its preload (a module taking 60 s to import, here)."""
    import subprocess
    import sys
    import time

    (tmp_path / "slow_import.py").write_text("import time\ntime.sleep(60)\n", encoding="utf-8")
    code = ("from seakeeping.io import jobs\n"
            "jobs.PRELOAD = (*jobs.PRELOAD, 'slow_import')\n"
            "jobs.start_worker_server()\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])}
    start = time.monotonic()
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    # seconds, not the 60 s import (30 s: a slow, loaded machine's start-up of two interpreters)
    assert time.monotonic() - start < 30

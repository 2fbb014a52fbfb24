"""Run the workflow's thin scripts in persistent worker processes instead of one Python per job.

A `script:` job of Snakemake starts a new Python process: ~0.5-1 s of imports (pandas 0.4 s,
matplotlib 0.5 s, Snakemake's script preamble 0.1 s) for ~0.1-0.5 s of work (issue 14, item 5).
The validation rules therefore have a one-line `run:` block, ``SCRIPTS.run(locals())``, that runs
the rule's UNCHANGED ``workflow/scripts/<rule>.py`` (their ``input.script``) with the same
``snakemake`` object Snakemake would inject (:class:`snakemake.iocontainers.Snakemake`):

- in the process that schedules the jobs on this machine (``snakemake -j2``; the workflow
  profile's ``force-use-threads`` runs a ``run:`` job in a thread of the scheduler), the job is
  handed to a pool of worker processes that lives as long as the run: at most one worker per core
  (the run's ``--cores``), started from a ``forkserver`` that imported numpy, pandas, matplotlib
  and the package once (:data:`PRELOAD`); the scheduler's thread waits without holding the GIL;
- in any other process (a SLURM job, ``--mode subprocess``: one job per process) the script runs
  inline, there and then.

Each job in a worker is isolated from the previous ones: warnings filters and their once-only
registries reset, matplotlib's rcParams restored and every figure closed, logging handlers the job
added removed, the working directory the scheduler's. A worker that dies (killed, out of memory,
a crash in C code) fails the jobs it and its pool were running with a one-line error, and the next
job gets a new pool.

What the user sees of a failed job is what a `script:` job showed: Snakemake's one-line error for
the rule (here ``JobError``), then the job's log (``show-failed-logs``). A bad input file stops the
script with status 1 and its one-line message in the log (:mod:`seakeeping.io.joblog`), which
this module does not repeat; any other exception's traceback is in the log too (written here if
the script failed before it opened its log).

Benchmarks: a ``benchmark:`` directive on an in-thread job would measure the whole scheduler
process, so the runner measures the job where it runs and writes Snakemake's benchmark columns
(``s``, ``cpu_time``, ...) to ``benchmarks/out/<log path without logs/ and .log>.tsv`` and one
line to the end of the job's log (:func:`benchmark_path`, :func:`write_benchmark`).
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import resource
import runpy
import sys
import threading
import time
import traceback
from collections.abc import Mapping
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from seakeeping.io.joblog import _FORMAT  # the job log's line format

# Imported once by the forkserver, before it forks the workers: what most jobs import (measured
# with `python -X importtime`: pandas ~0.4 s, matplotlib.pyplot ~0.5 s, the rest ~0.3 s), and
# WeasyPrint with pypdf (~0.45 s), which only the PDF job uses: that job is the run's serial tail,
# while the server imports during the DAG build (start_worker_server), on the other core.
PRELOAD = (
    "seakeeping.io.jobs",
    "snakemake.iocontainers",  # the classes of the pickled `snakemake` object
    "numpy",
    "pandas",
    "matplotlib",
    "matplotlib.pyplot",
    "seakeeping.io.joblog",
    "seakeeping.io.config",
    "seakeeping.io.provenance",
    "seakeeping.geometry",
    "seakeeping.strip",
    "seakeeping.report.figures",
    "seakeeping.validation.experiments",
    "seakeeping.validation.metrics",
    "seakeeping.report.pdf_preload",  # weasyprint and pypdf, if they import
)

BENCHMARK_COLUMNS = ("s", "h:m:s", "max_rss", "max_vms", "max_uss", "max_pss", "io_in", "io_out",
                     "mean_load", "cpu_time", "rule", "runner")


class JobError(Exception):
    """A job failed; the message says how, the job's log says why."""


# --------------------------------------------------------------------------------------------
# the pool (scheduler side)

_lock = threading.Lock()
_pool: ProcessPoolExecutor | None = None


def _context():
    """The pool's multiprocessing context: forkserver (the scheduler is threaded and must not fork
    itself; the server is a fresh interpreter that imports PRELOAD once and forks each worker from
    that state)."""
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(list(PRELOAD))
    return context


def start_worker_server() -> None:
    """Start the pool's forkserver now, in the background (idempotent; POSIX only).

    The Snakefile calls it first thing in the process that schedules the jobs: the server imports
    PRELOAD (~1-1.5 s: numpy, pandas, matplotlib, WeasyPrint) on the other core while this process reads the
    config, checks the input files and builds the DAG (~0.9 s), instead of after them, when the
    first job is handed out. A run that hands out no job (``-n``, ``--lint``, nothing to do) stops
    the server at its exit (:func:`_stop_unused_server`): it would otherwise finish its imports
    after this process, holding its stdout and stderr, so a caller reading them (a pipe, ``tee``)
    would wait for it.
    """
    if sys.platform == "win32":
        return
    import atexit
    from multiprocessing import forkserver

    _context()
    with _lock, _main_path_hidden():
        forkserver.ensure_running()
    atexit.unregister(_stop_unused_server)
    atexit.register(_stop_unused_server)


def _stop_unused_server() -> None:
    """At exit: end the forkserver if no pool was made from it (see :func:`start_worker_server`)."""
    import signal
    from multiprocessing import forkserver

    pid = getattr(getattr(forkserver, "_forkserver", None), "_forkserver_pid", None)
    if _pool is None and pid:
        try:
            os.kill(pid, signal.SIGTERM)
        except OSError:
            pass


def _get_pool(workers: int) -> ProcessPoolExecutor:
    """The pool, created with all its workers on first use (or after a broken one)."""
    global _pool
    with _lock:
        if _pool is None:
            pool = ProcessPoolExecutor(max_workers=workers, mp_context=_context())
            # every worker now (the pool forks one per submit while none is idle; see _submit)
            for _ in range(workers):
                _submit(pool, _ready)
            _pool = pool
        return _pool


def _submit(pool: ProcessPoolExecutor, fn, *args) -> Future:
    """``pool.submit`` without __main__'s path: a worker the submit forks would otherwise re-run
    the parent's main script, here Snakemake's command line (importing snakemake.cli: ~0.7 s of
    CPU per worker). Called with ``_lock`` held, so no two submits hide and restore it at once."""
    with _main_path_hidden():
        return pool.submit(fn, *args)


def _ready() -> int:
    """The task that starts a worker."""
    return os.getpid()


class _main_path_hidden:
    """``sys.modules["__main__"].__file__`` removed for the duration (see _get_pool)."""

    def __enter__(self):
        self.main = sys.modules.get("__main__")
        self.path = getattr(self.main, "__file__", None)
        if self.path is not None:
            del self.main.__file__
        return self

    def __exit__(self, *exc):
        if self.path is not None:
            self.main.__file__ = self.path
        return False


def _discard_pool(broken: ProcessPoolExecutor) -> None:
    """Forget a broken pool (once), so that the next job starts a new one."""
    global _pool
    with _lock:
        if _pool is broken:
            _pool = None
    broken.shutdown(wait=False, cancel_futures=True)


def shutdown_pool() -> None:
    """Stop the workers (tests; at exit, concurrent.futures joins them by itself)."""
    global _pool
    with _lock:
        pool, _pool = _pool, None
    if pool is not None:
        pool.shutdown(wait=True, cancel_futures=True)


def cancel_rescheduling_timers() -> int:
    """Cancel the scheduler's pending re-evaluation timers; returns how many (call at the run's end).

    Snakemake's scheduler (9.x, ``--max-jobs-per-timespan``, default 100/1s) starts a non-daemon
    ``threading.Timer`` of one timespan after each scheduling round, only to wake the scheduler
    again. After the last job nothing waits for it, but Python's exit does: it joins every
    non-daemon thread, so each run ended ~1 s after its last job (measured: 1.3 s between the end of
    report_pdf and the exit of ``snakemake -j2``). Called from the Snakefile's ``onsuccess`` and
    ``onerror`` hooks, when the scheduler has returned; cancelling a timer only skips its wake-up.
    A local run has none left since :func:`drop_local_job_rate_limit` (no limit, no timers): this
    matters for the runs that keep the limit (a cluster executor).
    """
    timers = [thread for thread in threading.enumerate() if isinstance(thread, threading.Timer)]
    for timer in timers:
        timer.cancel()
    return len(timers)


def drop_local_job_rate_limit(workflow: Any) -> bool:
    """Switch off the scheduler's job rate limit when the jobs run on this machine; True if it did.

    Snakemake 9 (``--max-jobs-per-timespan``, default 100/1s, no way to say "none") ends every
    scheduling round by starting a 1 s ``threading.Timer`` that starts another round, which starts
    another timer: each finished job adds such a chain for good, so near the end of the shipped run
    the scheduler ran ~80 rounds a second, ~2 s of CPU taken from the workers on 2 cores (and a
    thread start each time). A rate limit guards a cluster's queue against floods of submissions;
    for the local executor (at most ``-j`` jobs at once anyway) it has no use. Called from the
    Snakefile's ``onstart`` hook: the scheduler exists, no round has run. A cluster run keeps it.
    """
    scheduler = getattr(workflow, "scheduler", None)
    if not getattr(workflow, "local_exec", False) or getattr(scheduler, "job_rate_limiter", None) is None:
        return False
    scheduler.job_rate_limiter = None
    return True


def worker_count(cores: int | None) -> int:
    """Workers of the pool: the run's cores (``-j``), at least 1, at most the machine's CPUs."""
    return max(1, min(int(cores or 1), os.cpu_count() or 1))


class ScriptRunner:
    """Runs a rule's script for its ``run:`` block: ``SCRIPTS.run(locals())`` (see the module).

    Parameters
    ----------
    config
        The workflow's config (``config`` of the Snakefile), given to the scripts as
        ``snakemake.config``, as Snakemake gives it to a `script:`.
    pool
        True in the process that schedules the jobs on this machine (``workflow.is_main_process``):
        jobs go to the worker pool; False runs each script inline (a cluster job, one per process).
    cores
        The run's cores (``workflow.cores``): the number of workers, capped at the CPU count.
    """

    def __init__(self, config: dict, *, pool: bool, cores: int | None = None):
        self.config = config
        self.pool = pool
        self.workers = worker_count(cores)

    def script_and_snakemake(self, job: Mapping[str, Any]) -> tuple[str, Any]:
        """The job's script (absolute path) and the ``snakemake`` object a `script:` job of
        Snakemake would get (:class:`snakemake.iocontainers.Snakemake`), from the run block's
        ``locals()`` (see :meth:`run`); also what the benchmarks capture of a job."""
        from snakemake.iocontainers import Snakemake

        script = os.path.abspath(job["input"].script)
        smk = Snakemake(job["input"], job["output"], job["params"], job["wildcards"], job["threads"],
                        job["resources"], job["log"], self.config, job["rule"], job.get("bench_iteration"),
                        os.path.dirname(script))
        return script, smk

    def run(self, job: Mapping[str, Any]) -> None:
        """Run the job's script (``job["input"].script``) in a worker, or inline.

        ``job`` is the ``locals()`` of the rule's ``run:`` block: the arguments Snakemake gives a
        run block (input, output, params, wildcards, threads, resources, log, rule, bench_iteration).
        Raises :class:`JobError` when the script fails or its worker dies.
        """
        script, smk = self.script_and_snakemake(job)
        task = (script, smk, os.getcwd(), "pool" if self.pool else "inline")
        if not self.pool:
            outcome = execute(*task)
        else:
            pool = _get_pool(self.workers)
            try:
                with _lock:
                    future = _submit(pool, execute, *task)
                outcome = future.result()  # waits without the GIL
            except BrokenProcessPool:
                _discard_pool(pool)
                raise JobError(f"the worker process running {_short(script)} died (killed, out of memory or "
                               "crashed); jobs running beside it stopped too: run snakemake again to redo them") from None
        error = _error_of(outcome, script, smk.log)
        if error is not None:
            raise error


def _short(script: str) -> str:
    """workflow/scripts/x.py, for messages."""
    parts = Path(script).parts
    return "/".join(parts[-3:]) if len(parts) >= 3 else script


def _error_of(outcome: dict, script: str, log: list) -> BaseException | None:
    """The exception a job's outcome raises in the scheduler (None for success)."""
    where = f"its log, {log[0]}" if log else "its output above"
    if outcome["status"] == "ok":
        return None
    if outcome["status"] == "interrupted":
        return KeyboardInterrupt()
    if outcome["status"] == "exit":
        # a bad input: the one-line message is in the log, which Snakemake shows (show-failed-logs)
        return JobError(f"{_short(script)} stopped with exit status {outcome['code']}: see {where}")
    return JobError(f"{_short(script)} failed with {outcome['error']} (traceback in {where})")


# --------------------------------------------------------------------------------------------
# one job (worker side, or inline)


def execute(script: str, smk: Any, cwd: str, runner: str = "pool") -> dict:
    """Run ``script`` with ``snakemake = smk`` in this process, isolated from the jobs before it.

    Returns ``{"status": "ok" | "exit" | "error" | "interrupted", ...}`` (never raises: a worker
    must survive its job's failure). On success, the job's wall-clock and CPU seconds go to its
    benchmark TSV and its log (:func:`write_benchmark`).
    """
    import warnings

    if os.getcwd() != cwd:
        os.chdir(cwd)
    root = logging.getLogger()
    handlers, level = list(root.handlers), root.level
    start, cpu_start = time.perf_counter(), _cpu_seconds()
    outcome: dict = {"status": "ok"}
    with warnings.catch_warnings(), _matplotlib_state():  # catch_warnings also resets once-only registries
        try:
            runpy.run_path(script, init_globals={"snakemake": smk}, run_name="__main__")
        except SystemExit as stop:
            if stop.code not in (None, 0):
                outcome = {"status": "exit", "code": stop.code}
        except KeyboardInterrupt:
            outcome = {"status": "interrupted"}
        except BaseException as err:  # noqa: BLE001 (any failure of the job is reported, the worker lives on)
            outcome = {"status": "error", "error": f"{type(err).__name__}: {err}"}
            _log_traceback(smk.log, traceback.format_exc())
        finally:
            logging.captureWarnings(False)
            for handler in list(root.handlers):
                if handler not in handlers:
                    root.removeHandler(handler)
                    handler.close()
            root.setLevel(level)
            sys.stdout.flush()
            sys.stderr.flush()
    if outcome["status"] == "ok":
        write_benchmark(smk, time.perf_counter() - start, _cpu_seconds() - cpu_start, runner)
    return outcome


class _matplotlib_state:
    """rcParams as they were before the job, every figure closed after it (if matplotlib is loaded)."""

    def __enter__(self):
        mpl = sys.modules.get("matplotlib")
        self.rc = mpl.rc_context() if mpl is not None else None
        if self.rc is not None:
            self.rc.__enter__()
        return self

    def __exit__(self, *exc):
        plt = sys.modules.get("matplotlib.pyplot")
        if plt is not None:
            plt.close("all")
        if self.rc is not None:
            self.rc.__exit__(*exc)
        return False


def _cpu_seconds() -> float:
    """User + system CPU seconds of this process and its finished children [s]."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def _log_traceback(log: list, text: str) -> None:
    """Put the traceback in the job's log unless the script's job_log already did."""
    if not log:
        sys.stderr.write(text)
        return
    path = Path(log[0])
    if path.exists() and "Traceback" in path.read_text(encoding="utf-8", errors="replace"):
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a", encoding="utf-8") as handle:
        handle.write(text)


def benchmark_path(log: str) -> Path:
    """``logs/geometry/h.log`` -> ``benchmarks/out/geometry/h.tsv`` (the rules' former benchmark: paths)."""
    parts = Path(log).with_suffix(".tsv").parts
    if parts and parts[0] == "logs":
        parts = parts[1:]
    return Path("benchmarks", "out", *parts)


def write_benchmark(smk: Any, wall: float, cpu: float, runner: str) -> None:
    """The job's wall-clock ``s`` and ``cpu_time`` [s] in Snakemake's benchmark columns, plus a log line.

    ``max_rss`` [MB] is the peak resident memory of the process so far (a worker's peak over the
    jobs it ran, an upper bound of this job's); the memory columns Snakemake samples (vms, uss,
    pss) and the I/O ones are NA. ``mean_load`` is 100 cpu/wall [%], as Snakemake's.
    """
    if not smk.log:
        return
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # Linux: kilobytes
    hms = time.strftime("%H:%M:%S", time.gmtime(wall))
    row = [f"{wall:.4f}", hms, f"{rss_mb:.2f}", "NA", "NA", "NA", "NA", "NA",
           f"{100 * cpu / wall:.2f}" if wall > 0 else "NA", f"{cpu:.4f}", str(smk.rule), runner]
    path = benchmark_path(smk.log[0])
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\t".join(BENCHMARK_COLUMNS) + "\n" + "\t".join(row) + "\n", encoding="utf-8")
    stamp = logging.Formatter(_FORMAT).format(logging.makeLogRecord({
        "name": __name__, "levelname": "INFO", "levelno": logging.INFO,
        "msg": "job %s: wall %.3f s, cpu %.3f s (%s, pid %d)", "args": (smk.rule, wall, cpu, runner, os.getpid())}))
    with open(smk.log[0], "a", encoding="utf-8") as handle:
        handle.write(stamp + "\n")

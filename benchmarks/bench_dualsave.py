"""CPU of save_svg with one draw for SVG + PDF (report/dualsave.py) against two savefig calls, A/B in one process.

Run by hand from the repository root (not a test), after ``benchmarks/bench_figures.py`` has captured
the figure jobs (benchmarks/out/figure_jobs.pickle)::

    .venv/bin/python benchmarks/bench_dualsave.py [--rounds 6]

Each round runs every captured figure job (compare_<hull>, speed_validation, figures_geometry,
figures_sections) twice, once with the tee and once with :func:`seakeeping.report.dualsave.save_both`
replaced by one that declines (so save_svg writes both files as before the tee, two savefig calls),
alternating which goes first; it prints per round and as medians the CPU seconds inside save_svg
and of the whole jobs. Interleaving in one process keeps the comparison fair on the shared 2-core
machine, whose load changes the CPU seconds of both modes alike.
"""

from __future__ import annotations

import argparse
import os
import pickle
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_figures  # noqa: E402 (the capture and the timers)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=6)
    args = parser.parse_args()
    os.chdir(bench_figures.ROOT)
    if not bench_figures.CAPTURE.exists():
        sys.exit("no captured jobs: run `.venv/bin/python benchmarks/bench_figures.py` first")
    kept = pickle.loads(bench_figures.CAPTURE.read_bytes())
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401 (imported once, as the pool's forkserver does)
    import pandas  # noqa: F401

    from seakeeping.report import dualsave

    tee = dualsave.save_both
    for script, smk in kept.values():  # warm: imports and font caches
        bench_figures.run_job(script, smk)
        break
    saves: dict[str, list[float]] = {"tee": [], "two savefig": []}
    jobs: dict[str, list[float]] = {"tee": [], "two savefig": []}
    try:
        for r in range(args.rounds):
            for mode in (("tee", "two savefig") if r % 2 == 0 else ("two savefig", "tee")):
                dualsave.save_both = tee if mode == "tee" else (lambda *_, **__: False)
                total = 0.0
                with bench_figures._SaveTimer() as timer:
                    for script, smk in kept.values():
                        total += bench_figures.run_job(script, smk)
                saves[mode].append(sum(timer.seconds.values()))
                jobs[mode].append(total)
            print(f"round {r}: save_svg CPU [s] " + ", ".join(f"{m} {v[-1]:.3f}" for m, v in saves.items())
                  + f"; load average {os.getloadavg()[0]:.2f}", flush=True)
    finally:
        dualsave.save_both = tee
    for mode in saves:
        print(f"{mode:>12}: save_svg CPU median {statistics.median(saves[mode]):.3f} s, "
              f"jobs CPU median {statistics.median(jobs[mode]):.3f} s ({len(kept)} jobs)")
    new, old = statistics.median(saves["tee"]), statistics.median(saves["two savefig"])
    print(f"save_svg CPU saved {old - new:.3f} s = {100 * (old - new) / old:.1f} % (2 shared cores: pessimistic)")


if __name__ == "__main__":
    main()

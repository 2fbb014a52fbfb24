"""The Snakemake pipeline, run for real on the tiny config (2 hulls x 1 speed, coarse grid).

Each test works in a temporary copy of the workflow (Snakefile, workflow/, profiles/) and of
tests/data/tiny/, runs a `snakemake` subprocess there and checks its exit code and its files.
Results are compared with direct library calls with tolerances, never byte for byte.
"""

import copy
import json
import os
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from snakemake.utils import validate

from seakeeping.diagnostics import SeakeepingWarning
from seakeeping.io.config import rule_settings, wave_omega
from seakeeping.io.provenance import config_hash, file_sha256

ROOT = Path(__file__).resolve().parents[1]
TINY = "tests/data/tiny/config.yaml"
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
# The RAO columns every consumer relies on (docs/conventions.md, "RAO results").
RAO_COLUMNS = [
    "frequency_hz", "omega", "omega_e", "wavelength_over_L",
    "heave", "heave_phase_deg", "pitch", "pitch_phase_deg", "accel",
]  # fmt: skip
# CSV floats are written by pandas with up to 17 significant digits, so a value read back
# differs from the in-memory one by at most a few units in the last place.
CSV_RTOL = 1e-12


def snakemake(workdir, *args, check=True, env=None):
    """Run snakemake in ``workdir``; return the finished process (stdout and stderr merged).

    Targets go before ``--configfile``, which takes every following word as a config file.
    """
    command = [str(SNAKEMAKE) if SNAKEMAKE.exists() else sys.executable]
    if not SNAKEMAKE.exists():
        command += ["-m", "snakemake"]
    run = subprocess.run(
        command + list(args),
        cwd=workdir,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=300,
        env={**os.environ, "PYTHONWARNINGS": "ignore::DeprecationWarning", **(env or {})},
    )
    if check:
        assert run.returncode == 0, run.stdout[-5000:]
    return run


def copy_workflow(dest):
    """A working directory holding the workflow and the tiny test data, as a user would have it."""
    for name in ("Snakefile",):
        shutil.copy2(ROOT / name, dest / name)
    for name in ("workflow", "profiles"):
        shutil.copytree(ROOT / name, dest / name, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "tests" / "data" / "tiny", dest / "tests" / "data" / "tiny")
    # the report's sectional validation (rule figures_sections) reads the repository's Vugts data
    return dest


def tiny_config(workdir):
    with open(workdir / TINY) as handle:
        config = yaml.safe_load(handle)
    validate(config, str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
    return config


def job_wildcards(output, hulls=("tiny-wigley", "tiny-transom")):
    """The (rule, hull) of every job a dry run lists.

    A job with a {hull} wildcard gives its rule's name; a per-hull rule (motions_tiny_wigley, one
    job for all the hull's speeds) gives the name without the hull, e.g. ("motions", "tiny-wigley").
    """
    jobs = set(re.findall(r"^rule (\w+):\n(?:    .*\n)*?    wildcards: hull=([\w-]+)", output, flags=re.M))
    for rule in re.findall(r"^rule (\w+):$", output, flags=re.M):
        for hull in hulls:
            suffix = "_" + hull.replace("-", "_")
            if rule.endswith(suffix):
                jobs.add((rule[: -len(suffix)], hull))
    return sorted(jobs)


def job_reasons(output):
    """rule name -> the `reason:` line of its job in a dry run."""
    return dict(re.findall(r"^rule (\w+):\n(?:    .*\n)*?    reason: (.*)$", output, flags=re.M))


# Targets of the pipeline layer, for the failure test (the report needs every hull).
TARGETS = ["results/particulars.csv"] + [
    f"results/rao/{hull}/fn-{fn}.csv" for hull, fn in (("tiny-wigley", "0.200"), ("tiny-transom", "0.285"))
]


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """The whole tiny pipeline (rule all, to the report) run once; its directory and output."""
    workdir = copy_workflow(tmp_path_factory.mktemp("tiny"))
    run = snakemake(workdir, "-j2", "--configfile", TINY)
    return workdir, run.stdout


def test_tiny_run_writes_every_result_of_the_architecture(tiny_run):
    workdir, _ = tiny_run
    for hull, fn in (("tiny-wigley", "0.200"), ("tiny-transom", "0.285")):
        for path in (
            f"results/geometry/{hull}/sections.csv",
            f"results/geometry/{hull}/hydrostatics.json",
            f"results/geometry/{hull}/half_breadths.csv",
            f"results/sectional/{hull}/fn-{fn}.csv",
            f"results/coefficients/{hull}/fn-{fn}.csv",
            f"results/rao/{hull}/fn-{fn}.csv",
            f"results/rao/{hull}/fn-{fn}.json",
            f"logs/geometry/{hull}.log",
            f"logs/motions/{hull}.log",  # one job per hull: all its speeds
            f"benchmarks/out/sectional/{hull}.tsv",
            f"benchmarks/out/motions/{hull}.tsv",
            f"benchmarks/out/compare/{hull}.tsv",
        ):
            assert (workdir / path).is_file(), path
    for path in ("results/particulars.csv", "reports/validation.html", "reports/validation.pdf"):
        assert (workdir / path).stat().st_size > 0, path
    # --configfile replaces the shipped config: only the tiny hulls were computed
    assert sorted(p.name for p in (workdir / "results/rao").iterdir()) == ["tiny-transom", "tiny-wigley"]


def test_rao_tables_match_the_library(tiny_run):
    from seakeeping.strip import compute_motions

    workdir, _ = tiny_run
    config = tiny_config(workdir)
    for hull, fn in (("tiny-wigley", 0.2), ("tiny-transom", 0.285)):
        entry = config["hulls"][hull]
        rao = pd.read_csv(workdir / f"results/rao/{hull}/fn-{fn:.3f}.csv")
        assert set(RAO_COLUMNS) <= set(rao.columns)  # extra columns are welcome
        omega = wave_omega(entry["frequency_hz"], config["frequencies"])
        assert len(rao) == config["frequencies"] and np.all(np.diff(rao["omega"]) > 0)
        assert rao["frequency_hz"].iloc[[0, -1]].tolist() == pytest.approx(entry["frequency_hz"], rel=CSV_RTOL)
        with warnings.catch_warnings():  # the coarse grid's warnings are the pipeline's too (its log)
            warnings.simplefilter("ignore", SeakeepingWarning)
            expected = compute_motions(
                workdir / entry["offsets"], froude=fn, omega=omega, kyy=entry["kyy"], kg=entry["kg"],
                lcg=entry["lcg"], mass=entry["displacement"], rho=entry["rho"], g=config["g"],
                n_sections=config["sections"], theory=config["theory"], transom=config["transom"],
                terms=config["terms"], length=entry["length"], excitation=config["excitation"],
            )  # fmt: skip
        for column in RAO_COLUMNS:
            np.testing.assert_allclose(rao[column], expected.raos[column], rtol=1e-9, atol=1e-12, err_msg=column)
        coefficients = pd.read_csv(workdir / f"results/coefficients/{hull}/fn-{fn:.3f}.csv")
        np.testing.assert_allclose(
            coefficients.select_dtypes("number"), expected.coefficients.select_dtypes("number"), rtol=1e-9, atol=1e-9
        )


def test_geometry_results_match_the_library(tiny_run):
    from seakeeping.geometry import cut_sections, hydrostatics, read_offsets

    workdir, _ = tiny_run
    config = tiny_config(workdir)
    for hull, entry in config["hulls"].items():
        table = read_offsets(workdir / entry["offsets"])
        sections = pd.read_csv(workdir / f"results/geometry/{hull}/sections.csv")
        expected = cut_sections(table, n=config["sections"])
        assert sections["section"].tolist() == list(range(1, config["sections"] + 1))
        for column, values in (("x_m", expected.x), ("beam_m", expected.beam), ("area_m2", expected.area)):
            np.testing.assert_allclose(sections[column], values, rtol=CSV_RTOL, atol=1e-15)
        stored = json.loads((workdir / f"results/geometry/{hull}/hydrostatics.json").read_text())
        assert stored["hull"] == hull and stored["source"] == entry["source"]
        for key, value in hydrostatics(table, rho=entry["rho"]).as_dict().items():
            assert stored["hydrostatics"][key] == pytest.approx(value, rel=CSV_RTOL), key
    particulars = pd.read_csv(workdir / "results/particulars.csv")
    assert set(config["hulls"]) <= set(particulars.astype(str).to_numpy().ravel())


def test_sidecar_carries_provenance_and_diagnostics(tiny_run):
    workdir, _ = tiny_run
    config = tiny_config(workdir)
    sidecar = json.loads((workdir / "results/rao/tiny-transom/fn-0.285.json").read_text())
    assert sidecar["hull"] == "tiny-transom" and sidecar["froude"] == 0.285
    assert isinstance(sidecar["diagnostics"], list)
    record = sidecar["provenance"]
    # the hash of what the motions job read (its rule's keys, seakeeping.io.config.RULE_KEYS)
    assert record["config_hash"] == config_hash(rule_settings(config, "tiny-transom", "motions"))
    offsets = "tests/data/tiny/transom.csv"
    assert {"path": offsets, "sha256": file_sha256(workdir / offsets)} in record["inputs"]
    assert record["version"] and record["created_utc"]
    # the copy is outside any git checkout of the workflow; the package's commit may still be known
    assert record["git_commit"] is None or re.fullmatch(r"[0-9a-f]{40}", record["git_commit"])


def test_second_run_has_nothing_to_do(tiny_run):
    workdir, _ = tiny_run
    before = {p: p.stat().st_mtime_ns for p in (workdir / "results").rglob("*") if p.is_file()}
    run = snakemake(workdir, "-j2", "--configfile", TINY)
    assert "Nothing to be done" in run.stdout
    after = {p: p.stat().st_mtime_ns for p in (workdir / "results").rglob("*") if p.is_file()}
    assert after == before


def test_editing_one_hull_reruns_only_that_hull(tiny_run):
    workdir, _ = tiny_run
    config = tiny_config(workdir)
    edited = copy.deepcopy(config)
    edited["hulls"]["tiny-wigley"]["rho"] = 1025.0  # read by geometry, sectional and motions alike
    path = workdir / "tests/data/tiny/edited.yaml"
    path.write_text(yaml.safe_dump(edited, sort_keys=False))
    run = snakemake(workdir, "-n", "--configfile", "tests/data/tiny/edited.yaml")
    jobs = job_wildcards(run.stdout)
    assert {hull for _, hull in jobs} == {"tiny-wigley"}  # no job of the other hull
    assert {"geometry", "sectional_coefficients", "motions", "compare"} <= {rule for rule, _ in jobs}
    assert "rule particulars" in run.stdout  # the tables and report of all hulls follow


def test_editing_kg_reruns_the_motions_not_geometry_or_sectional(tiny_run):
    """KG enters only the motions (C55): geometry and sectional coefficients stay (issue 12 item 5)."""
    workdir, _ = tiny_run
    edited = copy.deepcopy(tiny_config(workdir))
    edited["hulls"]["tiny-wigley"]["kg"] = 0.16
    path = workdir / "tests/data/tiny/kg.yaml"
    path.write_text(yaml.safe_dump(edited, sort_keys=False))
    run = snakemake(workdir, "-n", "--configfile", "tests/data/tiny/kg.yaml")
    jobs = job_wildcards(run.stdout)
    rules = {rule for rule, _ in jobs}
    assert ("motions", "tiny-wigley") in jobs and ("compare", "tiny-wigley") in jobs
    assert not {"geometry", "sectional_coefficients"} & rules, jobs
    # what reads the RAOs follows: the sea-state job of a hull in seastate.hulls (and its figures), the
    # forward-speed job
    assert rules <= {"motions", "compare", "seastate", "figures_seastate", "speed_validation"}, jobs
    assert "rule report_html" in run.stdout  # the tables and report of all hulls follow
    assert {hull for _, hull in jobs} == {"tiny-wigley"}
    assert "rule particulars:" not in run.stdout  # it reads the hydrostatics, which KG does not change
    # the motions job reruns because of its params; the comparison because its input (the RAOs) will change
    reasons = job_reasons(run.stdout)
    assert "Params have changed" in reasons["motions_tiny_wigley"], reasons
    # the reason names the key and both values, not two whole dicts
    assert "hulls.tiny-wigley.kg = 0.17" in reasons["motions_tiny_wigley"], reasons
    assert "hulls.tiny-wigley.kg = 0.16" in reasons["motions_tiny_wigley"], reasons
    assert "rao/tiny-wigley/fn-0.200.csv" in reasons["compare_tiny_wigley"], reasons


def test_editing_the_length_reruns_geometry_and_sectional(tiny_run):
    workdir, _ = tiny_run
    edited = copy.deepcopy(tiny_config(workdir))
    edited["hulls"]["tiny-transom"]["length"] = 1.61
    path = workdir / "tests/data/tiny/edited_length.yaml"
    path.write_text(yaml.safe_dump(edited, sort_keys=False))
    run = snakemake(workdir, "-n", "--configfile", "tests/data/tiny/edited_length.yaml")
    jobs = job_wildcards(run.stdout)
    assert {hull for _, hull in jobs} == {"tiny-transom"}
    assert {"geometry", "sectional_coefficients", "motions"} <= {rule for rule, _ in jobs}


def test_other_package_code_reruns_every_job(tiny_run, tmp_path):
    """Results of other seakeeping code (an upgrade, an edited module or template) are out of date:
    every rule has the package's source digest as a param (seakeeping_source). Here the package is
    a copy with one comment added to a report module, put first on the path for a dry run."""
    import seakeeping

    workdir, _ = tiny_run
    package = Path(seakeeping.__file__).parent
    copy = tmp_path / "src" / "seakeeping"
    shutil.copytree(package, copy, ignore=shutil.ignore_patterns("__pycache__"))
    with open(copy / "report" / "html.py", "a", encoding="utf-8") as module:
        module.write("# an edited module\n")
    every = snakemake(workdir, "-n", "--forceall", "--configfile", TINY)
    run = snakemake(workdir, "-n", "--configfile", TINY, env={"PYTHONPATH": str(copy.parent)})
    rules = set(re.findall(r"^rule (\w+):$", run.stdout, flags=re.M))
    assert rules == set(re.findall(r"^rule (\w+):$", every.stdout, flags=re.M))  # every job, not some
    reasons = job_reasons(run.stdout)
    # the first jobs rerun for their params (the later ones' reason is then their updated inputs)
    assert "Params have changed" in reasons["geometry"] and "source sha256" in reasons["geometry"], reasons
    assert "Nothing to be done" in snakemake(workdir, "-n", "--configfile", TINY).stdout  # the installed code: none


def _break_transom(workdir):
    offsets = workdir / "tests/data/tiny/transom.csv"
    lines = offsets.read_text().splitlines()
    cells = lines[6].split(",")
    cells[3] = "0.07o"  # a typo: letter o for a zero, line 7, column 4
    lines[6] = ",".join(cells)
    offsets.write_text("\n".join(lines) + "\n")


MESSAGE = re.compile(r"tests/data/tiny/transom\.csv: line 7, column 4 \(x = [\d.]+ m, z = [\d.]+ m\): '0\.07o' is not a number")


def test_bad_offsets_stop_the_run_before_any_job_in_one_line(tmp_path):
    """Issue 12, items 7-8: the check at workflow start reads every file; a bad cell is one line
    (plus the check's summary), no traceback, no job run, and `snakemake -n` catches it too."""
    workdir = copy_workflow(tmp_path)
    _break_transom(workdir)
    for args in (["-n"], ["-j2"]):
        run = snakemake(workdir, *args, "--configfile", TINY, check=False)
        assert run.returncode != 0
        assert len(MESSAGE.findall(run.stdout)) == 1, run.stdout[-3000:]
        assert "Traceback" not in run.stdout
        # the workflow profile's notice, the message, the summary
        assert len(run.stdout.strip().splitlines()) <= 3, run.stdout
    assert not (workdir / "results").exists()


def test_bad_offsets_in_a_job_stop_that_hull_only(tmp_path):
    """With the start check's file reading off, the geometry job refuses the file: its one-line
    message, once, no traceback; the other hull's results and figures are complete (item 12)."""
    workdir = copy_workflow(tmp_path)
    _break_transom(workdir)
    targets = TARGETS + [f"results/figures/{h}/{n}.svg" for h in ("tiny-wigley", "tiny-transom") for n in ("bodyplan", "lewis_fit")]
    run = snakemake(workdir, *targets, "-j2", "--keep-going", "--configfile", TINY, check=False,
                    env={"SEAKEEPING_CHECK_FILES": "off"})
    assert run.returncode != 0
    assert "Traceback" not in run.stdout, run.stdout[-3000:]
    # once per failed job (geometry and figures_geometry of the transom hull), from its log
    assert len(MESSAGE.findall(run.stdout)) == 2, run.stdout[-3000:]
    assert not (workdir / "results/geometry/tiny-transom").exists() or not any(
        (workdir / "results/geometry/tiny-transom").iterdir()
    )
    assert not (workdir / "results/rao/tiny-transom").exists()
    # the other hull's results are complete and valid, and its figures were not deleted
    rao = pd.read_csv(workdir / "results/rao/tiny-wigley/fn-0.200.csv")
    assert len(rao) == tiny_config(workdir)["frequencies"] and rao[RAO_COLUMNS].notna().all().all()
    assert (workdir / "results/figures/tiny-wigley/bodyplan.svg").stat().st_size > 0


def test_bad_config_stops_before_any_job(tmp_path):
    workdir = copy_workflow(tmp_path)
    config = tiny_config(workdir)
    config["hulls"]["tiny-wigley"]["frequency_hz"] = [1.15, 0.41]
    (workdir / "bad.yaml").write_text(yaml.safe_dump(config))
    run = snakemake(workdir, "-j2", "--configfile", "bad.yaml", check=False)
    assert run.returncode != 0
    assert "hulls.tiny-wigley.frequency_hz" in run.stdout and "ascending" in run.stdout
    assert not (workdir / "results").exists()


def test_shipped_config_dry_runs_and_lints_clean():
    run = snakemake(ROOT, "-n", "--forceall")
    # 7 AMECRC models and 4 Wigley hulls: one job per hull for geometry, the sectional
    # coefficients, the motions and the comparison, all of a hull's speeds in one process
    assert re.search(r"^geometry\s+11$", run.stdout, flags=re.M), run.stdout[-3000:]
    for rule in ("sectional_coefficients", "motions", "compare"):
        # (the job stats are printed twice: count distinct rules)
        assert len(set(re.findall(rf"^{rule}_(?:amecrc_0[1-7]|wigley_(?:I|II|III|IV))\s+1$", run.stdout, flags=re.M))) == 11
    # 11 x 5 per hull (with figures_geometry), 7 reconstruction bands, 3 speed validations, 2 sea
    # states and their 2 figure jobs, 9 others (particulars, figures_sections, method_comparison,
    # series_batch, series_summary, figures_series, metrics_summary, report_html, report_pdf) and all
    assert re.search(r"^total\s+79$", run.stdout, flags=re.M), run.stdout[-3000:]
    # one forward-speed job per hull with tank data at Fn > 0 (Wigley I, III, IV)
    assert re.search(r"^speed_validation\s+3$", run.stdout, flags=re.M)
    lint = snakemake(ROOT, "--lint")
    assert "Congratulations, your workflow is in a good condition!" in lint.stdout, lint.stdout[-4000:]


def test_default_profile_is_used(tiny_run):
    _, output = tiny_run
    assert "workflow specific profile profiles/default" in output


def test_slurm_profile_parses_and_dry_runs(tiny_run):
    import importlib.util

    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        pytest.skip("snakemake-executor-plugin-slurm is not installed (pip install -e '.[cluster]')")
    workdir, _ = tiny_run
    run = snakemake(workdir, *TARGETS, "-n", "--forceall", "--profile", "profiles/slurm", "--configfile", TINY)
    assert "profiles/slurm" in run.stdout
    # the profile's resources reach the jobs (the per-hull rules take its default-resources)
    assert re.search(r"rule sectional_coefficients_tiny_wigley:\n(?:    .*\n)*?    resources: .*mem_mb=1000.*runtime=10",
                     run.stdout)
    assert re.search(r"rule geometry:\n(?:    .*\n)*?    resources: .*mem_mb=500.*runtime=5", run.stdout)


def test_reordering_keys_reruns_nothing_of_the_pipeline_layer(tiny_run):
    workdir, _ = tiny_run
    path = workdir / "tests/data/tiny/sorted.yaml"
    config = tiny_config(workdir)
    # the same values with every key reordered (the hulls' order, which orders the tables, kept)
    reordered = {key: config[key] for key in sorted(config, reverse=True)}
    reordered["hulls"] = {hull: dict(sorted(entry.items(), reverse=True)) for hull, entry in config["hulls"].items()}
    path.write_text(yaml.safe_dump(reordered, sort_keys=False))
    run = snakemake(workdir, *TARGETS, "-n", "--configfile", "tests/data/tiny/sorted.yaml")
    assert "Nothing to be done" in run.stdout, job_wildcards(run.stdout)


@pytest.mark.parametrize(
    "target, error",
    [
        ("results/rao/tiny-wigley/fn-0.123.csv", "MissingRuleException"),  # no hull has Fn 0.123
        ("results/rao/other-hull/fn-0.200.csv", "MissingRuleException"),
        # another hull's speed: the per-hull rules list only the hull's own speeds
        ("results/rao/tiny-wigley/fn-0.285.csv", "No rule to produce results/rao/tiny-wigley/fn-0.285.csv"),
    ],
)
def test_wildcards_match_only_configured_hulls_and_speeds(tiny_run, target, error):
    workdir, _ = tiny_run
    run = snakemake(workdir, target, "-n", "--configfile", TINY, check=False)
    assert run.returncode != 0 and error in run.stdout, run.stdout[-2000:]


def test_killed_run_recovers_to_identical_results(tiny_run, tmp_path):
    """Issue 12, item 13 (README, Troubleshooting): a run killed mid-way, then `--unlock` and a
    rerun, gives the same result files, byte for byte, as the uninterrupted run."""
    import signal
    import time

    reference, _ = tiny_run
    workdir = copy_workflow(tmp_path)
    command = [str(SNAKEMAKE), "-j2", "--configfile", TINY]
    proc = subprocess.Popen(command, cwd=workdir, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    first = workdir / "results/geometry/tiny-wigley/sections.csv"
    deadline = time.monotonic() + 240
    while not first.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the run and every job it started
    proc.wait()
    assert not (workdir / "reports/validation.html").exists(), "killed too late to test recovery"
    snakemake(workdir, "--unlock", "--configfile", TINY)
    snakemake(workdir, "-j2", "--configfile", TINY)
    csvs = sorted(p.relative_to(reference) for p in (reference / "results").rglob("*.csv"))
    assert csvs and csvs == sorted(p.relative_to(workdir) for p in (workdir / "results").rglob("*.csv"))
    for path in csvs:
        assert (workdir / path).read_bytes() == (reference / path).read_bytes(), path


def test_output_dir_keeps_each_configs_results_apart(tmp_path):
    """Issue 12, item 4: `output_dir:` puts a config's results, logs and report under its own
    directory (input paths still relative to where snakemake runs); nothing lands in ./results."""
    workdir = copy_workflow(tmp_path)
    config = yaml.safe_load((workdir / TINY).read_text())
    config["output_dir"] = "runs/tiny"
    (workdir / "mine.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    run = snakemake(workdir, "results/geometry/tiny-wigley/hydrostatics.json", "-j1", "--configfile", "mine.yaml")
    assert (workdir / "runs/tiny/results/geometry/tiny-wigley/hydrostatics.json").is_file(), run.stdout[-2000:]
    assert (workdir / "runs/tiny/logs/geometry/tiny-wigley.log").is_file()
    assert not (workdir / "results").exists() and not (workdir / "reports").exists()
    again = snakemake(workdir, "results/geometry/tiny-wigley/hydrostatics.json", "-j1", "--configfile", "mine.yaml")
    assert "Nothing to be done" in again.stdout


def test_report_provenance_names_the_config_file_and_its_hash(tiny_run):
    """Issue 12, item 6: the report's provenance gives the config file with its SHA-256 and the
    workflow checkout's state (no git checkout in the copy: the row is left out)."""
    workdir, _ = tiny_run
    text = (workdir / "reports/validation.html").read_text(encoding="utf-8")
    digest = file_sha256(workdir / TINY)
    assert f"<code>{workdir / TINY}</code>, SHA-256 <code>{digest}</code>" in text
    assert '<nav id="toc">' in text and '<a href="#provenance">' in text
    assert '<a href="#seastate">' in text  # main's sections are in the contents too (built from the h2s)


def test_tiny_run_writes_the_seastate_results_and_report_section(tiny_run):
    workdir, _ = tiny_run
    for name in ("statistics.csv", "spectra.csv", "criteria.csv", "seastate.json"):
        assert (workdir / "results/seastate/tiny-wigley" / name).is_file()
    limits = pd.read_csv(workdir / "results/operability/tiny-wigley/limiting_hs.csv")
    assert (limits[limits.criterion == "all"]["hs_limit_m"] > 0).all()
    assert not (workdir / "results/seastate/tiny-transom").exists()   # not in seastate.hulls
    html = (workdir / "reports/validation.html").read_text()
    assert 'id="seastate"' in html and "Froude-scaled from L = 3 m to 100 m" in html

# Strip-theory seakeeping validation: offsets -> sections -> sectional coefficients -> RAOs
# -> metrics -> figures -> report. Run `snakemake -j2`; another config: `--configfile other.yaml`
# (its relative paths are relative to the working directory). Config keys: config/README.md.

from snakemake.utils import min_version, validate

import os
import sys

from seakeeping.io.check import check, for_output_dir
from seakeeping.io.config import apply_preset
from seakeeping.io.jobs import cancel_rescheduling_timers, drop_local_job_rate_limit, start_worker_server
from seakeeping.io.stale import clear_stale, mark_stale

min_version("8.0")

# The job workers' forkserver imports numpy, pandas and matplotlib while this process parses the
# config and builds the DAG (seakeeping.io.jobs; not in a cluster job's process).
if workflow.is_main_process:
    start_worker_server()


# The shipped config, unless --configfile names others (then those alone, not merged into this).
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"


REPORTS = ["reports/validation.html", "reports/validation.pdf"]

# `seakeeping check` before any job: the config files (size, YAML aliases, repeated keys), the
# schema and the cross-field checks, then every offsets and tank file, all problems at once, one
# line each, no traceback. validate() fills in the schema defaults. Jobs (main process only) skip it;
# SEAKEEPING_CHECK_FILES=off skips reading the files (the jobs still refuse a bad one, one line each).
# check() applies the config's preset (apply_preset) BEFORE the schema: a preset's key set
# otherwise is an error, a default is not.
if workflow.is_main_process:
    _problems = check(
        config,
        configfiles=workflow.configfiles,
        read_files=os.environ.get("SEAKEEPING_CHECK_FILES", "on") != "off",
        fill_defaults=lambda c: validate(c, "workflow/schemas/config.schema.yaml"),
    )
    if _problems:
        if not workflow.dryrun:
            mark_stale(REPORTS, "the input check failed")
        print(*_problems, sep="\n", file=sys.stderr)
        print(f"seakeeping check: {len(_problems)} problem(s); nothing was run", file=sys.stderr)
        sys.exit(1)
else:
    apply_preset(config)
    validate(config, "workflow/schemas/config.schema.yaml")

# output_dir: the whole workflow runs there (Snakemake's workdir), the config's input paths made
# absolute first, so they still name the files they named (seakeeping.io.check.for_output_dir).
if config.get("output_dir"):
    for_output_dir(config, workflow.workdir_init)

    workdir: config["output_dir"]


include: "workflow/rules/common.smk"
include: "workflow/rules/reconstruction_common.smk"
include: "workflow/rules/speed_common.smk"
include: "workflow/rules/series_common.smk"
include: "workflow/rules/geometry.smk"
include: "workflow/rules/hydrodynamics.smk"
include: "workflow/rules/motions.smk"
include: "workflow/rules/reconstruction.smk"
include: "workflow/rules/validation.smk"
include: "workflow/rules/speed.smk"
include: "workflow/rules/seastate.smk"
include: "workflow/rules/method_comparison.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/series.smk"
include: "workflow/rules/report_figures.smk"


localrules:
    all,


# Local jobs: no job rate limit (its timers kept the scheduler busy; seakeeping.io.jobs).
onstart:
    drop_local_job_rate_limit(workflow)


# A failed run renames the previous report to validation.STALE.html/.pdf (banner inside), so it
# cannot be taken for the current one; a successful run removes those copies. Either way the
# scheduler's idle wake-up timers are cancelled (left by runs that keep the job rate limit, e.g. on a
# cluster): Python's exit would wait ~1 s for the last one.
onerror:
    mark_stale(REPORTS, "a job failed; see the messages above")
    cancel_rescheduling_timers()


onsuccess:
    clear_stale(REPORTS)
    cancel_rescheduling_timers()


rule all:
    input:
        REPORTS,
        series_targets(),
        series_offsets_targets(),

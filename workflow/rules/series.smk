# Systematic series (issue 14): one job per batch of variants computes every speed and frequency
# of its variants in one process (offsets generated in memory); a light merge per series. The
# report's series section reads the merged summaries (report.smk). Helpers: series_common.smk.
# The scripts run in the worker pool like the validation jobs' (seakeeping.io.jobs): a batch in a
# cluster job (profiles/slurm) runs its script inline in that job's process.


localrules:
    series_summary,


rule series_batch:
    input:
        script=job_script("series_batch.py"),
    output:
        raos="results/series/{series}/batches/batch-{batch}.raos.csv",
        summary="results/series/{series}/batches/batch-{batch}.summary.csv",
        unrealisable="results/series/{series}/batches/batch-{batch}.unrealisable.csv",
        sidecar="results/series/{series}/batches/batch-{batch}.json",
    params:
        **rule_params("series_batch", hull=None),
        settings=series_settings_of,  # this batch's part of the series: block (RULE_KEYS: no hull key)
    log:
        "logs/series/{series}/batch-{batch}.log",
    priority: 20  # needs no other job's output: early, beside the validation jobs, not last before the report
    run:
        SCRIPTS.run(locals())  # series_batch.py in a worker process (seakeeping.io.jobs)


rule series_summary:
    input:
        summaries=series_summaries_of,
        unrealisable=series_unrealisable_of,
        script=job_script("series_summary.py"),
    params:
        **rule_params("series_summary", hull=None),
    output:
        summary="results/series/{series}/summary.csv",
        unrealisable="results/series/{series}/unrealisable.csv",
    log:
        "logs/series/{series}/summary.log",
    run:
        SCRIPTS.run(locals())  # series_summary.py in a worker process (seakeeping.io.jobs)


rule series_offsets:
    input:
        script=job_script("series_offsets.py"),
    output:
        directory("results/series/{series}/offsets/batch-{batch}"),
    params:
        **rule_params("series_offsets", hull=None),
        settings=series_settings_of,  # this batch's part of the series: block (RULE_KEYS: no hull key)
    log:
        "logs/series/{series}/offsets-{batch}.log",
    run:
        SCRIPTS.run(locals())  # series_offsets.py in a worker process (seakeeping.io.jobs)

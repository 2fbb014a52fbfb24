# Helpers of the systematic-series rules (series.smk), included after common.smk.
#
#   SERIES                      the configured series names (config `series:`), in config order
#   series_batches(name)        its batch tags ["0000", "0001", ...] (seakeeping.series.spec)
#   series_targets()            every series' merged summary and unrealisable list
#   series_settings_of(wc)      param: what batch {batch} of series {series} depends on (its own
#                               variants + the computation keys + globals), so editing or
#                               appending variants reruns only the batches whose content changed
#   series_batch_files(wc, kind) input function: the batch tables of series {series}
#
# Wildcards: {series} matches configured names only, {batch} four digits.

from seakeeping.series.spec import amecrc_models, batch_count, batch_settings, batch_tag, check_all_series

check_all_series(config)

SERIES = list(config.get("series") or {})


def series_batches(name):
    return [batch_tag(i) for i in range(batch_count(config["series"][name]))]


def series_targets():
    return [f"results/series/{name}/{kind}.csv" for name in SERIES for kind in ("summary", "unrealisable")]


def series_offsets_targets():
    return [
        f"results/series/{name}/offsets/batch-{tag}"
        for name in SERIES
        if config["series"][name]["write_offsets"]
        for tag in series_batches(name)
    ]


def series_settings_of(wildcards):
    return batch_settings(config, wildcards.series, int(wildcards.batch))


def series_summaries_of(wildcards):
    return [f"results/series/{wildcards.series}/batches/batch-{tag}.summary.csv" for tag in series_batches(wildcards.series)]


def series_unrealisable_of(wildcards):
    return [
        f"results/series/{wildcards.series}/batches/batch-{tag}.unrealisable.csv"
        for tag in series_batches(wildcards.series)
    ]


wildcard_constraints:
    series=_alternatives(SERIES) if SERIES else "(?!)",
    batch=r"\d{4}",

# The figures of the report's sea-state and systematic-series sections (issue 14, item 5): drawn
# here, in jobs that run beside the validation jobs, not in report_html, the pipeline's serial tail.
# Each figure is saved as SVG (embedded by report_html) and PDF beside it (stamped by report_pdf),
# byte-equal to what report_html drew inline before (seakeeping.report.seastate/series). One job per
# sea-state hull and one per series; SEASTATE_HULLS (seastate.smk), SERIES (series_common.smk),
# hull_fn_pairs, hull_entry, rao_csv (common.smk).


rule figures_seastate:
    input:
        spectra="results/seastate/{hull}/spectra.csv",
        statistics="results/seastate/{hull}/statistics.csv",
        limiting_hs="results/operability/{hull}/limiting_hs.csv",
        script=job_script("figures_seastate.py"),
    output:
        # seakeeping.report.seastate.FIGURES, each with its PDF beside it
        spectra="results/figures/seastate/{hull}/spectra.svg",
        sweep="results/figures/seastate/{hull}/sweep.svg",
        limiting="results/figures/seastate/{hull}/limiting.svg",
        pdfs=[f"results/figures/seastate/{{hull}}/{name}.pdf" for name in ("spectra", "sweep", "limiting")],
    params:
        **rule_params("figures_seastate"),
    log:
        "logs/figures/seastate/{hull}.log",
    run:
        SCRIPTS.run(locals())  # figures_seastate.py in a worker process (seakeeping.io.jobs)


rule figures_series:
    input:
        summary="results/series/{series}/summary.csv",
        # the AMECRC models placed on the charts (seakeeping.report.series.amecrc_points)
        raos=[rao_csv(hull, tag) for hull in amecrc_models(config) for tag in fn_tags(hull)],
        script=job_script("figures_series.py"),
    output:
        # one chart per Fn, fn-<tag>.svg + .pdf; none when no parameter varies (known only from the summary)
        charts=directory("results/figures/series/{series}"),
        # the regressions of the peaks printed under the charts (seakeeping.report.series.series_regressions)
        regressions="results/series/{series}/regressions.json",
    params:
        **rule_params("figures_series", hull=None),
    log:
        "logs/figures/series/{series}.log",
    run:
        SCRIPTS.run(locals())  # figures_series.py in a worker process (seakeeping.io.jobs)

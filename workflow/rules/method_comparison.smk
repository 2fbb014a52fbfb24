# Choice of methods (issue 11, item 4): one job runs every section method x theory x excitation
# on every configured hull with tank data, at every Froude number of its data files, and ranks
# them by the layer metrics (seakeeping.validation.method_comparison). The section methods are
# report.method_comparison.section_methods (frank costs ~5 s CPU per hull-speed; see
# config/README.md). The report's appendix "Choice of methods" reads results/method_comparison/.


rule method_comparison:
    input:
        sections=[f"results/geometry/{hull}/sections.csv" for hull in COMPARISON_HULLS],
        hydrostatics=[f"results/geometry/{hull}/hydrostatics.json" for hull in COMPARISON_HULLS],
        half_breadths=[f"results/geometry/{hull}/half_breadths.csv" for hull in COMPARISON_HULLS],
        experiments=[path for hull in COMPARISON_HULLS for path in experiments(hull)],
        script=job_script("method_comparison.py"),
    output:
        metrics="results/method_comparison/metrics.csv",
        ranking="results/method_comparison/ranking.csv",
        table="results/method_comparison/ranking.md",
        index="results/method_comparison/index.json",
    params:
        hulls=COMPARISON_HULLS,
        settings=comparison_settings(),
        **rule_params("method_comparison", hull=None),
    log:
        "logs/method_comparison.log",
    priority: 20  # one of the longest jobs (~2 s of CPU): early, on one core beside the others
    run:
        SCRIPTS.run(locals())  # method_comparison.py in a worker process (seakeeping.io.jobs)

# Geometry: offsets -> sections, their contours (half-breadth grid) and hydrostatics per hull;
# published vs computed particulars.


localrules:
    particulars,


rule geometry:
    input:
        offsets=offsets_of,
        script=job_script("geometry.py"),
    output:
        sections="results/geometry/{hull}/sections.csv",
        hydrostatics="results/geometry/{hull}/hydrostatics.json",
        half_breadths="results/geometry/{hull}/half_breadths.csv",
    params:
        **rule_params("geometry"),
    log:
        "logs/geometry/{hull}.log",
    priority: 10  # ~0.1 s each; every hull's first, so the long method_comparison job can start early
    run:
        SCRIPTS.run(locals())  # geometry.py in a worker process (seakeeping.io.jobs)


rule particulars:  # params: `published` alone (RULE_KEYS); the rest it reads is in the hydrostatics
    input:
        hydrostatics=[hydrostatics_json(hull) for hull in HULLS],
        script=job_script("particulars.py"),
    output:
        "results/particulars.csv",
    params:
        hulls=HULLS,  # the order of the hydrostatics inputs
        **rule_params("particulars", hull=None),
    log:
        "logs/particulars.log",
    run:
        SCRIPTS.run(locals())  # particulars.py in a worker process (seakeeping.io.jobs)

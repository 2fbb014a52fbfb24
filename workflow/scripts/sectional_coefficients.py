"""Rule sectional_coefficients_<hull>: the geometry job's sections -> results/sectional/{hull}/fn-{fn}.csv
(tidy, long) and its JSON sidecar, for every configured speed of the hull in one process."""

from seakeeping.conventions import fn_tag
from seakeeping.geometry import read_geometry
from seakeeping.io.config import rule_settings, wave_omega
from seakeeping.io.joblog import job_log
from seakeeping.io.provenance import write_json
from seakeeping.strip import sectional_table
from seakeeping.tools.files import write_csv_frame

with job_log(snakemake.log[0]) as log:  # noqa: F821 (snakemake is injected)
    smk = snakemake  # noqa: F821
    settings = rule_settings(smk.config, smk.params.hull, "sectional_coefficients")  # the keys its params carry
    entry, glob = settings["entry"], settings["global"]
    sections = read_geometry(smk.input.sections, smk.input.hydrostatics, smk.input.half_breadths).sections
    omega = wave_omega(entry["frequency_hz"], glob["frequencies"])
    tags = [fn_tag(fn) for fn in entry["froude"]]  # the order of the outputs
    for tag, table, sidecar in zip(tags, smk.output.tables, smk.output.sidecars, strict=True):
        froude = float(tag)
        log.info("%s Fn %.3f: %d sections x %d frequencies", settings["hull"], froude, sections.x.size, omega.size)
        frame = sectional_table(
            sections, omega, froude, rho=entry["rho"], g=glob["g"], terms=glob["terms"], length=entry["length"],
            section_method=glob["section_method"], mapping_terms=glob["mapping_terms"],
            frank_segments=glob["frank_segments"],
        )
        write_csv_frame(table, frame)  # frame.to_csv's text, twice as fast for these full-precision floats
        diagnostics = [d.as_dict() for d in frame.attrs["diagnostics"]]
        log.info("%d sectional diagnostics", len(diagnostics))
        write_json(sidecar, {"hull": settings["hull"], "froude": froude, "section_method": glob["section_method"],
                             "units": frame.attrs["units"], "diagnostics": diagnostics})

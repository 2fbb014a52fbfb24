# Helpers shared by every rule file (included first by the Snakefile, after config validation).
#
# Names for validation.smk and report.smk too.
#
#   HULLS                  list of the configured hull ids, in config order
#   hull_entry(hull)       the hull's config entry (schema defaults filled in)
#   fn_tags(hull)          the hull's Froude numbers as file-name tags, three decimals: ["0.285", "0.570"]
#   hull_fn_pairs()        [(hull, fn_tag), ...] over every configured hull and speed
#   experiments(hull)      the hull's tank-data files (list, possibly empty)
#   hydrostatics_json(hull), rao_csv(hull, fn), rao_json(hull, fn)
#                          result paths (docs/architecture.md); fn is a tag ("0.285") or a number
#   sectional_csv(hull, fn), sectional_json(hull, fn), coefficients_csv(hull, fn), metrics_csv(hull, fn)
#                          result paths of the per-hull jobs (all the hull's speeds in one process)
#   rule_params(rule[, hull]) params of a rule: one text per config key it reads
#                          (seakeeping.io.config.RULE_KEYS), so kg reruns motions only and
#                          `snakemake -n` names the changed key, and seakeeping_source (SOURCE, the
#                          package's version and source digest); hull=id for a rule of one hull
#                          (the per-hull loop rules motions_<hull>, reconstruction_<hull>, ...)
#   VUGTS1968_PATH         the Vugts (1968) semicircle data shipped in the package (Figure S1)
#   SCRIPTS, job_script(name)   how the validation jobs run their script, e.g.
#                          input `script=job_script("geometry.py")` and the one-line run block
#                          `SCRIPTS.run(locals())`: workflow/scripts/geometry.py runs in a persistent
#                          worker process, not a new Python per job (seakeeping.io.jobs). The script
#                          as an input reruns the jobs whose script changed (as the script directive
#                          did). Run blocks take no conda directive (installation: README.md).
#
# Input functions, taking the wildcards of a job: offsets_of, experiments_of, sections_csv_of,
# hydrostatics_json_of, half_breadths_csv_of (the geometry job's outputs for the job's hull; they
# reject a (hull, fn) pair the config does not list, as offsets_of does).
#
# `snakemake --lint` flags a .smk file that has both `def`s and rules. So functions live here, rules
# in the stage files.
#
# Wildcards: {hull} matches only configured hull ids and {fn} only configured Froude tags;
# offsets_of rejects a (hull, fn) pair the config does not list.


import json
import os
import re

from seakeeping.conventions import fn_tag
from seakeeping.io.config import RULE_KEYS, rule_param_texts
from seakeeping.io.jobs import ScriptRunner
from seakeeping import __version__
from seakeeping.io.provenance import canonical_json, source_digest
from seakeeping.validation.reference import VUGTS1968_PATH

HULLS = list(config["hulls"])

# Every rule's param seakeeping_source (rule_params): results of other package code (an upgrade,
# an edited module or template) are out of date, as those of another config value are.
SOURCE = f"seakeeping {__version__}, source sha256 {source_digest()}"

# Worker pool in the process that schedules the jobs here (the workflow profile sets
# force-use-threads, so a run: job is a thread of it); inline in a cluster job's own process.
SCRIPTS = ScriptRunner(config, pool=workflow.is_main_process, cores=workflow.resource_settings.cores)


def job_script(name):
    """workflow/scripts/<name> relative to the working directory (absolute under output_dir)."""
    path = os.path.join(workflow.basedir, "workflow", "scripts", name)
    relative = os.path.relpath(path)
    return path if relative.startswith("..") else relative


def hull_entry(hull):
    return config["hulls"][hull]


def fn_tags(hull):
    return [fn_tag(fn) for fn in hull_entry(hull)["froude"]]


def hull_fn_pairs():
    return [(hull, tag) for hull in HULLS for tag in fn_tags(hull)]


def experiments(hull):
    return list(hull_entry(hull)["experiments"])



def hydrostatics_json(hull):
    return f"results/geometry/{hull}/hydrostatics.json"


def rao_csv(hull, fn):
    return f"results/rao/{hull}/fn-{fn_tag(fn)}.csv"


def rao_json(hull, fn):
    return f"results/rao/{hull}/fn-{fn_tag(fn)}.json"


def sectional_csv(hull, fn):
    return f"results/sectional/{hull}/fn-{fn_tag(fn)}.csv"


def sectional_json(hull, fn):
    return f"results/sectional/{hull}/fn-{fn_tag(fn)}.json"


def coefficients_csv(hull, fn):
    return f"results/coefficients/{hull}/fn-{fn_tag(fn)}.csv"


def metrics_csv(hull, fn):
    return f"results/metrics/{hull}/fn-{fn_tag(fn)}.csv"



def experiments_of(wildcards):
    return experiments(wildcards.hull)



def offsets_of(wildcards):
    fn = getattr(wildcards, "fn", None)
    if fn is not None and fn not in fn_tags(wildcards.hull):
        raise ValueError(
            f"Fn {fn} is not configured for hull {wildcards.hull} "
            f"(hulls.{wildcards.hull}.froude lists {', '.join(fn_tags(wildcards.hull))})"
        )
    return hull_entry(wildcards.hull)["offsets"]


def sections_csv_of(wildcards):
    offsets_of(wildcards)  # checks the (hull, fn) pair
    return f"results/geometry/{wildcards.hull}/sections.csv"


def hydrostatics_json_of(wildcards):
    offsets_of(wildcards)
    return hydrostatics_json(wildcards.hull)


def half_breadths_csv_of(wildcards):
    offsets_of(wildcards)
    return f"results/geometry/{wildcards.hull}/half_breadths.csv"



def rule_params(rule, hull="{hull}"):
    """A rule's params: one per config key it reads (RULE_KEYS), e.g. kg="hulls.h.kg = 0.05"; use as
    `params: **rule_params("motions")` ({hull} wildcard), rule_params(rule, hull=id) for a rule of
    one hull, rule_params(rule, hull=None) for a job over all hulls (a key's text lists every
    hull's value). The script gets the values from rule_settings(snakemake.config, hull, rule)."""
    if hull != "{hull}":
        return {**rule_param_texts(config, hull, rule), "seakeeping_source": SOURCE}
    entry_keys, global_keys = RULE_KEYS[rule]
    names = list(entry_keys) + [f"global_{key}" for key in global_keys]
    return {**{name: (lambda name: lambda wildcards: rule_param_texts(config, wildcards.hull, rule)[name])(name)
               for name in names}, "seakeeping_source": SOURCE}



def _alternatives(values):
    return "|".join(re.escape(value) for value in sorted(set(values), key=len, reverse=True))


wildcard_constraints:
    hull=_alternatives(HULLS),
    fn=_alternatives(tag for hull in HULLS for tag in fn_tags(hull)),


# Choice of methods (method_comparison.smk): hulls with tank data, and what the job depends on.
COMPARISON_HULLS = [hull for hull in HULLS if experiments(hull)]


def comparison_settings():
    method_comparison = config.get("report", {}).get("method_comparison", {})
    settings = {key: config.get(key) for key in ("g", "terms", "transom", "frequencies", "theory",
                                                  "excitation", "section_method", "mapping_terms",
                                                  "frank_segments")}
    settings["section_methods"] = list(method_comparison.get("section_methods", ["lewis", "close_fit"]))
    settings["entries"] = {hull: hull_entry(hull) for hull in COMPARISON_HULLS}
    return json.loads(canonical_json(settings))

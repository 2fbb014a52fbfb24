"""The reconstruction band (issue 15): alternative AMECRC reconstructions, their RAO envelope, the
config block, the banded figures and the report's caption and summary.

Source of the targets: data/reference/amecrc_table1_particulars.csv (Table 1 of the seed paper);
the shipped tables' tolerances: README ("displacement and wetted surface to < 0.001 %, B and T
exactly") and tests/test_amecrc_reconstruction.py (CB).
"""

from __future__ import annotations

import copy
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from chromium import dump_dom  # tests/chromium.py
from seakeeping.geometry import hydrostatics, read_offsets
from seakeeping.geometry.reconstruction_variants import (
    TOLERANCES, VARIANTS, fit_variant, particulars_from, shipped_form)
from seakeeping.io.config import hull_settings, wave_omega
from seakeeping.strip import compute_motions
from seakeeping.validation.envelope import ENVELOPE_COLUMNS, rao_envelope, reconstruction_band

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = pd.read_csv(ROOT / "data/reference/amecrc_table1_particulars.csv", comment="#",
                     dtype={"model": str}).set_index("model")
MODELS = list(TABLE1.index)
SCHEMA = str(ROOT / "workflow" / "schemas" / "config.schema.yaml")
MAIN = ROOT / "config" / "config.yaml"
RHO = 1000.0  # [kg/m^3], the AMECRC tank's fresh water


def load_config():
    with open(MAIN) as handle:
        config = yaml.safe_load(handle)
    validate(config, SCHEMA)
    return config


@pytest.fixture(scope="module")
def config():
    return load_config()


def shipped(model):
    return read_offsets(ROOT / f"data/offsets/amecrc-{model}.xlsx")


@pytest.fixture(scope="module")
def fitted():
    """Every variant of every model, refitted (0.05 s a fit)."""
    out = {}
    for model in MODELS:
        table = shipped(model)
        target = particulars_from(table, cb=TABLE1.loc[model].CB)
        out[model] = [fit_variant(name, target, shipped_form(table)) for name in VARIANTS]
    return out


@pytest.mark.parametrize("model", MODELS)
def test_every_used_variant_meets_table_1_with_the_shipped_tolerances(model, fitted):
    row = TABLE1.loc[model]
    beam = row.L_m / row.L_over_B
    draft = beam / row.B_over_T
    used = [v for v in fitted[model] if v.accepted]
    assert len(used) >= 8  # measured: 8-10 of 10 per model
    for v in used:
        # checked here independently of check_table, from Table 1 itself
        h = hydrostatics(v.table, rho=RHO)
        assert h.displacement == pytest.approx(row.displacement_kg, rel=1e-5), v.name  # shipped: < 0.001 %
        assert h.wetted_surface == pytest.approx(row.wetted_surface_m2, rel=1e-5), v.name  # shipped: < 0.001 %
        assert h.beam == pytest.approx(beam, abs=1e-6), v.name  # exact to the files' 1e-6 m rounding
        assert h.draft == pytest.approx(draft, rel=1e-15), v.name  # the top waterline is T
        # Table 1's printed CB agrees with its own displacement to 0.0011 (#05) + the print's 0.0005
        assert h.cb == pytest.approx(row.CB, abs=1.6e-3), v.name
        # the variant really differs from the shipped lines (not a copy of them): by far more than
        # the files' 1e-6 m rounding (measured: at least 0.9 mm, max-beam-0.52 of #03)
        assert np.abs(v.table.half_breadths - shipped(model).half_breadths).max() > 1e-4, v.name


def test_variants_that_cannot_meet_table_1_are_reported_with_the_reason(fitted):
    rejected = {m: {v.name: v.reasons for v in fitted[m] if not v.accepted} for m in MODELS}
    # docs/amecrc-reconstruction.md: without a hollow garboard (p >= 1) the family cannot reach
    # Table 1's large wetted surfaces of the small-CB models 06 and 07
    for model in ("06", "07"):
        assert "garboard-1.0" in rejected[model]
        assert any("wetted surface" in r for r in rejected[model]["garboard-1.0"])
    for model, names in rejected.items():
        for name, reasons in names.items():
            assert reasons and all(isinstance(r, str) and r for r in reasons), (model, name)
    for model in MODELS:  # accepted ones carry no reasons
        assert all(not v.reasons for v in fitted[model] if v.accepted)


def test_schema_lists_exactly_the_catalogue(config):
    with open(SCHEMA) as handle:
        schema = yaml.safe_load(handle)
    block = schema["properties"]["reconstruction"]["properties"]["variants"]
    assert block["items"]["enum"] == list(VARIANTS)
    assert block["default"] == list(VARIANTS)
    assert config["reconstruction"]["variants"] == list(VARIANTS)


def test_config_block_defaults_on():
    config = load_config()
    del config["reconstruction"]
    validate(config, SCHEMA)
    assert config["reconstruction"] == {"enabled": True, "variants": list(VARIANTS)}


@pytest.mark.parametrize("block, where", [
    ({"enabled": "yes"}, "enabled"),
    ({"variants": ["garboard-0.9"]}, "garboard-0.9"),
    ({"variants": []}, "variants"),
    ({"variants": ["forefoot-5", "forefoot-5"]}, "variants"),
    ({"enabled": True, "colour": "blue"}, "colour"),
])
def test_config_block_is_validated(block, where):
    config = load_config()
    config["reconstruction"] = block
    with pytest.raises(WorkflowError) as err:
        validate(config, SCHEMA)
    text = str(err.value) + str(err.value.__cause__ or "") + "".join(map(str, err.value.args))
    assert where in text


def shipped_raos(config, hull, froude):
    s = hull_settings(config, hull)
    e, g = s["entry"], s["global"]
    return compute_motions(ROOT / e["offsets"], froude=froude, omega=wave_omega(e["frequency_hz"], g["frequencies"]),
                           kyy=e["kyy"], kg=e["kg"], lcg=e["lcg"], mass=e["displacement"], rho=e["rho"],
                           g=g["g"], n_sections=g["sections"], theory=g["theory"], transom=g["transom"],
                           terms=g["terms"], length=e["length"], excitation=g["excitation"]).raos


@pytest.fixture(scope="module")
def band07(config):
    hull = "amecrc-07"
    settings = hull_settings(config, hull)
    with pytest.warns(Warning):  # Fn 0.57 > 0.4: FroudeNumberWarning of the shipped table
        raos = [shipped_raos(config, hull, fn) for fn in settings["entry"]["froude"]]
    e, g = settings["entry"], settings["global"]
    return raos, reconstruction_band(shipped(hull.split("-")[1]), raos, settings, list(VARIANTS),
                                     omega=wave_omega(e["frequency_hz"], g["frequencies"]))


def test_band_contains_the_shipped_curve_at_every_frequency(band07):
    raos, bands = band07
    for table, (envelope, sidecar) in zip(raos, bands):
        assert list(envelope.columns) == list(ENVELOPE_COLUMNS)
        np.testing.assert_array_equal(envelope["frequency_hz"], table["frequency_hz"])  # same grid
        for q in ("heave", "pitch", "accel_nd"):
            assert np.all(envelope[f"{q}_min"] <= table[q]) and np.all(table[q] <= envelope[f"{q}_max"]), q
        # a band, not a line: the lines matter (measured largest heave width 0.12-0.15 for #07)
        width = envelope["heave_max"] - envelope["heave_min"]
        assert width.max() > 0.05
        assert sidecar["members"] == 1 + len(sidecar["used"]) == 10  # shipped + 9: garboard-1.0 rejected
        assert sidecar["rejected"].keys() == {"garboard-1.0"}
        # the sidecar carries every variant's parameters and fitted particulars
        assert [v["name"] for v in sidecar["variants"]] == list(VARIANTS)
        assert sidecar["shipped"]["name"] == "shipped" and sidecar["shipped"]["accepted"]
        for v in [sidecar["shipped"], *sidecar["variants"]]:
            assert {"form", "measured", "accepted", "overrides"} <= v.keys()
            assert v["form"]["beam"] == pytest.approx(0.4)
        assert sidecar["tolerances"] == TOLERANCES


def test_band_summary_numbers_match_the_envelope(band07):
    raos, bands = band07
    envelope, sidecar = bands[1]  # Fn 0.57
    s = sidecar["summary"]
    width = (envelope["pitch_max"] - envelope["pitch_min"]).to_numpy()
    assert s["pitch_width_max"] == pytest.approx(width.max(), rel=1e-12)
    assert s["heave_peak"]["shipped"] == pytest.approx(raos[1]["heave"].max(), rel=1e-12)
    assert s["heave_peak"]["min"] <= s["heave_peak"]["shipped"] <= s["heave_peak"]["max"]
    # the largest heave width is no less than the spread of the peaks (the envelope bounds both)
    assert envelope["heave_max"].max() == pytest.approx(s["heave_peak"]["max"], rel=1e-12)


def test_envelope_rejects_another_frequency_grid():
    f = np.linspace(0.3, 2.0, 5)
    table = pd.DataFrame({"frequency_hz": f, "omega": 2 * np.pi * f, "wavelength_over_L": 1.0,
                          "omega_sqrt_L_over_g": 1.0, "heave": 1.0, "pitch": 1.0, "accel_nd": 1.0})
    other = table.iloc[:4].copy()
    other.attrs["variant"] = "x"
    with pytest.raises(ValueError, match="variant x has another frequency grid"):
        rao_envelope(table, [other])


def test_shipped_table_without_form_metadata_is_a_clear_error():
    table = read_offsets(ROOT / "tests/data/tiny/transom.csv")
    with pytest.raises(ValueError, match=r"transom.csv: metadata lacks form_length"):
        shipped_form(table, source="tests/data/tiny/transom.csv")


# --- the workflow: which hulls get envelope jobs -------------------------------------------------

def snakemake_text(tmp_path, config, *args):
    """Output of ``snakemake *args`` on the shipped workflow with ``config`` (nothing is run)."""
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    exe = ROOT / ".venv" / "bin" / "snakemake"
    run = subprocess.run([str(exe) if exe.exists() else "snakemake", *args, "--configfile", str(path)],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return run.stdout + run.stderr


def test_published_lines_hulls_get_no_envelope_job(tmp_path, config):
    rules = set(re.findall(r"^reconstruction_(\w+)$", snakemake_text(tmp_path, config, "--list-rules"), re.M))
    assert rules == {f"amecrc_0{i}" for i in range(1, 8)}  # no wigley_*: their lines are published
    # a published-lines hull's figures need no envelope; a reconstructed hull's do
    plain = snakemake_text(tmp_path, config, "-n", "--forceall", "results/figures/wigley-III/fn-0.000_heave.svg")
    assert "_envelope" not in plain and "rule reconstruction_" not in plain
    banded = snakemake_text(tmp_path, config, "-n", "--forceall", "results/figures/amecrc-01/fn-0.570_heave.svg")
    assert "results/rao/amecrc-01/fn-0.570_envelope.csv" in banded and "rule reconstruction_amecrc_01" in banded
    off = copy.deepcopy(config)
    off["reconstruction"]["enabled"] = False
    assert "reconstruction_" not in snakemake_text(tmp_path, off, "--list-rules")


# --- the report -------------------------------------------------------------------------------------

def test_report_context_bands_only_reconstructed_hulls(tmp_path):
    from seakeeping.report.html import rao_figures, reconstruction_context
    from seakeeping.report.reconstruction import band_label, band_members

    config = {"hulls": {"amecrc-03": {"title": "AMECRC model #03", "froude": [0.57],
                                      "source": "reconstructed from principal particulars"},
                        "wigley-III": {"title": "Wigley III", "froude": [0.2], "source": "published lines"}}}
    for hull, tag in (("amecrc-03", "0.570"), ("wigley-III", "0.200")):
        (tmp_path / hull).mkdir()
        for q in ("heave", "pitch", "accel"):
            (tmp_path / hull / f"fn-{tag}_{q}.svg").write_text("<svg/>")
    summary = {"heave_width_max": 0.17, "heave_width_max_at_hz": 0.86, "pitch_width_max": 0.12,
               "pitch_width_max_at_hz": 0.88, "accel_nd_width_max": 4.1, "accel_nd_width_max_at_hz": 0.87,
               "heave_peak": {"shipped": 1.19, "min": 1.11, "max": 1.24},
               "pitch_peak": {"shipped": 0.96, "min": 0.96, "max": 0.97},
               "heave_at_hz": {"shipped": 0.238, "min": 0.192, "max": 0.25}}
    envelopes = [{"hull": "amecrc-03", "froude": 0.57, "members": 12, "rejected": {}, "summary": summary}]
    figs = rao_figures(config, tmp_path, {}, ["amecrc-03", "wigley-III"], 4, band_members(envelopes))
    assert [f.hull for f in figs] == ["amecrc-03"] * 3 + ["wigley-III"] * 3
    assert all(band_label(12) in f.caption for f in figs[:3])
    assert all("reconstructions" not in f.caption for f in figs[3:])
    row = reconstruction_context(config, envelopes)["reconstruction_band"]["rows"][0]
    assert row[:4] == ["AMECRC model #03", "0.57", "12", "0.170 (0.86)"]
    assert "1.19 (1.11-1.24)" in row
    assert reconstruction_context(config, [])["reconstruction_band"]["rows"] == []


@pytest.fixture(scope="module")
def banded_report(tmp_path_factory, band07):
    """A report of one banded hull (AMECRC #07, real envelope) and one published-lines hull."""
    from seakeeping.io.provenance import read_json, write_json
    from seakeeping.report.figures import rao_figure, save_svg
    from seakeeping.report.html import build_context, write_html, write_pdf
    from seakeeping.report.reconstruction import band_of
    from seakeeping.validation.metrics import summary

    tmp = tmp_path_factory.mktemp("band-report")
    raos, bands = band07
    config = {"g": 9.81, "sections": 41, "terms": 7, "theory": "stf", "transom": True, "frequencies": 200,
              "report": {"title": "Band test", "x_axis": "frequency_hz", "tested_range_hz": [0.6, 1.4],
                         "figure_order": ["amecrc-07"], "first_figure_number": 4},
              "hulls": {"amecrc-07": {"title": "AMECRC model #07", "length": 1.6, "froude": [0.285, 0.57],
                                      "source": "reconstructed from principal particulars",
                                      "frequency_hz": [0.3, 2.0], "experiments": []},
                        "wigley-III": {"title": "Wigley III", "source": "published lines", "length": 3.0,
                                       "froude": [0.2], "frequency_hz": [0.41, 1.15], "experiments": []}}}
    figures, sidecars = tmp / "figures", []
    for (hull, fn), table in [(("amecrc-07", 0.285), raos[0]), (("amecrc-07", 0.57), raos[1]),
                              (("wigley-III", 0.2), raos[0])]:
        band = None
        if hull == "amecrc-07":
            envelope, car = bands[[0.285, 0.57].index(fn)]
            envelope.to_csv(tmp / f"{fn}.csv", index=False)
            write_json(tmp / f"{fn}.json", car)
            band, _ = band_of(tmp / f"{fn}.csv", read_json(tmp / f"{fn}.json")), sidecars.append(car)
        for q in ("heave", "pitch", "accel"):
            save_svg(rao_figure(table, q, length=config["hulls"][hull]["length"], band=band),
                     figures / hull / f"fn-{fn:.3f}_{q}.svg")
        (figures / hull).mkdir(parents=True, exist_ok=True)
        for name in ("bodyplan", "lewis_fit"):
            shutil.copy(figures / hull / f"fn-{fn:.3f}_heave.svg", figures / hull / f"{name}.svg")
    context = build_context(config, summary=summary([]), particulars=pd.DataFrame(), figures_dir=figures,
                            sidecars=[], tank={}, envelopes=sidecars)
    html, pdf = tmp / "validation.html", tmp / "validation.pdf"
    write_html(html, context)
    write_pdf(html, pdf)
    return {"html": html, "pdf": pdf, "context": context, "figures": figures}


def test_banded_figure_draws_the_band_with_its_legend(banded_report):
    svg = (banded_report["figures"] / "amecrc-07" / "fn-0.570_pitch.svg").read_text()
    assert "range over 10 reconstructions that match Table 1" in svg  # the legend (text stays text)
    plain = (banded_report["figures"] / "wigley-III" / "fn-0.200_pitch.svg").read_text()
    assert "reconstructions" not in plain


def test_pdf_shows_the_band_caption_and_summary(banded_report):
    from pypdf import PdfReader

    text = " ".join(page.extract_text() for page in PdfReader(banded_report["pdf"]).pages)
    flat = re.sub(r"\s+", " ", text)
    from seakeeping.report.html import group_figures

    figures = group_figures(banded_report["context"])
    caps = {f.number: f.caption for f in figures if f.hull == "amecrc-07"}
    assert len(caps) == 6  # Figures 4-9: #07, two speeds, three quantities
    for number, caption in caps.items():
        assert "range over 10 reconstructions that match Table 1" in caption
        assert re.sub(r"\s+", " ", caption) in flat, number
    wigley = [f for f in figures if f.hull == "wigley-III"]
    assert wigley and all("reconstructions" not in f.caption for f in wigley)
    assert "How much the reconstructed lines matter" in flat
    # the summary states the envelopes' numbers: #07 at Fn 0.57, largest heave width
    envelope = pd.read_csv(banded_report["html"].parent / "0.57.csv")
    largest = (envelope["heave_max"] - envelope["heave_min"]).max()
    assert f"{largest:.3f} (" in flat


def test_banded_report_in_headless_chromium(banded_report, tmp_path):
    run = dump_dom(banded_report["html"], tmp_path)
    assert run.returncode == 0, run.stderr[-2000:]
    dom = run.stdout
    loaded = re.search(r'data-figures-loaded="(\d+)/(\d+)"', dom)
    assert loaded and loaded.group(1) == loaded.group(2)
    assert re.search(r'data-page-errors="0"', dom)
    assert dom.count("range over 10 reconstructions that match Table 1") >= 6
    assert 'id="reconstruction-band"' in dom


def test_envelope_job_runs_in_the_workflow(tmp_path, config):
    """The real job on a coarse one-hull config: one job writes the envelope beside the RAO table
    (same frequency grid, holding the shipped curve) and the banded figures."""
    for name in ("Snakefile", "workflow", "profiles"):
        (shutil.copytree if (ROOT / name).is_dir() else shutil.copy2)(ROOT / name, tmp_path / name)
    (tmp_path / "data/offsets").mkdir(parents=True)
    shutil.copy2(ROOT / "data/offsets/amecrc-01.xlsx", tmp_path / "data/offsets/amecrc-01.xlsx")
    small = copy.deepcopy(config)
    small.update(sections=11, frequencies=12)  # coarse: seconds, not minutes
    small["report"]["figure_order"] = ["amecrc-01"]
    small["hulls"] = {"amecrc-01": {**config["hulls"]["amecrc-01"], "froude": [0.57]}}
    # the shipped seastate: block names hulls this config drops; the target needs no sea-state job
    small["seastate"]["hulls"] = {"amecrc-01": {"full_scale_length_m": 50.0}}
    (tmp_path / "small.yaml").write_text(yaml.safe_dump(small))
    exe = ROOT / ".venv" / "bin" / "snakemake"
    target = "results/figures/amecrc-01/fn-0.570_pitch.svg"
    run = subprocess.run([str(exe) if exe.exists() else "snakemake", "-j2", target, "--configfile", "small.yaml"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    raos = pd.read_csv(tmp_path / "results/rao/amecrc-01/fn-0.570.csv")
    envelope = pd.read_csv(tmp_path / "results/rao/amecrc-01/fn-0.570_envelope.csv")
    assert list(envelope.columns) == list(ENVELOPE_COLUMNS) and len(envelope) == len(raos) == 12
    np.testing.assert_allclose(envelope["omega"], raos["omega"], rtol=1e-15)
    for q in ("heave", "pitch", "accel_nd"):
        assert np.all(envelope[f"{q}_min"] <= raos[q]) and np.all(raos[q] <= envelope[f"{q}_max"])
    sidecar = yaml.safe_load((tmp_path / "results/rao/amecrc-01/fn-0.570_envelope.json").read_text())
    assert sidecar["members"] == 9  # shipped + 8: garboard-1.0 and transom-immersion-0.2 miss Table 1
    assert set(sidecar["rejected"]) == {"garboard-1.0", "transom-immersion-0.2"}
    assert "range over 9 reconstructions that match Table 1" in (tmp_path / target).read_text()
    assert (tmp_path / "logs/reconstruction/amecrc-01.log").exists()

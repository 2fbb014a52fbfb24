"""One draw for a figure's SVG and PDF (seakeeping.report.dualsave): the SVG byte-equal to a plain savefig's,
the PDF the same page with its text, and the two plain savefig calls wherever the tee cannot draw a figure."""

from __future__ import annotations

import logging

import numpy as np
import pytest
from matplotlib.artist import Artist
from matplotlib.patches import Circle, Rectangle
from matplotlib.ticker import FormatStrFormatter, NullFormatter

from seakeeping.report import dualsave
from seakeeping.report.figures import STYLE, _pyplot, _tight_bbox, figure_pdf_path, save_svg

plt = _pyplot()
SVG_META = {"Date": None, "Title": "a test figure"}
PDF_META = {"CreationDate": None, "Title": "a test figure"}


def _lines_legend_fill_text_log():
    fig, ax = plt.subplots(figsize=(5.6, 3.4))
    f = np.linspace(0.2, 2.0, 60)
    ax.plot(f, 1 / (1 + (f - 1) ** 2 * 9), label="computed |η₃|/ζₐ")
    ax.plot(f[::6], 1 / (1 + (f[::6] - 1) ** 2 * 8), "s", mfc="none", label="tank")
    ax.errorbar(f[::10], np.full(6, 0.5), yerr=0.1, fmt="o", label="scatter")
    ax.fill_between(f, 0.05, 0.2, alpha=0.3, hatch="//", label="tested range")
    ax.axvspan(0.6, 1.4, color="0.9", zorder=0)
    ax.text(0.3, 0.7, "two lines\nof text", rotation=15)
    ax.annotate("peak ωₑ", (1.0, 1.0), (1.4, 0.6), arrowprops={"arrowstyle": "->"})
    ax.set_yscale("log")  # plain tick labels, as the report's (its default ones are mathtext: not teed)
    ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("Wave frequency f [Hz]")
    ax.set_ylabel("Heave RAO |η₃|/ζₐ [-]")
    ax.legend(loc="lower center")
    ax.twinx().set_ylabel("Phase [deg]")
    fig.tight_layout()
    return fig, {}


def _images_meshes_clipped_rasterised():
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(6.0, 3.0))
    z = np.outer(np.sin(np.linspace(0, 3, 20)), np.cos(np.linspace(0, 2, 30)))
    mesh = ax.pcolormesh(np.linspace(0, 1, 31), np.linspace(0, 2, 21), z, cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="Pressure p [Pa]")
    ax.contour(np.linspace(0, 1, 30), np.linspace(0, 2, 20), z, levels=4, colors="k")
    image = bx.imshow(z, extent=(0, 1, 0, 1), interpolation="nearest")
    image.set_clip_path(Circle((0.5, 0.5), 0.4, transform=bx.transData))
    bx.add_patch(Rectangle((0.1, 0.1), 0.5, 0.3, hatch="xx", fill=False, clip_on=True))
    line, = bx.plot([0, 2], [0, 2], lw=3)  # clipped to the axes
    line.set_clip_path(Circle((0.5, 0.5), 0.45, transform=bx.transData))
    rng = np.random.default_rng(1)
    bx.scatter(rng.random(500), rng.random(500), s=4, c=rng.random(500), rasterized=True)
    bx.set_title("Section 5 of 21")
    fig.tight_layout()
    return fig, {"dpi": 150}


FIGURES = {"lines+legend+fill+text+log": _lines_legend_fill_text_log,
           "image+mesh+clip+hatch+raster": _images_meshes_clipped_rasterised}


def _draw(kind):
    with plt.rc_context(STYLE):
        return FIGURES[kind]()


def _plain(fig, tmp_path, savefig, bbox):
    """The files of today's two savefig calls (figures.save_svg before the tee)."""
    svg, pdf = tmp_path / "plain.svg", tmp_path / "plain.pdf"
    with plt.rc_context(STYLE):
        fig.savefig(svg, format="svg", metadata=SVG_META, bbox_inches=bbox, **savefig)
    with plt.rc_context({**STYLE, "pdf.fonttype": 3}):
        fig.savefig(pdf, format="pdf", metadata=PDF_META, bbox_inches=bbox, **savefig)
    return svg, pdf


def _tee(fig, tmp_path, savefig, bbox):
    svg, pdf = tmp_path / "tee.svg", tmp_path / "tee.pdf"
    with plt.rc_context({**STYLE, "pdf.fonttype": 3}):
        done = dualsave.save_both(fig, svg, pdf, svg_metadata=SVG_META, pdf_metadata=PDF_META,
                                  bbox_inches=bbox, **savefig)
    return done, svg, pdf


@pytest.fixture(params=sorted(FIGURES))
def drawn(request, tmp_path):
    fig, savefig = _draw(request.param)
    bbox = _tight_bbox(fig)
    fig.set_layout_engine(None)  # as figures._drop_placeholder_layout
    plain = _plain(fig, tmp_path, savefig, bbox)
    done, *tee = _tee(fig, tmp_path, savefig, bbox)
    plt.close(fig)
    return done, plain, tee


def test_svg_is_byte_equal_to_a_plain_svg_savefig(drawn):
    done, (plain_svg, _), (tee_svg, _) = drawn
    assert done, "the tee fell back to two savefig calls for a figure it should draw"
    assert tee_svg.read_bytes() == plain_svg.read_bytes()


def test_pdf_is_the_same_page_with_its_text(drawn):
    from pypdf import PdfReader

    done, (_, plain_pdf), (_, tee_pdf) = drawn
    assert done
    plain, tee = PdfReader(plain_pdf), PdfReader(tee_pdf)
    assert len(tee.pages) == len(plain.pages) == 1
    # the page size comes from the same tight box in both: equal to the PDF's 4 decimals [pt]
    assert [float(v) for v in tee.pages[0].mediabox] == [float(v) for v in plain.pages[0].mediabox]
    text, plain_text = tee.pages[0].extract_text(), plain.pages[0].extract_text()
    assert text.split() == plain_text.split()
    for label in ("Wave frequency f [Hz]", "Heave RAO", "Phase [deg]", "Pressure p [Pa]", "Section 5 of 21"):
        if label in plain_text:
            assert label in text
    assert tee.metadata.title == "a test figure" and "/CreationDate" not in tee.metadata
    runs, plain_runs = _text_runs(tee), _text_runs(plain)
    assert [r[0] for r in runs] == [r[0] for r in plain_runs]
    # The tee lays the PDF out with the SVG renderer's text metrics, not the PDF renderer's
    # (module docstring), so centred and right-aligned text (and a legend's handles) may move a
    # little: at most 0.175 pt in the shipped pipeline. Bound: half a pixel at 100 dpi [pt].
    moved = max(max(abs(p[1] - q[1]), abs(p[2] - q[2])) for p, q in zip(runs, plain_runs))
    assert moved <= 0.5 * 72 / 100


def _text_runs(reader) -> list[tuple[str, float, float]]:
    """(text, x, y) of each non-blank text run of the first page: its origin in user space [pt]."""
    runs = []

    def visit(text, cm, tm, _font, _size):
        if text.strip():
            runs.append((text, tm[4] * cm[0] + tm[5] * cm[2] + cm[4], tm[4] * cm[1] + tm[5] * cm[3] + cm[5]))

    reader.pages[0].extract_text(visitor_text=visit)
    return runs


def test_tee_output_is_deterministic(tmp_path):
    outputs = []
    for run in ("a", "b"):
        (tmp_path / run).mkdir()
        fig, savefig = _draw("image+mesh+clip+hatch+raster")
        bbox = _tight_bbox(fig)
        fig.set_layout_engine(None)
        done, svg, pdf = _tee(fig, tmp_path / run, savefig, bbox)
        plt.close(fig)
        assert done
        outputs.append((svg.read_bytes(), pdf.read_bytes()))
    assert outputs[0] == outputs[1]


class _PrivateGCArtist(Artist):
    """An artist reading a graphics context's private attribute, which the tee does not forward."""

    def draw(self, renderer):
        gc = renderer.new_gc()
        gc.set_linewidth(2.0)
        _ = gc._linewidth  # raises AttributeError under the tee, fine with a backend's own gc
        gc.restore()


def _fallback_figure(how):
    fig, _ = _draw("lines+legend+fill+text+log")
    if how == "agg filter":  # start_filter/stop_filter: recorded, no exception
        fig.axes[0].lines[0].set_agg_filter(lambda image, dpi: (image, 0, 0))
    elif how == "mathtext":  # the two renderers' mathtext metrics differ
        fig.axes[0].set_title(r"$\omega_e = \omega - k U$")
    else:  # an exception while drawing
        fig.add_artist(_PrivateGCArtist())
    return fig


@pytest.mark.parametrize("how", ["agg filter", "mathtext", "private gc attribute"])
def test_fallback_writes_both_files_as_two_savefig_calls(how, tmp_path, caplog):
    fig = _fallback_figure(how)
    bbox = _tight_bbox(fig)
    fig.set_layout_engine(None)
    with caplog.at_level(logging.DEBUG, logger="seakeeping.report.dualsave"):
        done, _, _ = _tee(fig, tmp_path, {}, bbox)
    assert not done
    assert any("two savefig calls" in r.getMessage() for r in caplog.records)
    plain_svg, plain_pdf = _plain(fig, tmp_path, {}, bbox)
    plt.close(fig)

    fig = _fallback_figure(how)  # the same figure through save_svg: the files are today's
    with caplog.at_level(logging.DEBUG, logger="seakeeping.report.dualsave"):
        save_svg(fig, tmp_path / "out" / "f.svg", title="a test figure")
    assert (tmp_path / "out" / "f.svg").read_bytes() == plain_svg.read_bytes()
    assert figure_pdf_path(tmp_path / "out" / "f.svg").read_bytes() == plain_pdf.read_bytes()
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["f.pdf", "f.svg"]  # no temporary left


def test_another_matplotlib_version_gets_two_savefig_calls(tmp_path, monkeypatch):
    fig, _ = _draw("lines+legend+fill+text+log")
    bbox = _tight_bbox(fig)
    fig.set_layout_engine(None)
    monkeypatch.setattr(dualsave, "MIRRORED", ())
    done, svg, pdf = _tee(fig, tmp_path, {}, bbox)
    plt.close(fig)
    assert not done and not svg.exists() and not pdf.exists()  # nothing written: the caller writes both


def test_save_svg_uses_the_tee_for_a_report_figure(tmp_path, caplog):
    fig, _ = _draw("lines+legend+fill+text+log")
    with caplog.at_level(logging.DEBUG, logger="seakeeping.report.dualsave"):
        save_svg(fig, tmp_path / "f.svg", title="a test figure")
    assert not any("two savefig calls" in r.getMessage() for r in caplog.records)
    assert (tmp_path / "f.svg").stat().st_size > 0 and (tmp_path / "f.pdf").read_bytes().startswith(b"%PDF")


def test_inline_svg_draws_once_or_as_before(tmp_path):
    """inline_svg (figures the HTML job draws): the tee's PDF for a plain figure, the forked child's
    (two savefig calls) for one the tee cannot draw; each named by its SVG's hash, the SVG as save_svg's."""
    import base64
    import hashlib

    from seakeeping.report import figures

    figures.start_inline_pdfs(tmp_path / "inline")
    uris = [figures.inline_svg(_draw("lines+legend+fill+text+log")[0]),
            figures.inline_svg(_fallback_figure("mathtext"))]
    paths = figures.write_inline_pdfs(tmp_path / "inline")
    save_svg(_draw("lines+legend+fill+text+log")[0], tmp_path / "teed.svg")
    save_svg(_fallback_figure("mathtext"), tmp_path / "plain.svg")
    for uri, path, name in zip(uris, paths, ("teed", "plain")):
        svg = base64.b64decode(uri.split(",", 1)[1])
        assert path.name == hashlib.sha256(svg).hexdigest() + ".pdf"
        assert svg == (tmp_path / f"{name}.svg").read_bytes()
        assert path.read_bytes() == (tmp_path / f"{name}.pdf").read_bytes()


def test_text_metrics_kept_across_figures_only_for_the_same_font_and_size(tmp_path):
    """The tee keeps plain-text metrics across figures: the same string in another size, family or
    weight in a later figure must still be measured as a plain savefig measures it."""
    for k, (size, family, weight) in enumerate([(9.0, "DejaVu Sans", "normal"), (12.0, "DejaVu Sans", "normal"),
                                                (9.0, "DejaVu Serif", "normal"), (9.0, "DejaVu Sans", "bold")]):
        with plt.rc_context(STYLE):
            fig, ax = plt.subplots(figsize=(3, 2))
            ax.set_xlabel("Wave frequency f [Hz]", size=size, family=family, weight=weight)
            ax.legend(handles=ax.plot([0, 1], label="Wave frequency f [Hz]"), loc="upper right",
                      prop={"size": size, "family": family, "weight": weight})
        bbox = _tight_bbox(fig)
        (tmp_path / str(k)).mkdir()
        plain_svg, _ = _plain(fig, tmp_path / str(k), {}, bbox)
        done, tee_svg, _ = _tee(fig, tmp_path / str(k), {}, bbox)
        plt.close(fig)
        assert done and tee_svg.read_bytes() == plain_svg.read_bytes(), (size, family, weight)

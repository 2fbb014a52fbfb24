"""Compare the PDFs of two trees (e.g. a saved baseline results/ and a fresh one) as pictures and as text.

Run by hand (needs poppler's ``pdftoppm`` and ``pdftotext``)::

    .venv/bin/python scripts/compare_pdfs.py /tmp/base/results results [--dpi 100]

For every ``*.pdf`` of the baseline tree: byte-equal, or else both rasterised with
``pdftoppm -r <dpi>`` and compared pixel by pixel (page count, page size in pixels, the largest
difference of a colour channel [0-255] and the number of pixels that differ, also outside the
words' boxes of ``pdftotext -bbox``, grown by 2 px), their ``pdftotext`` words compared, and the
largest shift of a text run's origin [pt] (pypdf's text matrices, runs paired in order). Prints
one line per differing file and a summary with the largest differences; exit status 1 if a page
size, page count, the extracted words or the text runs differ.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np


def _pages(pdf: Path, dpi: int, work: Path) -> list[np.ndarray]:
    """The pages of ``pdf`` as RGB arrays (``pdftoppm -r dpi``, PPM)."""
    prefix = work / pdf.stem
    subprocess.run(["pdftoppm", "-r", str(dpi), str(pdf), str(prefix)], check=True)
    pages = []
    for ppm in sorted(work.glob(f"{pdf.stem}*.ppm")):
        pages.append(_read_ppm(ppm))
        ppm.unlink()
    return pages


def _read_ppm(path: Path) -> np.ndarray:
    data = path.read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval (no comments in poppler's output)
        while data[pos:pos + 1].isspace():
            pos += 1
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or fields[3] != b"255":
        raise ValueError(f"{path}: not an 8-bit binary PPM")
    width, height = int(fields[1]), int(fields[2])
    return np.frombuffer(data[pos + 1:pos + 1 + 3 * width * height], np.uint8).reshape(height, width, 3)


def _words(pdf: Path) -> list[str]:
    return subprocess.run(["pdftotext", "-layout", str(pdf), "-"], check=True, capture_output=True,
                          text=True).stdout.split()


def _word_mask(pdf: Path, shape: tuple[int, ...], dpi: int, grow: int = 2) -> np.ndarray:
    """True on the pixels of the first page inside a word's box (``pdftotext -bbox`` [pt]), grown by ``grow`` px."""
    html = subprocess.run(["pdftotext", "-bbox", "-l", "1", str(pdf), "-"], check=True, capture_output=True,
                          text=True).stdout
    mask = np.zeros(shape[:2], bool)
    for box in re.findall(r'<word xMin="([-\d.]+)" yMin="([-\d.]+)" xMax="([-\d.]+)" yMax="([-\d.]+)"', html):
        x0, y0, x1, y1 = (float(v) * dpi / 72 for v in box)
        mask[max(int(y0) - grow, 0):int(y1) + 1 + grow, max(int(x0) - grow, 0):int(x1) + 1 + grow] = True
    return mask


def _text_runs(pdf: Path) -> list[tuple[str, float, float]]:
    """(text, x, y) of every non-blank text run of every page, its origin in user space [pt]."""
    from pypdf import PdfReader

    runs = []

    def visit(text, cm, tm, _font, _size):
        if text.strip():
            runs.append((text, tm[4] * cm[0] + tm[5] * cm[2] + cm[4], tm[4] * cm[1] + tm[5] * cm[3] + cm[5]))

    for page in PdfReader(pdf).pages:
        page.extract_text(visitor_text=visit)
    return runs


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("baseline", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--dpi", type=int, default=100, help="rasterising resolution [dpi]")
    args = parser.parse_args()
    worst, outside, shift, equal, compared, failed = (0, ""), (0, ""), (0.0, ""), 0, 0, False
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for old in sorted(args.baseline.rglob("*.pdf")):
            rel = old.relative_to(args.baseline)
            new = args.new / rel
            compared += 1
            if not new.exists():
                print(f"MISSING {rel}")
                failed = True
                continue
            if old.read_bytes() == new.read_bytes():
                equal += 1
                continue
            a, b = _pages(old, args.dpi, work), _pages(new, args.dpi, work)
            if len(a) != len(b) or any(p.shape != q.shape for p, q in zip(a, b)):
                print(f"SIZE {rel}: {[p.shape for p in a]} vs {[q.shape for q in b]}")
                failed = True
                continue
            diff = max(int(np.abs(p.astype(int) - q).max()) for p, q in zip(a, b))
            pixels = sum(int(np.any(p != q, axis=2).sum()) for p, q in zip(a, b))
            away = ~(_word_mask(old, a[0].shape, args.dpi) | _word_mask(new, b[0].shape, args.dpi))
            diff_away = int(np.abs(a[0].astype(int) - b[0])[away].max(initial=0))
            words = _words(old) == _words(new)
            runs_old, runs_new = _text_runs(old), _text_runs(new)
            same_runs = [r[0] for r in runs_old] == [r[0] for r in runs_new]
            moved = max((max(abs(p[1] - q[1]), abs(p[2] - q[2])) for p, q in zip(runs_old, runs_new)), default=0.0)
            failed |= not (words and same_runs)
            print(f"{'TEXT ' if not (words and same_runs) else ''}{rel}: largest difference {diff}/255, "
                  f"{pixels} pixels differ; outside the words {diff_away}/255; text moved <= {moved:.4f} pt"
                  f"{'' if words else ', pdftotext words differ'}{'' if same_runs else ', text runs differ'}")
            worst, outside = max(worst, (diff, str(rel))), max(outside, (diff_away, str(rel)))
            shift = max(shift, (moved, str(rel)))
    print(f"{compared} PDFs compared: {equal} byte-equal; largest pixel difference {worst[0]}/255"
          f" at {args.dpi} dpi{f' ({worst[1]})' if worst[1] else ''}; outside the words' boxes"
          f" {outside[0]}/255{f' ({outside[1]})' if outside[1] else ''}; largest text shift {shift[0]:.4f} pt"
          f" = {shift[0] * args.dpi / 72:.4f} px{f' ({shift[1]})' if shift[1] else ''}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

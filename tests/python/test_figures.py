"""The V(alpha1, r) figure of `pmloci sweep --figure` as a reader sees its SVG: the value label is
drawn twice, on the 3-D z axis and on the colour bar of the map, both inside the canvas, and the
z label stands clear of the z tick labels (left of them)."""
import re
import xml.etree.ElementTree as ET

from conftest import data, run_cli_text

SVG = "{http://www.w3.org/2000/svg}"


def texts(svg_path):
    """(x, y, text) of every text element, x and y from the enclosing translate()."""
    out = []
    for g in ET.parse(svg_path).getroot().iter(SVG + "g"):
        m = re.search(r"translate\(([-0-9.]+),([-0-9.]+)\)", g.get("transform", ""))
        t = g.find(SVG + "text")
        if m and t is not None:
            s = "".join(t.itertext()).strip()
            if s:
                out.append((float(m.group(1)), float(m.group(2)), s))
    return out


def test_sweep_figure_labels(tmp_path):
    run_cli_text("sweep", data("mechanisms/optimum_1_constant_orientation_table_3_2.json"),
                 "--alpha1", "20:45:3", "--r", "400:504:3", "--resolution", "13,9",
                 "--out", tmp_path / "s.json", "--figure", tmp_path)
    t = texts(tmp_path / "sweep_v1.svg")
    labels = [x for x in t if x[2] == "v1 [mm^3]"]
    assert len(labels) == 2, t
    (zx, zy, _), (cx, cy, _) = sorted(labels)
    assert 0 < zx < 600 < cx < 1200, labels  # z label in panel (a), colour-bar label in (b)
    # z tick labels of panel (a): numbers left of the 3-D box, at x < 300
    ticks = [x for x in t if x[0] < 300 and re.fullmatch(r"[-0-9.]+(x10[0-9]+)?|[-0-9.e+]+", x[2])]
    assert ticks, t
    # tick labels are right-aligned at x; at 11 pt a character is >= 6 px wide; the rotated z label
    # is ~14 px thick around its centre zx
    left_of_ticks = min(x - 6 * len(s) for x, _, s in ticks)
    assert zx + 7 < left_of_ticks, (labels, ticks)

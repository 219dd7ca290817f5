"""The report pages (weingarten.pages: Markdown to HTML with MathML), the pictures' units and scale
(weingarten.plot, weingarten.quantities), the plots' ticks (weingarten.figures) and the residual progress bar
(weingarten.progress).  The rendered pages are checked in headless Chromium in tests/test_report.py."""
import io
import re

import numpy as np
import pytest

from weingarten import pages


def test_slugs_are_githubs():
    # GitHub's anchors (lower case, punctuation dropped, spaces to '-'), so the contents links work there too
    assert pages.slug("1. Claims") == "1-claims"
    assert pages.slug("catenoid (Figure 14)") == "catenoid-figure-14"
    assert pages.slug("Appendix D: 2TH + 2SK + p = 0") == "appendix-d-2th--2sk--p--0"


def test_long_formulas_split_at_top_level_relations_only():
    tex = r"a_{11}-a_{22} = \mp \frac{2 L S}{- 2 S p + T^{2}}\quad(\text{the factor 2 = lost}) = \left(x = y\right)"
    parts = pages.split_formula(tex)
    assert "".join(parts) == tex and len(parts) == 4, parts
    assert parts[1].startswith("= \\mp") and parts[1].endswith("\\quad") and parts[3] == r"= \left(x = y\right)"
    for p in parts:                                        # each piece is balanced
        assert p.count("{") == p.count("}") and p.count(r"\left") == p.count(r"\right"), p
    assert pages.split_formula("a = b") == ["a = b"]       # short formulas stay whole


def test_every_claim_formula_becomes_mathml():
    """latex2mathml converts every statement, printed and corrected form of the registry (none falls back to
    LaTeX source), and long \\text groups come out as plain text that can wrap."""
    from derivations.runner import load_all
    n = 0
    for c in load_all().values():
        for tex in (c.statement, getattr(c, "printed", None), getattr(c, "corrected", None)):
            if tex:
                out = pages.mathml(tex)
                assert "tex-failed" not in out and out.count("<math") >= 1, (c.id, tex)
                n += 1
    assert n > 200
    out = pages.mathml(r"x = 1\quad(\text{a long explanation that has to wrap in its cell})")
    assert "<span class='mtext'>a long explanation that has to wrap in its cell</span>" in out


def test_markdown_renders_tables_math_contents_and_folds():
    md = "\n".join(["# Title", "", pages.CONTENTS, "", "## 1. First", "", "### scene a", "",
                    "| x | formula |", "|---|---|", "| 1 | $a \\| b$ |", ""]
                   + pages.details("scene a: 2 checks pass", ["| c | d |", "|---|---|", "| 3 | 4 |"])
                   + ["## 2. Second", "", "text $x^2$", "", "---", "*Environment:* here"])
    page = pages.html_page(md, "t")
    assert page.count("<table>") == 2 and page.count("class='table-wrap'") == 2
    assert '<a href="#1-first">1. First</a>' in page and '<a href="#scene-a">scene a</a>' in page
    assert 'id="1-first"' in page and 'id="scene-a"' in page and 'id="2-second"' in page
    assert "<details><summary>scene a: 2 checks pass</summary>" in page
    assert page.count("<math") == 2 and "$" not in re.sub(r"<[^>]+>", "", page)
    assert "data-tex='a | b'" in page and "&#x0007C;</mo>" in page      # the table's escaped pipe is LaTeX's |
    assert "<footer id='environment'>" in page and "<em>Environment:</em>" in page


def test_every_scene_field_has_a_unit():
    """The fields the scenes and the standard output produce are all described, with a unit (scenes.run refuses
    an undescribed one, so every scene test holds its fields to the table)."""
    from weingarten.quantities import FIELDS, label
    for name in ("residual", "H", "K", "sigma_I", "sigma_II", "M", "P"):
        assert name in FIELDS
    assert label("sigma_II") == r"minor principal stress $\sigma_{II}$ (N/m)"
    assert all(unit for _, unit in FIELDS.values())
    with pytest.raises(KeyError):
        label("sigma_III")


def test_picture_has_scale_units_and_an_exaggerated_view_when_shallow(tmp_path):
    pytest.importorskip("matplotlib", reason="matplotlib is optional (the plots and test extras): pictures need it")
    from weingarten import plot
    n = 9
    u, v = np.meshgrid(np.linspace(0, 2, n), np.linspace(0, 2, n), indexing="ij")
    X = np.c_[u.ravel(), v.ravel(), 0.02 * (u * (2 - u) * v * (2 - v)).ravel()]    # 2 m square, 2 cm rise
    k = np.arange(n * n).reshape(n, n)
    tri = np.r_[np.c_[k[:-1, :-1].ravel(), k[1:, :-1].ravel(), k[1:, 1:].ravel()],
                np.c_[k[:-1, :-1].ravel(), k[1:, 1:].ravel(), k[:-1, 1:].ravel()]]
    assert plot.exaggeration(X) == 20.0                     # 2 / (3 x 0.02) = 33 -> the round 20
    assert plot.exaggeration(X * [1, 1, 50]) == 1.0          # 1 m rise over 2 m: true scale is enough
    nodes_field = X[:, 2]
    faces = plot._face_values(nodes_field, len(X), tri)
    assert np.allclose(faces, X[tri, 2].mean(axis=1))
    import matplotlib.pyplot as plt
    [png] = plot.picture(tmp_path / "p.png", X, triangles=tri, field=nodes_field, field_name="height z (m)",
                         lines=[[X[k[:, 4]]], [X[k[4, :]]]], line_labels=("I", "II"), title="t")
    assert png.stat().st_size > 10000
    bad = X.copy()
    bad[7, 1] = np.nan
    with pytest.raises(ValueError, match="node 7"):
        plot.picture(tmp_path / "q.png", bad, triangles=tri)
    plt.close("all")


def _overlaps(fig, axis):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    canvas = FigureCanvasAgg(fig)           # the closed figure gets a canvas again, to measure its labels
    canvas.draw()
    r = canvas.get_renderer()
    boxes = [t.get_window_extent(r) for t in axis.get_ticklabels(which="both") if t.get_visible() and t.get_text()]
    return sum(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:]), len(boxes)


def test_work_precision_ticks_do_not_overlap_and_lines_follow_the_tolerance(tmp_path):
    """A narrow error range (7.32e-4 .. 7.49e-4, the quick report's) over times 2.1-2.9 ms (where matplotlib's own
    log labels overlap: 8 pairs) and a wide one: tick labels never overlap and
    at least two are shown; a line joins its points in tolerance order, each with a bar to its slowest repeat;
    the title counts failures only when there are some."""
    pytest.importorskip("matplotlib", reason="matplotlib is optional (the plots and test extras): plots need it")
    import matplotlib.pyplot as plt
    from weingarten import figures
    pts = [{"scene": "s", "solver": "dr", "nodes": 10, "ok": True, "tol": tol, "seconds": t,
            "repeat_seconds": [t, 1.1 * t], "iteration_error": e}
           for tol, t, e in ((1e-4, 0.0023, 7.49e-4), (1e-7, 0.0021, 7.40e-4), (1e-10, 0.0026, 7.32e-4))]
    seen = {}
    orig = plt.Figure.savefig

    def grab(fig, *a, **k):
        seen["fig"] = fig
        return orig(fig, *a, **k)
    plt.Figure.savefig = grab
    try:
        figures.work_precision(pts, "s", tmp_path / "a.png")
        fig = seen["fig"]
        ax = fig.axes[0]
        for axis in (ax.xaxis, ax.yaxis):
            n_over, n_labels = _overlaps(fig, axis)
            assert n_over == 0 and n_labels >= 2, (n_over, n_labels)
        line = [l for l in ax.get_lines() if len(l.get_xdata()) == 3][0]
        assert list(line.get_xdata()) == [0.0023, 0.0021, 0.0026]          # tolerance order, not time order
        assert "failed" not in ax.get_title()
        wide = pts + [{"scene": "s", "solver": "dr", "nodes": 10, "ok": False, "tol": 1e-12, "seconds": 5.0,
                       "iteration_error": None}]
        wide[0] = dict(wide[0], iteration_error=3e-2)
        figures.work_precision(wide, "s", tmp_path / "b.png")
        fig = seen["fig"]
        assert "1 failed run (x)" in fig.axes[0].get_title()
        assert _overlaps(fig, fig.axes[0].yaxis)[0] == 0
    finally:
        plt.Figure.savefig = orig
        plt.close("all")


def test_cost_growth_puts_memory_on_its_own_axis(tmp_path):
    pytest.importorskip("matplotlib", reason="matplotlib is optional (the plots and test extras): plots need it")
    import matplotlib.pyplot as plt
    from weingarten import figures
    rows = [{"nodes": n, "seconds": 1e-6 * n, "direct_seconds": 2e-6 * n, "relax_traced_peak_mb": 1e-3 * n}
            for n in (100, 1000, 10000)]
    _, fits = figures.cost_growth(rows, tmp_path / "c.png")
    assert abs(fits["seconds"] - 1) < 1e-9 and abs(fits["memory"] - 1) < 1e-9
    quick = [{k: v for k, v in r.items() if k != "relax_traced_peak_mb"} for r in rows]
    _, fits = figures.cost_growth(quick, tmp_path / "d.png")
    assert "memory" not in fits
    plt.close("all")


def test_residual_progress_runs_from_the_start_to_tol():
    from weingarten.progress import ResidualBar
    out = io.StringIO()
    bar = ResidualBar(1e-3, 1e-10, file=out)
    assert bar.fraction(1e-3) == 0.0 and bar.fraction(1e-10) == 1.0 and bar.fraction(1e-2) == 0.0
    assert abs(bar.fraction(10 ** -6.5) - 0.5) < 1e-12 and bar.fraction(0.0) == 1.0
    bar.update(100, 1e-5)
    bar.update(300, 1e-7)
    text = bar.text(300, 1e-7)
    assert text.startswith("residual 1.0e-07 -> 1e-10, iteration 300") and "it/s" in text and "s left" in text
    assert bar.bar.n == round(1000 * 4 / 7)
    bar.close()

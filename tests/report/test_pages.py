"""The report pages (weingarten.report.pages: Markdown to HTML with MathML), the pictures' units and
scale (weingarten.io.plot, weingarten.fields), the plots' ticks (weingarten.report.figures) and the
residual progress bar (weingarten.progress).  The rendered pages are checked in headless Chromium in
tests/report/test_report.py."""

import io
import re

import numpy as np
import pytest

from weingarten.report import pages


@pytest.fixture
def saved(monkeypatch):
    """The figures written through Figure.savefig, in order (to read their labels after the
    call)."""
    pytest.importorskip(
        "matplotlib", reason="matplotlib is optional (the plots and test extras): plots need it"
    )
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figs, orig = [], plt.Figure.savefig

    def grab(fig, *a, **k):
        figs.append(fig)
        return orig(fig, *a, **k)

    monkeypatch.setattr(plt.Figure, "savefig", grab)
    yield figs
    plt.close("all")


def test_slugs_are_githubs():
    # GitHub's anchors (lower case, punctuation dropped, spaces to '-'), so the contents links work
    # there too
    assert pages.slug("1. Claims") == "1-claims"
    assert pages.slug("catenoid (Figure 14)") == "catenoid-figure-14"
    assert pages.slug("Appendix D: 2TH + 2SK + p = 0") == "appendix-d-2th--2sk--p--0"


def test_long_formulas_split_at_top_level_relations_only():
    tex = (
        r"a_{11}-a_{22} = \mp \frac{2 L S}{- 2 S p + T^{2}}\quad(\text{the factor 2 = lost}) = "
        r"\left(x = y\right)"
    )
    parts = pages.split_formula(tex)
    assert "".join(parts) == tex and len(parts) == 4, parts
    assert (
        parts[1].startswith("= \\mp")
        and parts[1].endswith("\\quad")
        and parts[3] == r"= \left(x = y\right)"
    )
    for p in parts:  # each piece is balanced
        assert p.count("{") == p.count("}") and p.count(r"\left") == p.count(r"\right"), p
    assert pages.split_formula("a = b") == ["a = b"]  # short formulas stay whole


def test_every_claim_formula_becomes_mathml():
    """latex2mathml converts every statement, printed and corrected form of the registry (none falls
    back to LaTeX source), and long \\text groups come out as plain text that can wrap."""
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
    md = "\n".join(
        [
            "# Title",
            "",
            pages.CONTENTS,
            "",
            "## 1. First",
            "",
            "### scene a",
            "",
            "| x | formula |",
            "|---|---|",
            "| 1 | $a \\| b$ |",
            "",
        ]
        + pages.details("scene a: 2 checks pass", ["| c | d |", "|---|---|", "| 3 | 4 |"])
        + ["## 2. Second", "", "text $x^2$", "", "---", "*Environment:* here"]
    )
    page = pages.html_page(md, "t")
    assert page.count("<table>") == 2 and page.count("class='table-wrap'") == 2
    assert '<a href="#1-first">1. First</a>' in page and '<a href="#scene-a">scene a</a>' in page
    assert 'id="1-first"' in page and 'id="scene-a"' in page and 'id="2-second"' in page
    assert "<details><summary>scene a: 2 checks pass</summary>" in page
    assert page.count("<math") == 2 and "$" not in re.sub(r"<[^>]+>", "", page)
    assert (
        "data-tex='a | b'" in page and "&#x0007C;</mo>" in page
    )  # the table's escaped pipe is LaTeX's |
    assert "<footer id='environment'>" in page and "<em>Environment:</em>" in page


def test_a_scene_field_without_a_unit_is_refused(monkeypatch):
    """scenes.run refuses a field that weingarten.fields does not describe (so every scene test
    holds its fields to the table: a picture's colour bar and a .vtu need what the field is and its
    unit)."""
    from weingarten import scenes
    from weingarten.fields import FIELDS, label

    for name in (
        "residual",
        "H",
        "K",
        "sigma_I",
        "sigma_II",
        "M",
        "P",
    ):  # the standard output fields
        assert name in FIELDS
    assert label("sigma_II") == r"minor principal stress $\sigma_{II}$ (N/m)"
    assert label("patch_dP").endswith("(dimensionless)")
    with pytest.raises(KeyError):
        label("sigma_III")
    sc = scenes.get("cable-net")
    check = sc.check

    def bogus(setup, result, p):
        checks, fields = check(setup, result, p)
        fields["node"]["sag_ratio"] = fields["node"]["z"]
        return checks, fields

    monkeypatch.setattr(sc, "check", bogus)
    with pytest.raises(ValueError, match="sag_ratio not described"):
        scenes.run("cable-net", n=7)


def _shallow_square(n=9, rise=0.02):
    u, v = np.meshgrid(np.linspace(0, 2, n), np.linspace(0, 2, n), indexing="ij")
    X = np.c_[u.ravel(), v.ravel(), rise * (u * (2 - u) * v * (2 - v)).ravel()]
    k = np.arange(n * n).reshape(n, n)
    tri = np.r_[
        np.c_[k[:-1, :-1].ravel(), k[1:, :-1].ravel(), k[1:, 1:].ravel()],
        np.c_[k[:-1, :-1].ravel(), k[1:, 1:].ravel(), k[:-1, 1:].ravel()],
    ]
    return X, tri, k


def test_picture_has_scale_units_and_an_exaggerated_view_when_shallow(tmp_path, saved):
    """A 2 m square with a 2 cm rise: axes in metres on every panel, the colour bar labelled with
    the given quantity and unit, a third panel with its vertical exaggeration in the title (20: 2 /
    (3 x 0.02) = 33 rounded down to 1-2-5), the two line families in different colours and dashes; a
    non-finite node is refused."""
    from weingarten.io import plot

    X, tri, k = _shallow_square()
    assert plot.exaggeration(X) == 20.0
    assert (
        plot.exaggeration(_shallow_square(rise=1.0)[0]) == 1.0
    )  # 1 m rise over 2 m: true scale is enough
    faces = plot.per_face(X[:, 2], len(X), tri)
    assert np.allclose(faces, X[tri, 2].mean(axis=1))
    [png] = plot.picture(
        tmp_path / "p.png",
        X,
        triangles=tri,
        field=X[:, 2],
        field_name="height z (m)",
        lines=[[X[k[:, 4]]], [X[k[4, :]]]],
        line_labels=("I", "II"),
        title="t",
    )
    assert png.stat().st_size > 10000
    fig = saved[-1]
    axes = [a for a in fig.axes if a.get_xlabel()]
    assert len(axes) == 3 and all(
        a.get_xlabel() == "x (m)" and a.get_ylabel() == "y (m)" for a in axes
    )
    # the true-scale box is too shallow for heights: the exaggerated view carries them (true values
    # on its ticks)
    assert [a.get_zlabel() for a in axes if hasattr(a, "get_zlabel")] == ["", "z (m, x 20)"]
    assert len(axes[0].get_zticks()) == 0
    assert [float(t.get_text()) for t in axes[2].get_zticklabels()] == pytest.approx(
        list(axes[2].get_zticks() / 20), rel=1e-2, abs=1e-9
    )
    assert "vertical scale exaggerated x 20" in [a.get_title() for a in axes]
    cbar = [a for a in fig.axes if a.get_ylabel() == "height z (m)"]
    assert len(cbar) == 1
    plan = axes[1]
    fam = [l for l in plan.get_lines() if len(l.get_xdata()) == 9]
    assert (
        len(fam) == 2
        and fam[0].get_color() != fam[1].get_color()
        and fam[0].get_linestyle() != fam[1].get_linestyle()
    )
    steep = plot.picture(tmp_path / "s.png", _shallow_square(rise=1.0)[0], triangles=tri)
    assert steep and len([a for a in saved[-1].axes if a.get_xlabel()]) == 2  # no exaggerated panel
    bad = X.copy()
    bad[7, 1] = np.nan
    with pytest.raises(ValueError, match="node 7"):
        plot.picture(tmp_path / "q.png", bad, triangles=tri)


def _overlaps(fig, axis):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)  # the closed figure gets a canvas again, to measure its labels
    canvas.draw()
    r = canvas.get_renderer()
    boxes = [
        t.get_window_extent(r)
        for t in axis.get_ticklabels(which="both")
        if t.get_visible() and t.get_text()
    ]
    return sum(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1 :]), len(boxes)


def _labels(fig, axis):
    return [
        t.get_text() for t in axis.get_ticklabels(which="both") if t.get_visible() and t.get_text()
    ]


def test_log_ticks_are_distinct_and_few():
    from weingarten.report.figures import log_ticks

    for lo, hi in (
        (7.32e-4, 7.49e-4),
        (2.1e-3, 2.9e-3),
        (1e-17, 1.0),
        (1.9e-3, 4.5e-3),
        (0.25, 0.33),
        (0.5, 30),
    ):
        t, labels = log_ticks(lo, hi)
        assert 2 <= len(t) <= 8 and len(set(labels)) == len(labels), (lo, hi, labels)
        assert all(lo <= v <= hi for v in t) and all(
            float(x) == pytest.approx(v, rel=0.02) for x, v in zip(labels, t)
        )
    assert log_ticks(1e-12, 1e-2)[1] == ["1e-12", "1e-10", "1e-8", "1e-6", "1e-4", "0.01"]


def test_work_precision_ticks_do_not_overlap_and_lines_follow_the_tolerance(tmp_path, saved):
    """A narrow error range (7.32e-4 .. 7.49e-4, the quick report's) over times 2.1-2.9 ms (where
    matplotlib's own log labels overlap: 8 pairs) and a wide one: tick labels never overlap, are
    distinct and at least two; a line joins its points in tolerance order, each with a bar from its
    fastest to its slowest repeat; the title counts failures only when there are some."""
    from weingarten.report import figures

    pts = [
        {
            "scene": "s",
            "solver": "dr",
            "nodes": 10,
            "ok": True,
            "tol": tol,
            "seconds": t,
            "repeat_seconds": [t, 1.1 * t],
            "iteration_error": e,
        }
        for tol, t, e in (
            (1e-4, 0.0023, 7.49e-4),
            (1e-7, 0.0021, 7.40e-4),
            (1e-10, 0.0026, 7.32e-4),
        )
    ]
    figures.work_precision(pts, "s", tmp_path / "a.png")
    fig = saved[-1]
    ax = fig.axes[0]
    for axis in (ax.xaxis, ax.yaxis):
        n_over, n_labels = _overlaps(fig, axis)
        assert n_over == 0 and n_labels >= 2, (n_over, n_labels)
        assert len(set(_labels(fig, axis))) == len(_labels(fig, axis)), _labels(fig, axis)
    line = [l for l in ax.get_lines() if len(l.get_xdata()) == 3][0]
    assert list(line.get_xdata()) == [0.0023, 0.0021, 0.0026]  # tolerance order, not time order
    bars = [c for c in ax.collections if len(c.get_segments()) == 3][0].get_segments()
    assert [tuple(np.round(sg[:, 0], 8)) for sg in bars] == [
        (0.0023, 0.00253),
        (0.0021, 0.00231),
        (0.0026, 0.00286),
    ]
    assert "failed" not in ax.get_title()
    wide = pts + [
        {
            "scene": "s",
            "solver": "dr",
            "nodes": 10,
            "ok": False,
            "tol": 1e-12,
            "seconds": 5.0,
            "iteration_error": None,
        }
    ]
    wide[0] = dict(wide[0], iteration_error=3e-2)
    figures.work_precision(wide, "s", tmp_path / "b.png")
    fig = saved[-1]
    assert "1 failed run (x)" in fig.axes[0].get_title()
    assert _overlaps(fig, fig.axes[0].yaxis)[0] == 0


def test_cost_growth_puts_memory_on_its_own_axis(tmp_path, saved):
    from weingarten.report import figures

    rows = [
        {
            "nodes": n,
            "seconds": 1e-6 * n,
            "direct_seconds": 2e-6 * n,
            "relax_traced_peak_mb": 1e-3 * n,
        }
        for n in (100, 1000, 10000)
    ]
    _, fits = figures.cost_growth(rows, tmp_path / "c.png")
    assert abs(fits["seconds"] - 1) < 1e-9 and abs(fits["memory"] - 1) < 1e-9
    assert [a.get_ylabel() for a in saved[-1].axes] == ["wall time (s)", "memory (MB)"]
    quick = [{k: v for k, v in r.items() if k != "relax_traced_peak_mb"} for r in rows]
    _, fits = figures.cost_growth(quick, tmp_path / "d.png")
    assert "memory" not in fits and [a.get_ylabel() for a in saved[-1].axes] == ["wall time (s)"]


def test_residual_progress_runs_from_the_start_to_tol():
    from weingarten.progress import ResidualBar

    out = io.StringIO()
    bar = ResidualBar(1e-3, 1e-10, file=out)
    assert bar.fraction(1e-3) == 0.0 and bar.fraction(1e-10) == 1.0 and bar.fraction(1e-2) == 0.0
    assert abs(bar.fraction(10**-6.5) - 0.5) < 1e-12 and bar.fraction(0.0) == 1.0
    bar.update(100, 1e-5)
    bar.update(300, 1e-7)
    text = bar.text(300, 1e-7)
    assert (
        text.startswith("residual 1.0e-07 -> 1e-10, iteration 300")
        and "it/s" in text
        and "s left" in text
    )
    assert bar.bar.n == round(1000 * 4 / 7)
    bar.update(400, float("inf"))  # a diverging run: the bar empties, nothing raises
    bar.update(500, float("nan"))
    assert bar.bar.n == 0 and bar.fraction(float("inf")) == 0.0
    bar.close()
    ResidualBar(float("nan"), 1e-10, file=out).update(1, 1e-5)

"""`weingarten report --quick`: every section, every figure, every scene's checks, the environment
footer; failed runs recorded, not dropped; the sweeps through a given executor."""

import json
import re
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from weingarten.report import assemble as report
from weingarten.report import sweeps

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.xdist_group(
    "report"
)  # one worker builds the report once for every test here


def _main_jobs_report():
    """The quick report the README's main job wrote into reports/quick/, when it was built from this
    very revision with no uncommitted change (CI: the clean clone): the tests read that artefact
    instead of building the same report a second time (about 2.5 minutes of CI).  None otherwise."""
    from weingarten.report.environment import git_revision

    q = ROOT / "reports" / "quick"
    try:
        data = json.loads((q / "report-data.json").read_text())
    except (OSError, ValueError):
        return None
    rev = git_revision()
    same = (
        data.get("mode") == "quick"
        and "dirty" not in rev
        and rev != "unknown"
        and data.get("environment", {}).get("git_revision") == rev
    )
    if not same or not all(
        (q / f).exists() for f in ("index.md", "index.html", "verification.json")
    ):
        return None
    return q, data


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    reuse = _main_jobs_report()
    if reuse is not None:  # a copy: the probes and the verification page are written beside it
        shutil.copytree(reuse[0], out, dirs_exist_ok=True)
        return out, reuse[1]
    for ver in (
        ROOT / "reports" / "quick" / "verification.json",
        ROOT / "reports" / "verification.json",
    ):
        if ver.exists():  # written by the main job (`weingarten verify --report --outdir ...`)
            shutil.copy(ver, out / "verification.json")
            break
    data = report.build(out, quick=True, progress=False)
    return out, data


def test_report_has_every_section_and_figure(built):
    out, data = built
    md = (out / "index.md").read_text()
    for h in (
        "## 1. Claims",
        "## 2. Scenes",
        "## 3. Error against run time",
        "## 4. Convergence under refinement",
        "## 5. Numerical stability on stiff and extreme cases",
        "## 6. Cost growth",
        "*Environment:*",
    ):
        assert h in md, h
    for img in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md):
        assert (out / img).stat().st_size > 1000, img
    html = (out / "index.html").read_text()
    assert html.count("<img") == md.count("![") and "id='environment'" in html
    d = json.loads((out / "report-data.json").read_text())
    assert d["mode"] == "quick" and d["claims"]["mismatches"] == []


def test_report_opens_with_its_conclusions_counted_from_its_own_data(built):
    out, data = built
    md = (out / "index.md").read_text()
    head = md.split("## 1. Claims")[0]
    assert "## At a glance" in head
    c = data["claims"]
    assert f"**Claims**: {c['claims']} checked, {c['by_verdict'].get('holds', 0)} hold" in head
    certs = [r["certificate"] for r in data["scenes"] if r.get("certificate")]
    proved = sum(1 for x in certs if x.get("proved"))
    assert f"proved on {proved} of {len(certs)} relaxed scenes" in head
    dirty = data["environment"]["git_revision"].endswith("+dirty")
    assert ("uncommitted changes" in head) == dirty


def test_error_against_run_time_opens_with_its_conclusion(built):
    out, _ = built
    sec = (out / "index.md").read_text().split("## 3. Error against run time")[1].split("\n## ")[0]
    assert "**Conclusion**: over" in sec and "bound holds on every one" in sec
    assert sec.count("Reference: ") >= 3


def test_report_scenes_pass_and_orders_match_theory(built):
    _, data = built
    assert all(r["ok"] for r in data["scenes"]), [r["scene"] for r in data["scenes"] if not r["ok"]]
    for st in data["refinement"]:
        if st["theory"]:
            # two levels in quick mode: observed 1.84-2.29 (soap-weight's sag is slightly
            # superconvergent at coarse rings: 2.2 over three levels), so 0.35 about the theoretical
            # 2
            assert abs(st["observed"] - st["theory"]) < 0.35, (st["scene"], st["observed"])


def test_failed_runs_are_recorded_not_dropped(built):
    _, data = built
    beyond = [r for r in data["stability"] if r["case"] == "compression-beyond-limit"]
    assert len(beyond) == 1 and not beyond[0]["ok"] and "diverged" in beyond[0]["reason"]
    bad = sweeps.refinement_point("catenoid", 2)  # too coarse: a recorded failure
    assert not bad["ok"] and "n_around" in bad["reason"]


def test_sweeps_run_through_any_executor():
    tasks = [
        (sweeps.stability_point, {"case": "scale-1e-6"}),
        (sweeps.stability_point, {"case": "scale-1e6"}),
    ]
    with ThreadPoolExecutor(2) as ex:
        recs = sweeps.run_tasks(tasks, executor=ex, progress=False)
    assert [r["case"] for r in recs] == ["scale-1e-6", "scale-1e6"] and all(r["ok"] for r in recs)
    assert all(r["error"] < 1e-9 for r in recs)


# Appended to a copy of a page (the pages ship no script): measures the page as Chromium laid it out
# at 1280 px, first as shipped (details folded), then with every <details> opened, and writes the
# figures to a body attribute that --dump-dom prints.
PROBE = r"""<script>window.addEventListener('load', function () {
  var root = document.documentElement, d = {};
  d.width = window.innerWidth; d.folded_height = root.scrollHeight;
  [].forEach.call(document.querySelectorAll('details'), function (e) { e.open = true; });
  d.height = root.scrollHeight; d.scroll_width = root.scrollWidth;
  var text = document.body.innerText;
  d.tex_visible = (text.match(/\$[^$\n]*\\[a-zA-Z]+[^$\n]*\$/g) || []).slice(0, 5);
  d.dollars = (text.match(/\$/g) || []).length;
  d.formulas = document.querySelectorAll('.formula').length;
  d.formulas_without_math = [].filter.call(document.querySelectorAll('.formula'),
      function (f) { return !f.querySelector('math'); }).length;
  d.tex_failed = document.querySelectorAll('.tex-failed').length;
  d.math = document.querySelectorAll('math').length;
  d.math_unrendered = [].filter.call(document.querySelectorAll('math'),
      function (m) { var r = m.getBoundingClientRect();
                     return !(r.width > 0 && r.height > 0); }).length;
  var links = [].slice.call(document.querySelectorAll('nav.contents a'));
  d.contents_links = links.length;
  d.contents_broken = links.filter(function (a) {
      return !document.getElementById(decodeURIComponent(a.getAttribute('href').slice(1))); })
      .map(function (a) { return a.getAttribute('href'); });
  d.tables_scrolling = [].filter.call(document.querySelectorAll('.table-wrap'),
      function (w) { return w.scrollWidth > w.clientWidth + 1; }).length;
  d.errata_scrolling = [].filter.call(document.querySelectorAll('.table-wrap'), function (w) {
      return /printed/.test(w.querySelector('tr').innerText)
          && w.scrollWidth > w.clientWidth + 1; }).length;
  d.out_of_page = [].filter.call(document.querySelectorAll('body *'), function (e) {
      var r = e.getBoundingClientRect(); return r.width > 0 && r.right > window.innerWidth + 1
          && !e.closest('.table-wrap'); }).length;
  var im = [].slice.call(document.images);
  d.images = im.length;
  d.images_loaded = im.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  d.headings = [].map.call(document.querySelectorAll('h2'), function (h) { return h.textContent; });
  document.body.setAttribute('data-probe', JSON.stringify(d));
});</script>"""


def _render(page: Path) -> dict:
    """The probe's figures for page, rendered by headless Chromium at 1280 px (skips without
    Chromium)."""
    import html
    import subprocess

    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        # The browser is a system package, not a Python dependency: .ci/run apt-installs Debian's
        # chromium, so CI runs this test; a developer machine without it (or without apt) cannot
        # render the page at all.
        pytest.skip(
            "no chromium on this machine (.ci/run installs Debian's chromium when apt-get can)"
        )
    probe = page.with_name(
        "_probe_" + page.name
    )  # beside the page: its relative figure paths still load
    probe.write_text(page.read_text().replace("</body>", PROBE + "</body>"))
    p = subprocess.run(
        [
            exe,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--allow-file-access-from-files",
            "--hide-scrollbars",
            "--window-size=1280,1000",
            "--virtual-time-budget=10000",
            "--dump-dom",
            probe.resolve().as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=180,
    )
    m = re.search(r'data-probe="([^"]*)"', p.stdout)
    assert m, p.stderr[-800:]
    return json.loads(html.unescape(m.group(1)))


def _formulas(results, fields) -> int:
    return sum(bool(r.get(f)) for r in results for f in fields)


@pytest.fixture(scope="module")
def rendered(built):
    from weingarten.report import verification

    out, _ = built
    results = json.loads((out / "verification.json").read_text())
    verification.write_report(results, out)  # the page the report links to
    return out, results, {name: _render(out / f"{name}.html") for name in ("index", "verification")}


def test_pages_render_mathematics_in_headless_chromium(rendered):
    """Both pages at 1280 px: every formula of the data (the claims' statements, printed and
    corrected forms; the report shows the errata's) is a MathML element the browser laid out, no
    LaTeX source is visible in the page's text (every <details> opened), and latex2mathml failed on
    none."""
    _, results, pages = rendered
    expect = {
        "verification": _formulas(results, ("statement", "printed", "corrected")),
        "index": _formulas(
            [r for r in results if r["verdict"] == "erratum"], ("printed", "corrected")
        ),
    }
    for name, d in pages.items():
        assert d["width"] == 1280, (name, d["width"])
        assert d["formulas"] == expect[name] and expect[name] > 20, (
            name,
            d["formulas"],
            expect[name],
        )
        assert d["formulas_without_math"] == 0 and d["tex_failed"] == 0, (name, d)
        assert d["math"] >= d["formulas"] and d["math_unrendered"] == 0, (
            name,
            d["math"],
            d["math_unrendered"],
        )
        assert d["tex_visible"] == [] and d["dollars"] == 0, (name, d["tex_visible"], d["dollars"])


def test_pages_have_contents_anchors_and_fit_1280_px(rendered, built):
    """A table of contents whose every link lands on an element of the page (sections, every scene,
    every errata kind); nothing wider than the window, and every table wraps inside its box (none
    scrolls); the report's claim links land on the verification page's rows and the pages link to
    each other; every figure loaded; folding the long tables takes a fifth or more off the report's
    height."""
    out, results, pages = rendered
    _, data = built
    for name, d in pages.items():
        assert d["contents_links"] >= len(d["headings"]) and d["contents_broken"] == [], (name, d)
        assert d["scroll_width"] <= 1280 and d["out_of_page"] == 0, (
            name,
            d["scroll_width"],
            d["out_of_page"],
        )
        assert d["errata_scrolling"] == 0 and d["tables_scrolling"] == 0, (
            name,
            d["tables_scrolling"],
        )
    idx = pages["index"]
    assert idx["contents_links"] >= len(data["scenes"]) + 7
    assert idx["images"] > 10 and idx["images_loaded"] == idx["images"], (
        idx["images_loaded"],
        idx["images"],
    )
    # folded: 19,900 px of 26,800 at 1280 px (the scene pictures, kept open, are most of the rest)
    assert idx["folded_height"] < 0.8 * idx["height"], (idx["folded_height"], idx["height"])
    for h in (
        "1. Claims",
        "2. Scenes",
        "3. Error against run time",
        "4. Convergence under refinement",
        "5. Numerical stability on stiff and extreme cases",
        "6. Cost growth",
        "7. Inverse design",
    ):
        assert any(x.startswith(h) for x in idx["headings"]), h
    ver = pages["verification"]  # the claims by section, folded: a link to a claim opens its block
    assert ver["folded_height"] < 0.5 * ver["height"], (ver["folded_height"], ver["height"])
    report_html, ver_html = (
        (out / "index.html").read_text(),
        (out / "verification.html").read_text(),
    )
    targets = set(re.findall(r'href="verification\.html#(claim-[^"]+)"', report_html))
    ids = set(re.findall(r'id="(claim-[^"]+)"', ver_html))
    errata = {f"claim-{r['id']}" for r in results if r["verdict"] == "erratum"}
    assert errata <= targets <= ids, (
        errata - targets,
        targets - ids,
    )  # every erratum links to its claim
    assert len(ids) == len(results) and 'href="index.html"' in ver_html


def test_sweeps_run_on_a_dask_local_cluster():
    """The --scheduler path: a dask.distributed client's executor runs the same tasks (a
    LocalCluster here)."""
    # distributed is in the `test` extra, so the README's install (and CI) always has it; the skip
    # only spares a bare environment that installed the package without its test extra.
    distributed = pytest.importorskip(
        "distributed", reason="dask.distributed is not installed (the test extra has it)"
    )
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        recs = sweeps.run_tasks(
            [
                (sweeps.stability_point, {"case": "scale-1e6"}),
                (sweeps.stability_point, {"case": "q-contrast-1e0"}),
            ],
            executor=client.get_executor(),
            progress=False,
        )
    assert [r["case"] for r in recs] == ["scale-1e6", "q-contrast-1e0"] and all(
        r["ok"] for r in recs
    ), recs


def test_a_size_study_spreads_over_a_dask_local_cluster():
    """The refinement study of large nets (sweeps.size_study) on a LocalCluster of 2 worker
    processes: each level is built and solved in the worker that runs it (records only come back),
    the levels land on both workers, and every level meets the exact discrete solution x^2 - y^2 of
    the saddle grid (multilevel: to 1e-8 m)."""
    distributed = pytest.importorskip(
        "distributed",
        reason="dask.distributed is not installed: the test extra has "
        "it, so CI runs this; only a bare install without that extra skips it",
    )
    import os

    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        recs = sweeps.size_study(
            [61, 81, 101, 121, 141, 161], executor=client.get_executor(), progress=False
        )
    assert all(r["ok"] and r["solver"] == "multilevel" and r["error"] < 1e-8 for r in recs), recs
    pids = {r["pid"] for r in recs}
    assert len(pids) == 2 and os.getpid() not in pids, pids
    assert [r["nodes"] for r in recs] == [n * n for n in (61, 81, 101, 121, 141, 161)]


def test_weingarten_bench_runs_a_benchmark_and_writes_its_data(tmp_path, capsys):
    """`weingarten bench` runs benchmarks/ scripts (a tiny grid here: this is not a timing)."""
    from weingarten.cli.main import main

    out = tmp_path / "b.json"
    assert (
        main(["bench", "springs", "--args", "--sizes", "21", "--repeats", "1", "--out", str(out)])
        == 0
    )
    d = json.loads(out.read_text())
    assert d["rows"][0]["n"] == 21 and d["rows"][0]["converged"] and "environment" in d
    assert main(["bench", "nope"]) == 1


def test_verification_json_keeps_what_the_main_report_reads(tmp_path):
    """The main report reads reports/verification.json: the errata's kind and slip and the proofs'
    divisors must survive the file (they were dropped, and the report called all 19 errata 19
    substantive slips)."""
    import json

    from derivations.runner import load_all, run_claim
    from weingarten.report.verification import errata_summary, write_json

    claims = load_all()
    results = [
        run_claim(claims[i]).to_dict()
        for i in ("LW-P-expanded", "LW-P-constant", "A14-derivation-step", "zls-P-equals-k2")
    ]
    back = json.loads(write_json(results, tmp_path / "v.json").read_text())
    assert errata_summary(back) == errata_summary(results)
    assert errata_summary(back).startswith("2 distinct slips in 3 erratum claims")
    assert back[3]["divides_by"] == results[3]["divides_by"] and back[3]["divides_by"]


def test_every_claim_links_to_the_line_of_its_check(tmp_path):
    """Each claim's row on the verification page links to its check function's definition."""
    from derivations.runner import load_all, run_claim
    from weingarten.report.verification import write_report

    claims = load_all()
    results = [run_claim(claims[i]).to_dict() for i in ("LW-P-expanded", "zls-P-equals-k2")]
    md, _ = write_report(results, tmp_path / "pages")
    links = re.findall(r"\(\[source\]\(([^)#]+)#L(\d+)\)\)", md.read_text())
    assert len(links) == len(results)
    for (path, line), r in zip(links, results):
        target = (md.parent / path).resolve()
        src = target.read_text().splitlines()
        assert target.is_relative_to(ROOT / "derivations"), path
        assert src[int(line) - 1].lstrip().startswith(f"def {claims[r['id']].check.__name__}(")

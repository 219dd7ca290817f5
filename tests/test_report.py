"""`weingarten report --quick`: every section, every figure, every scene's checks, the environment footer;
failed runs recorded, not dropped; the sweeps through a given executor."""
import json
import re
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from weingarten import report, sweeps

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.xdist_group("report")      # one worker builds the report once for every test here


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    ver = ROOT / "reports" / "verification.json"
    if ver.exists():                      # written by the main job (`weingarten verify --report`)
        shutil.copy(ver, out / "verification.json")
    data = report.build(out, quick=True, progress=False)
    return out, data


def test_report_has_every_section_and_figure(built):
    out, data = built
    md = (out / "index.md").read_text()
    for h in ("## 1. Claims", "## 2. Scenes", "## 3. Error against run time", "## 4. Convergence under refinement",
              "## 5. Numerical stability on stiff and extreme cases", "## 6. Cost growth", "*Environment:*"):
        assert h in md, h
    for img in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md):
        assert (out / img).stat().st_size > 1000, img
    html = (out / "index.html").read_text()
    assert html.count("<img") == md.count("![") and "id='environment'" in html
    d = json.loads((out / "report-data.json").read_text())
    assert d["mode"] == "quick" and d["claims"]["mismatches"] == []


def test_report_scenes_pass_and_orders_match_theory(built):
    _, data = built
    assert all(r["ok"] for r in data["scenes"]), [r["scene"] for r in data["scenes"] if not r["ok"]]
    for st in data["refinement"]:
        if st["theory"]:
            # two levels in quick mode: observed 1.84-2.29 (soap-weight's sag is slightly superconvergent at
            # coarse rings: 2.2 over three levels), so 0.35 about the theoretical 2
            assert abs(st["observed"] - st["theory"]) < 0.35, (st["scene"], st["observed"])


def test_failed_runs_are_recorded_not_dropped(built):
    _, data = built
    beyond = [r for r in data["stability"] if r["case"] == "compression-beyond-limit"]
    assert len(beyond) == 1 and not beyond[0]["ok"] and "diverged" in beyond[0]["reason"]
    bad = sweeps.refinement_point("catenoid", 2)                          # too coarse: a recorded failure
    assert not bad["ok"] and "n_around" in bad["reason"]


def test_sweeps_run_through_any_executor():
    tasks = [(sweeps.stability_point, {"case": "scale-1e-6"}), (sweeps.stability_point, {"case": "scale-1e6"})]
    with ThreadPoolExecutor(2) as ex:
        recs = sweeps.run_tasks(tasks, executor=ex, progress=False)
    assert [r["case"] for r in recs] == ["scale-1e-6", "scale-1e6"] and all(r["ok"] for r in recs)
    assert all(r["error"] < 1e-9 for r in recs)


def test_html_renders_in_headless_chromium_with_every_figure(built):
    """Debian's chromium (.ci/run installs it when absent) renders the page; every section heading is in the
    rendered DOM and every figure loaded (the page's load handler counts images with a natural width)."""
    import subprocess
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        # The browser is a system package, not a Python dependency: .ci/run apt-installs Debian's chromium, so CI
        # runs this test; a developer machine without it (or without apt) cannot render the page at all.
        pytest.skip("no chromium on this machine (.ci/run installs Debian's chromium when apt-get can)")
    out, _ = built
    page = (out / "index.html").resolve()
    p = subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                        "--virtual-time-budget=10000", "--dump-dom", page.as_uri()],
                       capture_output=True, text=True, timeout=120)
    dom = p.stdout
    assert "<h2" in dom, p.stderr[-500:]
    for h in ("1. Claims", "2. Scenes", "3. Error against run time", "4. Convergence under refinement",
              "5. Numerical stability on stiff and extreme cases", "6. Cost growth"):
        assert h in dom, h
    n = int(re.search(r'data-images="(\d+)"', dom).group(1))
    loaded = int(re.search(r'data-images-loaded="(\d+)"', dom).group(1))
    assert n > 10 and loaded == n, (loaded, n)


def test_sweeps_run_on_a_dask_local_cluster():
    """The --scheduler path: a dask.distributed client's executor runs the same tasks (a LocalCluster here)."""
    # distributed is in the `test` extra, so the README's install (and CI) always has it; the skip only spares a
    # bare environment that installed the package without its test extra.
    distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed (the test extra has it)")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        recs = sweeps.run_tasks([(sweeps.stability_point, {"case": "scale-1e6"}),
                                 (sweeps.stability_point, {"case": "q-contrast-1e0"})],
                                executor=client.get_executor(), progress=False)
    assert [r["case"] for r in recs] == ["scale-1e6", "q-contrast-1e0"] and all(r["ok"] for r in recs), recs


def test_weingarten_bench_runs_a_benchmark_and_writes_its_data(tmp_path, capsys):
    """`weingarten bench` runs benchmarks/ scripts (a tiny grid here: this is not a timing)."""
    from weingarten.cli import main
    out = tmp_path / "b.json"
    assert main(["bench", "springs", "--args", "--sizes", "21", "--repeats", "1", "--out", str(out)]) == 0
    d = json.loads(out.read_text())
    assert d["rows"][0]["n"] == 21 and d["rows"][0]["converged"] and "environment" in d
    assert main(["bench", "nope"]) == 1


def test_verification_json_keeps_what_the_main_report_reads(tmp_path):
    """The main report reads reports/verification.json: the errata's kind and slip and the proofs' divisors must
    survive the file (they were dropped, and the report called all 19 errata 19 substantive slips)."""
    import json
    from derivations.runner import load_all, run_claim
    from weingarten.verification import errata_summary, write_json
    claims = load_all()
    results = [run_claim(claims[i]).to_dict() for i in ("LW-P-expanded", "LW-P-constant", "A14-derivation-step",
                                                         "zls-P-equals-k2")]
    back = json.loads(write_json(results, tmp_path / "v.json").read_text())
    assert errata_summary(back) == errata_summary(results)
    assert errata_summary(back).startswith("2 distinct slips in 3 erratum claims")
    assert back[3]["divides_by"] == results[3]["divides_by"] and back[3]["divides_by"]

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
            assert abs(st["observed"] - st["theory"]) < 0.35, (st["scene"], st["observed"])


def test_failed_runs_are_recorded_not_dropped(built):
    _, data = built
    beyond = [r for r in data["stability"] if r["case"] == "compression-beyond-limit"]
    assert len(beyond) == 1 and not beyond[0]["ok"] and "diverged" in beyond[0]["reason"]
    bad = sweeps.refinement_point("catenoid", "n_around", 2, 0, "h")       # too coarse: a recorded failure
    assert not bad["ok"] and "n_around" in bad["reason"]


def test_sweeps_run_through_any_executor():
    tasks = [("stability_point", {"case": "scale-1e-6"}), ("stability_point", {"case": "scale-1e6"})]
    with ThreadPoolExecutor(2) as ex:
        recs = sweeps.run_tasks(tasks, executor=ex, progress=False)
    assert [r["case"] for r in recs] == ["scale-1e-6", "scale-1e6"] and all(r["ok"] for r in recs)
    assert all(r["error"] < 1e-9 for r in recs)

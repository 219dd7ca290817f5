"""A user's own mesh: reading OBJ with quads and n-gons, Net.from_mesh and its
rules (springs on edges, quad edges or diagonals; film triangles fanned or about centroids; q by
length), the selections (boundary, loops, plane, box, nearest), loads per area and length,
orientation, the strict formats (unknown keys refused by name with the nearest known one), problem
files and the CLI from a mesh to a .vtu that carries forces, reactions and flags.  Each result is
held to an independent value: the direct sparse solve, exact areas and lengths, the loads'
totals."""

import json
import subprocess
import sys

import numpy as np
import pytest

import weingarten as wg
from weingarten.io import meshes


def _rectangle_with_hole(n=12):
    g = np.linspace(-1, 1, n)
    X, Y = np.meshgrid(g, g, indexing="ij")
    V = np.c_[X.ravel(), Y.ravel(), np.zeros(n * n)]
    idx = np.arange(n * n).reshape(n, n)
    F = [
        [idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]]
        for i in range(n - 1)
        for j in range(n - 1)
        if not (4 <= i < 7 and 4 <= j < 7)
    ]
    return V, F


def _write_obj(path, V, F, lines=()):
    with open(path, "w") as fh:
        fh.write("# test mesh\n")
        for x in V:
            fh.write(f"v {float(x[0])!r} {float(x[1])!r} {float(x[2])!r}\n")
        for f in F:
            fh.write("f " + " ".join(f"{i + 1}/{i + 1}" for i in f) + "\n")
        for a, b in lines:
            fh.write(f"l {a + 1} {b + 1}\n")
    return path


def test_obj_reader_keeps_quads_and_ngons_and_lines(tmp_path):
    V = np.array(
        [[0, 0, 0], [1, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [0, 1, 0], [1.5, 2, 0], [3, 3, 3.0]]
    )
    F = [[0, 1, 4, 5], [1, 2, 3, 6, 4]]
    m = meshes.read_mesh(_write_obj(tmp_path / "a.obj", V, F, lines=[(5, 6)]))
    assert (
        np.array_equal(m.vertices, V)
        and [f.tolist() for f in m.faces] == F
        and m.lines.tolist() == [[5, 6]]
    )
    bad = tmp_path / "b.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    with pytest.raises(ValueError, match=r"b.obj, line 3: an index refers to no vertex"):
        meshes.read_mesh(bad)


def test_meshio_formats_read_the_same_faces(tmp_path):
    meshio = pytest.importorskip(
        "meshio",
        reason="meshio is optional (the plots and test "
        "extras): without it .vtu cannot be read or written",
    )
    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    meshio.write(tmp_path / "a.vtu", meshio.Mesh(V, [("quad", np.array(F))]))
    m = meshes.read_mesh(tmp_path / "a.vtu")
    assert np.allclose(m.vertices, V) and np.array_equal(np.array(m.faces), np.array(F))


def test_boundary_loops_of_a_rectangle_with_a_hole():
    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    loops = meshes.boundary_loops(F)
    assert [len(L) for L in loops] == [44, 12]
    outer = V[loops[0]]
    assert np.all(np.isclose(np.abs(outer).max(axis=1), 1.0))  # the outer square
    assert np.array_equal(np.sort(meshes.boundary(F)), np.sort(np.concatenate(loops)))


def test_from_mesh_springs_match_the_direct_solve_and_the_rules_count_right():
    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    net = wg.Net.from_mesh(V, F, q=1.0)
    assert len(net.springs) == len(meshes.unique_edges(F))
    assert len(wg.Net.from_mesh(V, F, springs="diagonals").springs) == 2 * len(F)
    outer = meshes.boundary_loops(F)[0]
    net.nodes[outer, 2] = net.nodes[outer, 0] ** 2 - net.nodes[outer, 1] ** 2
    net.fix(meshes.boundary(F))
    r = wg.relax(net, tol=1e-12)
    assert r.converged and np.abs(r.nodes - wg.solve_linear(net).nodes).max() < 1e-10
    ql = wg.Net.from_mesh(V, F, q=("length", 2.0))
    L = np.linalg.norm(V[ql.springs[:, 1]] - V[ql.springs[:, 0]], axis=1)
    assert np.allclose(ql.q, 2.0 * L / L.mean())


@pytest.mark.parametrize("method", ["fan", "centroid"])
def test_triangulation_keeps_the_area_of_planar_faces(method):
    V = np.array([[0, 0, 0], [2, 0, 0], [3, 1, 0], [2, 2, 0], [0, 2, 0], [-1, 1, 0.0]])
    F = [[0, 1, 2, 3, 4, 5]]
    X, tri, owner = meshes.triangulate(V, F, method)
    from weingarten.measure import film_area

    assert abs(film_area(X, tri) - 6.0) < 1e-14  # the hexagon: 2 x 2 plus two triangles of 1
    assert len(tri) == (4 if method == "fan" else 6) and np.all(owner == 0)


def test_loads_per_area_and_length_sum_to_the_totals():
    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    area = 4.0 - (2 * 3 / 11) ** 2  # the square less the 3 x 3 cells of the hole
    f = meshes.area_load(V, F, 2.5)
    assert abs(f[:, 2].sum() + 2.5 * area) < 1e-12 and np.abs(f[:, :2]).max() == 0
    loop = meshes.boundary_loops(F)[0]
    e = np.stack([loop, np.roll(loop, -1)], 1)
    g = meshes.length_load(V, e, 0.5, direction=(1, 0, 0))
    assert abs(g[:, 0].sum() - 0.5 * 8.0) < 1e-12  # the perimeter of the 2 x 2 square


def test_selections():
    V, F = _rectangle_with_hole()
    assert set(meshes.on_plane(V, [1, 0, 0], [1, 0, 0]).tolist()) == set(range(132, 144))
    assert len(meshes.in_box(V, [-1, -1, -1], [-0.9, 1, 1])) == 12
    assert meshes.nearest(V, [[0.99, 0.99, 0.1], [-1, -1, 0]]).tolist() == [143, 0]


def test_pressure_on_inconsistent_triangles_is_refused_and_orient_mends_it():
    from tests.nets import irregular_disk

    X, T, rim = irregular_disk(4)
    T2 = T.copy()
    T2[5] = T2[5][[0, 2, 1]]
    with pytest.raises(
        ValueError, match=r"triangles \d+ \(nodes .*\) and \d+ .* oriented inconsistently"
    ):
        wg.relax(wg.Net(nodes=X, triangles=T2, triangle_stress=1.0, triangle_pressure=0.5).fix(rim))
    assert meshes.inconsistent_pair(meshes.orient(T2)) is None
    net = wg.Net.from_mesh(X, T2, springs="none", film=1.0, pressure=0.5, orient=True).fix(rim)
    r = wg.relax(net, tol=1e-10)
    assert r.converged and r.nodes[:, 2].min() > -1e-12  # every triangle pushes the same way: up


@pytest.mark.parametrize(
    "d, message",
    [
        (
            {"nodes": [[0, 0, 0]], "load": [[0, 1, 2, 3]]},
            "unknown key 'load' (did you mean 'loads'?)",
        ),
        ({"nodes": [[0, 0, 0]], "sprngs": []}, "unknown key 'sprngs' (did you mean 'springs'?)"),
        (
            {"nodes": [[0, 0, 0]], "version": 2},
            "format version 2, newer than this library reads (1)",
        ),
        ({"nodes": [[0, 0, 0]], "version": "1"}, "version: expected a positive integer"),
        (
            {
                "nodes": [[0, 0, 0], [1, 0, 0]],
                "slide": [{"node": 0, "plane": [0, 0, 1, 0], "nrm": 1}],
            },
            "slide 0: unknown key 'nrm'",
        ),
        (
            {
                "nodes": [[0, 0, 0]],
                "triangles": [[0, 0, 0]],
                "stress_law": {"kind": "own-weight", "T_0": 1},
            },
            "stress_law: unknown key 'T_0' (did you mean 'T0'?)",
        ),
    ],
)
def test_net_json_refuses_unknown_keys_and_newer_versions(d, message):
    with pytest.raises(ValueError) as exc:
        wg.Net.from_dict(d)
    assert message in str(exc.value)


def test_every_group_json_key_is_declared():
    """A key a group writes must be one the reader accepts (else a round trip would be refused)."""
    from tests.elements.test_base import EXAMPLES
    from weingarten.elements import GROUPS
    from weingarten.net import JSON_KEYS

    for name, make in EXAMPLES.items():
        d = make().groups[name].to_json()
        assert set(d) <= set(GROUPS[name].JSON_KEYS) <= set(JSON_KEYS), (name, set(d))


class _Run:
    def __init__(self, returncode, stdout, stderr):
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr


def _cli(*args):
    """`weingarten ARGS` in this process (the CLI's main, stdout and stderr captured): an exception
    main does not turn into its one-line message propagates and fails the test, as a traceback
    would."""
    import contextlib
    import io

    from weingarten.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main([str(a) for a in args])
        except SystemExit as exc:  # argparse's usage errors
            rc = exc.code
    return _Run(rc, out.getvalue(), err.getvalue())


def test_cli_from_an_obj_to_a_vtu_with_forces(tmp_path):
    meshio = pytest.importorskip(
        "meshio",
        reason="meshio is optional (the plots and test "
        "extras): without it .vtu cannot be read or written",
    )
    V, F = _rectangle_with_hole()
    obj = _write_obj(tmp_path / "roof.obj", V, F)
    out = tmp_path / "roof.vtu"
    p = _cli(
        "relax", "--mesh", obj, "--fix", "boundary", "--q", "2", "--weight", "0.3", "--out", out
    )
    assert p.returncode == 0, p.stderr
    m = meshio.read(out)
    assert {"residual", "reaction", "load", "fixed", "residual_norm"} <= set(m.point_data)
    assert {"force", "length", "q", "T", "area"} <= set(m.cell_data)
    res = np.linalg.norm(m.point_data["residual"], axis=1)
    assert (
        res.max() <= 1e-10 * np.abs(m.cell_data["force"][0]).max()
    )  # the written state is in equilibrium
    # the supports carry the weight: the total vertical reaction equals w times the relaxed area
    area = m.cell_data["area"][1].sum()
    assert abs(m.point_data["reaction"][:, 2].sum() - 0.3 * area) < 1e-8 * area
    assert np.all(m.point_data["converged"] == 1)


def test_problem_file_and_its_errors(tmp_path):
    V, F = _rectangle_with_hole()
    _write_obj(tmp_path / "roof.obj", V, F)
    (tmp_path / "p.toml").write_text(
        'mesh = "roof.obj"\nq = 1.0\nfix = ["loop:0"]\ncables = ["loop:1=0.05"]\n'
        'out = "roof.json"\n[relax]\ntol = 1e-11\n'
    )
    p = _cli("relax", "--problem", tmp_path / "p.toml")
    assert p.returncode == 0, p.stderr
    res = json.loads((tmp_path / "roof.json").read_text())
    assert res["converged"] and res["residual"] <= 1e-11
    (tmp_path / "q.toml").write_text('mesh = "roof.obj"\nfixx = ["boundary"]\n')
    p = _cli("relax", "--problem", tmp_path / "q.toml", "--out", tmp_path / "o.json")
    assert p.returncode == 1 and "unknown key 'fixx' (did you mean 'fix'?)" in p.stderr
    (tmp_path / "r.toml").write_text('mesh = "roof.obj"\nfix = ["bondary"]\n[relax]\ntoll = 1\n')
    p = _cli("relax", "--problem", tmp_path / "r.toml", "--out", tmp_path / "o.json")
    assert (
        p.returncode == 1 and "unknown node rule 'bondary' (did you mean 'boundary'?)" in p.stderr
    )


@pytest.mark.parametrize(
    "args, message",
    [
        (
            ["catenoid", "--set", "n_around=abc", "--out", "{t}/o.json"],
            "parameter n_around = 'abc' is not an integer",
        ),
        (["catenoid", "--set", "n_arond=8", "--out", "{t}/o.json"], "(did you mean 'n_around'?)"),
        (["catenoid", "--out", "{t}/o.vtk"], "unknown output format '.vtk'"),
        (["catenoid", "--out", "{t}/missing/o.vtu"], "the directory"),
    ],
)
def test_cli_refuses_bad_parameters_and_outputs_before_relaxing(tmp_path, args, message):
    p = _cli("relax", *[a.format(t=tmp_path) for a in args])
    err = p.stderr.strip().splitlines()
    assert (
        p.returncode == 1 and len(err) == 1 and message in err[0] and "Traceback" not in p.stderr
    ), p.stderr
    assert ".tmp" not in p.stderr
    assert "iterations" not in p.stdout  # refused before any relaxation


def test_keep_partial_writes_the_best_state_under_a_name_that_says_so(tmp_path):
    V, F = _rectangle_with_hole()
    obj = _write_obj(tmp_path / "roof.obj", V, F)
    out = tmp_path / "roof.json"
    p = _cli(
        "relax",
        "--mesh",
        obj,
        "--fix",
        "boundary",
        "--weight",
        "0.3",
        "--max-iterations",
        "5",
        "--out",
        out,
    )
    assert (
        p.returncode == 1
        and "nothing written" in p.stderr
        and not list(tmp_path.glob("roof*.json"))
    )
    p = _cli(
        "relax",
        "--mesh",
        obj,
        "--fix",
        "boundary",
        "--weight",
        "0.3",
        "--max-iterations",
        "5",
        "--out",
        out,
        "--keep-partial",
    )
    part = tmp_path / "roof.NOT-CONVERGED.json"
    assert p.returncode == 1 and str(part) in p.stderr and not out.exists()
    assert json.loads(part.read_text())["converged"] is False
    pytest.importorskip(
        "meshio",
        reason="meshio is optional (the plots and test "
        "extras): without it .vtu cannot be read or written",
    )
    import meshio

    p = _cli(
        "relax",
        "--mesh",
        obj,
        "--fix",
        "boundary",
        "--weight",
        "0.3",
        "--max-iterations",
        "5",
        "--out",
        tmp_path / "roof.vtu",
        "--keep-partial",
    )
    assert np.all(meshio.read(tmp_path / "roof.NOT-CONVERGED.vtu").point_data["converged"] == 0)


def test_problem_slides_move_nodes_onto_their_curve_and_relax(tmp_path):
    """compas_fd's constrained-on-curve case, from the command line: the outer boundary slides on a
    closed polyline (moved onto it first), the hole's rim is held; the result's rim nodes lie on the
    curve."""
    V, F = _rectangle_with_hole()
    obj = _write_obj(tmp_path / "roof.obj", V, F)
    curve = np.array([[-1.2, -1.2, 0], [1.2, -1.2, 0.5], [1.2, 1.2, 0], [-1.2, 1.2, 0.5]])
    spec = ";".join(",".join(map(str, p)) for p in curve) + ";closed"
    out = tmp_path / "c.json"
    p = _cli(
        "relax",
        "--mesh",
        obj,
        "--fix",
        "loop:1",
        "--slide",
        f"loop:0=curve:{spec}",
        "--weight",
        "0.1",
        "--out",
        out,
    )
    assert p.returncode == 0, p.stderr
    res = json.loads(out.read_text())
    net = wg.Net.from_dict(res["net"])
    from weingarten.elements.curves import nearest_ref

    X = np.array(res["nodes"])
    P = np.concatenate([curve, curve[:1]])
    gaps = [np.linalg.norm(X[i] - nearest_ref(X[i], P)[2]) for i in net.curve_nodes]
    assert len(gaps) == 44 and max(gaps) < 1e-12
    p = _cli("relax", "--mesh", obj, "--fix", "loop:1", "--slide", "loop:0=curv:1", "--out", out)
    assert p.returncode == 1 and "unknown surface 'curv' (did you mean 'curve'?)" in p.stderr


def test_a_plain_install_names_the_plots_extra(tmp_path):
    """Without matplotlib (simulated), --picture, report and scenes --pictures say which extra to
    install."""
    code = (
        "import sys; sys.modules['matplotlib'] = None; from weingarten.cli.main import main; "
        "sys.exit(main(sys.argv[1:]))"
    )
    for args in (
        ["report", "--quick", "--outdir", str(tmp_path)],
        ["scenes", "--pictures", str(tmp_path)],
        ["relax", "catenoid", "--out", str(tmp_path / "o.json"), "--picture", str(tmp_path / "p")],
    ):
        p = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True)
        assert (
            p.returncode == 1
            and "pip install 'weingarten[plots]'" in p.stderr
            and "Traceback" not in p.stderr
        ), (args, p.stderr)


def test_compas_mesh_json_reads_the_same_vertices_and_faces(tmp_path):
    compas = pytest.importorskip(
        "compas",
        reason="compas is optional (the compas extra): COMPAS mesh JSON is read through it",
    )
    from compas.datastructures import Mesh

    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    compas.json_dump(
        Mesh.from_vertices_and_faces(V.tolist(), [list(map(int, f)) for f in F]),
        str(tmp_path / "m.json"),
    )
    m = meshes.read_mesh(tmp_path / "m.json")
    assert np.allclose(m.vertices, V) and [f.tolist() for f in m.faces] == [list(f) for f in F]
    (tmp_path / "net.json").write_text(json.dumps(wg.Net(nodes=V).to_dict()))
    with pytest.raises(ValueError, match="is a weingarten net: read it with load_net"):
        meshes.read_mesh(tmp_path / "net.json")


def test_a_scene_vtu_carries_member_forces_on_its_line_cells(tmp_path):
    """The line cells of a scene's .vtu hold each member's force, length and q (they held NaN):
    springs of the hanging shell, q = force / length read back equal to the net's q."""
    meshio = pytest.importorskip(
        "meshio",
        reason="meshio is optional (the plots and test "
        "extras): without it .vtu cannot be read or written",
    )
    from weingarten import scenes

    run = scenes.run("hanging-shell")
    m = meshio.read(scenes.write(run, tmp_path / "h.vtu"))
    lines = [k for k, b in enumerate(m.cells) if b.type == "line"][0]
    q = m.cell_data["q"][lines]
    assert np.all(np.isfinite(m.cell_data["force"][lines])) and np.allclose(
        q, run.setup.net.q, rtol=1e-12
    )


def test_face_values_by_group_and_by_attribute(tmp_path):
    """Film stress by the OBJ's groups, and weight by a meshio face attribute: each triangle of a
    face carries its face's value; a missing group or attribute is named."""
    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    obj = tmp_path / "g.obj"
    with open(obj, "w") as fh:
        for x in V:
            fh.write(f"v {float(x[0])!r} {float(x[1])!r} {float(x[2])!r}\n")
        for k, f in enumerate(F):
            if k in (0, len(F) // 2):
                fh.write("g " + ("west" if k == 0 else "east") + "\n")
            fh.write("f " + " ".join(str(i + 1) for i in f) + "\n")
    m = meshes.read_mesh(obj)
    T = meshes.face_values(m, "film", {"west": 1.0, "east": 2.0})
    assert np.array_equal(T, np.r_[np.ones(len(F) // 2), 2 * np.ones(len(F) - len(F) // 2)])
    with pytest.raises(ValueError, match="no value for the faces of group 'west'"):
        meshes.face_values(m, "film", {"east": 2.0})
    (tmp_path / "p.toml").write_text(
        'mesh = "g.obj"\nsprings = "none"\nfix = ["boundary"]\n'
        'film = {west = 1.0, east = 2.0}\npressure = 0.2\nout = "p.json"\n'
    )
    p = _cli("relax", "--problem", tmp_path / "p.toml")
    assert p.returncode == 0, p.stderr
    res = json.loads((tmp_path / "p.json").read_text())
    net = wg.Net.from_dict(res["net"])
    assert sorted(set(np.round(net.triangle_stress, 12))) == [1.0, 2.0]
    meshio = pytest.importorskip(
        "meshio",
        reason="meshio is optional (the plots and test "
        "extras): without it .vtu cannot be read or written",
    )
    meshio.write(
        tmp_path / "a.vtu",
        meshio.Mesh(V, [("quad", np.array(F))], cell_data={"w": [np.linspace(0.1, 0.5, len(F))]}),
    )
    m = meshes.read_mesh(tmp_path / "a.vtu")
    assert np.allclose(
        meshes.face_values(m, "weight", "attribute:w"), np.linspace(0.1, 0.5, len(F))
    )
    with pytest.raises(ValueError, match="no face attribute 'ww' \\(did you mean 'w'\\?\\)"):
        meshes.face_values(m, "weight", "attribute:ww")


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda V, F: wg.Net.from_mesh(V, F, lines=[[0, 999]]), "line 0 refers to vertex 999"),
        (
            lambda V, F: wg.Net.from_mesh(
                V, F, springs="none", weight=0.1, triangulation="centroid"
            ),
            "triangulation='centroid' needs film",
        ),
        (
            lambda V, F: meshes.area_load(V, F, 1.0, direction=(0, 0, 0)),
            "area_load: the direction must be",
        ),
        (
            lambda V, F: meshes.length_load(V, [[0, 1]], 1.0, direction=(0, np.nan, 1)),
            "length_load: the direction",
        ),
    ],
)
def test_mesh_rules_refuse_bad_input_by_name(call, message):
    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    with pytest.raises(ValueError, match=message):
        call(V, F)


def test_orient_applies_to_the_selections_of_a_problem(tmp_path):
    """A mesh with one quad reversed: 'orient = true' orients the faces before the boundary rules
    see them (else the boundary loops are refused, naming the inconsistent orientation)."""
    V, F = _rectangle_with_hole()
    V, F, _, _ = meshes.drop_unused(V, F)
    F = [list(f) for f in F]
    F[7] = F[7][::-1]
    _write_obj(tmp_path / "m.obj", V, F)
    (tmp_path / "p.toml").write_text(
        'mesh = "m.obj"\nfix = ["loop:0"]\ncables = ["loop:1=0.05"]\nout = "o.json"\n'
    )
    p = _cli("relax", "--problem", tmp_path / "p.toml")
    assert p.returncode == 1 and "oriented inconsistently" in p.stderr
    (tmp_path / "p.toml").write_text(
        'mesh = "m.obj"\norient = true\nfix = ["loop:0"]\ncables = ["loop:1=0.05"]\n'
        'out = "o.json"\n'
    )
    p = _cli("relax", "--problem", tmp_path / "p.toml")
    assert p.returncode == 0, p.stderr


def test_mesh_flags_without_a_mesh_are_refused(tmp_path):
    p = _cli("relax", "catenoid", "--fix", "boundary", "--out", tmp_path / "o.json")
    assert p.returncode == 1 and "--fix is a --mesh rule" in p.stderr


def test_picture_of_a_mesh_run(tmp_path):
    """--picture draws a --mesh run (it was silently ignored outside scenes): a PNG and an SVG,
    non-empty."""
    pytest.importorskip(
        "matplotlib", reason="matplotlib is optional (the plots and test extras): pictures need it"
    )
    V, F = _rectangle_with_hole()
    obj = _write_obj(tmp_path / "roof.obj", V, F)
    p = _cli(
        "relax",
        "--mesh",
        obj,
        "--fix",
        "boundary",
        "--film",
        "1",
        "--pressure",
        "0.3",
        "--springs",
        "none",
        "--out",
        tmp_path / "roof.vtu",
        "--picture",
        tmp_path / "roof",
    )
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "roof.png").stat().st_size > 1000 and (
        tmp_path / "roof.svg"
    ).stat().st_size > 1000


def test_cli_certifies_a_user_s_mesh_and_takes_a_method(tmp_path):
    """`weingarten relax --mesh ... --certify` prints the certificate (a springs net on the user's
    mesh: stable, a bound); `--method direct` reaches the same equilibrium as the default, its
    written state within 1e-9 m."""
    V, F = _rectangle_with_hole()
    obj = _write_obj(tmp_path / "roof.obj", V, F)
    runs = {}
    for method in ("auto", "direct"):
        out = tmp_path / f"roof-{method}.json"
        p = _cli(
            "relax",
            "--mesh",
            obj,
            "--fix",
            "boundary",
            "--q",
            "2",
            "--out",
            out,
            "--method",
            method,
            "--certify",
        )
        assert p.returncode == 0, p.stderr
        line = [ln for ln in p.stdout.splitlines() if ln.startswith("certificate: ")]
        assert len(line) == 1 and line[0].startswith("certificate: stable; |x - x*| <= "), p.stdout
        runs[method] = np.array(json.loads(out.read_text())["nodes"])
    assert np.abs(runs["auto"] - runs["direct"]).max() < 1e-9

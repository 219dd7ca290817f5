"""The package's layers: every import of a weingarten module points down the layers, and no import
circle.

The import graph is read from the sources (every ``import`` statement, at module level or in a
function body, except those under ``if TYPE_CHECKING:``), so a circle hidden in a function body
fails here as an open one does.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent / "weingarten"

#: the layers, from the foundation up: a module may import modules of its own layer or of the layers
#: before it
LAYERS = [
    (
        "foundation",
        [
            "weingarten._numba",
            "weingarten._generated",
            "weingarten.closed_forms",
            "weingarten.fields",
            "weingarten.topology",
            "weingarten.progress",
            "weingarten.rounding",
        ],
    ),
    ("elements", ["weingarten.elements"]),
    ("model", ["weingarten.net", "weingarten.result", "weingarten.measure"]),
    ("system", ["weingarten.system"]),
    ("solvers", ["weingarten.solvers"]),
    ("certificates", ["weingarten.certificate", "weingarten.proofs"]),
    ("design", ["weingarten.design"]),
    ("io", ["weingarten.io"]),
    ("gallery", ["weingarten.gallery", "weingarten.scenes"]),
    ("report", ["weingarten.report"]),
    ("cli", ["weingarten.cli"]),
    ("package", ["weingarten"]),
]


def _modules() -> dict[str, Path]:
    out = {}
    for p in ROOT.rglob("*.py"):
        parts = list(p.relative_to(ROOT.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


MODULES = _modules()


def layer_of(module: str) -> int:
    best, rank = None, -1
    for k, (_, prefixes) in enumerate(LAYERS):
        for pre in prefixes:
            if (module == pre or module.startswith(pre + ".")) and len(pre) > rank:
                best, rank = k, len(pre)
    if best is None:
        raise AssertionError(
            f"module {module} is in no layer: add it to tests/test_layers.py LAYERS"
        )
    return best


def _type_checking_nodes(tree) -> set[int]:
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skip.update(id(n) for n in ast.walk(node))
    return skip


def imports_of(module: str) -> set[str]:
    """The weingarten modules ``module`` imports (a name imported from a package is the submodule of
    that name where there is one, else the package itself)."""
    path = MODULES[module]
    tree = ast.parse(path.read_text())
    skip = _type_checking_nodes(tree)
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            targets = [
                f"{mod}.{a.name}" if f"{mod}.{a.name}" in MODULES else mod for a in node.names
            ]
        else:
            continue
        for t in targets:
            while t and t not in MODULES:
                t = t.rsplit(".", 1)[0] if "." in t else ""
            if t and t != module:
                out.add(t)
    return out


GRAPH = {m: imports_of(m) for m in MODULES}


def test_every_import_points_down_the_layers():
    wrong = []
    for m, targets in sorted(GRAPH.items()):
        for t in sorted(targets):
            if t == "weingarten" or layer_of(t) > layer_of(m):
                wrong.append(
                    f"{m} ({LAYERS[layer_of(m)][0]}) imports {t} ({LAYERS[layer_of(t)][0]})"
                )
    assert not wrong, "imports against the layers:\n" + "\n".join(wrong)


def _circles(graph) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_circle():
    # a package's __init__ importing its own submodules is the package's face, not a circle: only
    # imports of modules outside a module's own package __init__ chain count both ways
    graph = {
        m: {t for t in ts if not (m.startswith(t + ".") and MODULES[t].name == "__init__.py")}
        for m, ts in GRAPH.items()
    }
    circles = _circles(graph)
    assert not circles, "import circles: " + "; ".join(" -> ".join(c) for c in circles)


def test_the_checks_see_a_circle_and_a_wrong_layer():
    """The twins: a planted circle and an upward import are found."""
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert layer_of("weingarten.cli.main") > layer_of("weingarten.net")
    assert layer_of("weingarten.solvers.dr") == layer_of("weingarten.solvers")
    with pytest.raises(AssertionError, match="in no layer"):
        layer_of("weingarten_other.module")


def test_no_function_level_import_of_the_package():
    """Function-level imports of the package's own modules: none (an optional dependency imported
    late on purpose is a third-party import and is not counted)."""
    late = []
    for m, path in sorted(MODULES.items()):
        tree = ast.parse(path.read_text())
        for fn in ast.walk(tree):
            if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                for node in ast.walk(fn):
                    own = (
                        isinstance(node, ast.ImportFrom)
                        and (node.level or (node.module or "").startswith("weingarten"))
                    ) or (
                        isinstance(node, ast.Import)
                        and any(a.name.startswith("weingarten") for a in node.names)
                    )
                    if own:
                        late.append(f"{m}:{node.lineno} {ast.unparse(node)}")
    assert not late, "function-level imports of weingarten modules:\n" + "\n".join(late)


#: tests at the top that check the house (the layers, the style, the README, the docs) or
#: properties across the package, rather than one module
HOUSE = {"test_layers", "test_style", "test_readme", "test_docs", "test_properties"}
TESTS = ROOT.parent / "tests"


def _mirrored(name: str, modules: set[str]) -> bool:
    """Whether the test module ``name`` is test_<module>, test_<module>_<aspect> of ``modules``."""
    stem = name.removeprefix("test_")
    return any(stem == m or stem.startswith(m + "_") for m in modules)


def test_the_tests_mirror_the_package():
    """Every test module sits in the folder of the room it tests (tests/solvers/ for
    weingarten/solvers/, tests/derivations/ for derivations/) and is named after a module of that
    room, or after the room itself; the top holds the package-level modules' tests and the
    house's.  Every room has its folder of tests."""
    rooms = {p.name for p in ROOT.iterdir() if (p / "__init__.py").exists()} - {"_generated"}
    rooms |= {"derivations"}
    wrong = []
    for path in sorted(TESTS.rglob("test_*.py")):
        rel = path.relative_to(TESTS)
        if len(rel.parts) == 1:
            tops = {p.stem for p in ROOT.glob("*.py") if not p.stem.startswith("__")}
            if path.stem not in HOUSE and not _mirrored(path.stem, tops):
                wrong.append(f"{rel}: names no top-level module of weingarten/")
            continue
        room = rel.parts[0]
        src = ROOT.parent / "derivations" if room == "derivations" else ROOT / room
        if room not in rooms or len(rel.parts) != 2:
            wrong.append(f"{rel}: tests/{room}/ mirrors no room of the package")
            continue
        mods = {p.stem for p in src.glob("*.py") if p.stem != "__init__"} | {room}
        if not _mirrored(path.stem, mods):
            wrong.append(f"{rel}: names no module of {src.relative_to(ROOT.parent)}/")
    missing = sorted(r for r in rooms if not any((TESTS / r).glob("test_*.py")))
    assert not wrong and not missing, (wrong, f"rooms without tests: {missing}")


def _private_imports(tree: ast.AST) -> list[str]:
    """The private names of weingarten a test module imports or reaches by attribute."""
    out, aliases = [], {}
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.ImportFrom)
            and node.module
            and node.module.startswith("weingarten")
        ):
            parts = node.module.split(".")
            out += [f"{node.module} ({p})" for p in parts if p.startswith("_")]
            out += [f"{node.module}.{a.name}" for a in node.names if a.name.startswith("_")]
            aliases.update({a.asname or a.name: node.module for a in node.names})
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("weingarten"):
                    out += [a.name for p in a.name.split(".") if p.startswith("_")]
                    aliases[a.asname or a.name.split(".")[0]] = a.name
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in aliases
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
        ):
            out.append(f"{aliases[node.value.id]}.{node.attr} (line {node.lineno})")
    return out


#: the private modules the tests may reach: the generated closed forms (their staleness and
#: compilation tests hold the generated source itself) and the numba flags (the kernels'
#: compilation settings, which the tests check every kernel against)
PRIVATE_ALLOWED = ("weingarten._generated", "weingarten._numba")


def test_tests_import_public_names_only():
    """No test module imports a private name of the package (``_x``) or reaches one through a
    module it imported (``amg._csr``): a test holds the public behaviour, which a refactoring of
    private helpers keeps."""
    wrong = {}
    for path in sorted(TESTS.rglob("*.py")):
        hits = [
            h
            for h in _private_imports(ast.parse(path.read_text()))
            if not h.startswith(PRIVATE_ALLOWED)
        ]
        if hits:
            wrong[str(path.relative_to(TESTS))] = hits
    assert not wrong, wrong

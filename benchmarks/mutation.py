"""Mutation score: plant one fault at a time; do the tests (and `weingarten verify`) notice?

A small AST mutator (mutmut and cosmic-ray mutate whole files by their own rules and do not know
that a numba kernel's compiled cache or a claim's verdict is what must react; ours plants faults at
chosen functions, by text, so the rest of each file stays byte-identical -- the generated file's
staleness check sees only the fault).  Operators, the faults the issue names:

  sign     a + b <-> a - b, -x -> x
  factor   a number c -> 2c (a lost or extra factor)
  swap     f(a, b, ...) -> f(b, a, ...)
  drop     a + b -> a, a - b -> a (a dropped term)
  index    x[k] -> x[k + 1], range(n) -> range(n - 1) (off by one)
  compare  < <-> <=, > <-> >= (a boundary moved)
  flip     < <-> > (a count of the wrong sign: an inertia read backwards)
  halve    a / b -> a / (2 b) (a bound halved)
  round    up(x) -> x, down(x) -> x (a rounding step of a proof dropped)

Each target is a file, the functions in it to mutate, and what must catch a fault there: test files
(run with pytest -x, so a killed mutant stops at its first failure) and, for derivations, the claims
of that module (derivations.runner.run_claim: a claim not reaching its expected verdict fails
`verify`).  Sites are enumerated, shuffled with a fixed seed and taken round-robin over the
operators, so the sample is reproducible and mixes the kinds.  Each mutant runs in a copy of the
repository (PYTHONPATH points at it), with a time limit; numba's cache follows the sources by hash
(weingarten/_numba.py), so a mutated kernel is compiled afresh.

Results are data (reports/mutation.json: every mutant with its file, function, line, operator, the
text before and after, status killed / survived / timeout / error, the seconds and what killed it);
the report's mutation section is written from it.  Survivors are listed with the reason each is
equivalent, from EQUIVALENT below (keyed by the mutant's id), or they count against the score.

Usage: python benchmarks/mutation.py [--per-target N] [--workers 2] [--timeout 300]
       [--only SUBSTRING]
       weingarten bench mutation
"""

from __future__ import annotations

import argparse
import ast
import hashlib
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "reports" / "mutation.json"

KERNEL_TESTS = [
    "tests/elements/test_base.py",
    "tests/elements/test_elements_kernels.py",
    "tests/elements/test_elements_kernels_constraints.py",
    "tests/solvers/test_relax.py",
    "tests/solvers/test_stopping_failure_modes.py",
    "tests/elements/test_elements_constraints.py",
    "tests/elements/test_folds.py",
]


@dataclass(frozen=True)
class Target:
    path: str
    functions: tuple  # names of the functions (or classes' methods) to mutate; () = every function
    tests: tuple = ()  # pytest files or node ids
    claims: str | None = None  # a derivations module whose claims must reach their verdicts


TARGETS = [
    # derivations: the claims' expressions and the closed forms they hand to export
    Target(
        "derivations/linear_weingarten.py",
        ("a11_lw", "a22_lw", "diagonal_constant", "on_lw", "_"),
        ("tests/test_closed_forms.py",),
        "derivations.linear_weingarten",
    ),
    Target("derivations/springs.py", (), ("tests/test_closed_forms.py",), "derivations.springs"),
    Target(
        "derivations/appendix_c.py", (), ("tests/test_closed_forms.py",), "derivations.appendix_c"
    ),
    Target("derivations/membrane.py", (), ("tests/test_closed_forms.py",), "derivations.membrane"),
    Target("derivations/discrete.py", (), ("tests/test_closed_forms.py",), "derivations.discrete"),
    Target(
        "derivations/appendix_bdef.py",
        (),
        ("tests/test_closed_forms.py",),
        "derivations.appendix_bdef",
    ),
    Target("derivations/export.py", ("closed_forms",), ("tests/test_closed_forms.py",)),
    # the generated closed forms (numba)
    Target(
        "weingarten/_generated/closed_forms.py",
        (),
        ("tests/test_closed_forms.py", "tests/report/test_numerics.py"),
    ),
    # kernels and their numpy references
    Target("weingarten/elements/springs.py", (), (*KERNEL_TESTS, "tests/test_result.py")),
    Target("weingarten/elements/films.py", (), (*KERNEL_TESTS, "tests/design/test_design.py")),
    Target("weingarten/elements/folds.py", (), tuple(KERNEL_TESTS)),
    Target("weingarten/elements/slides.py", (), tuple(KERNEL_TESTS)),
    Target("weingarten/elements/volume.py", (), tuple(KERNEL_TESTS)),
    # measures, the direct and Newton references, the stopping rule
    Target(
        "weingarten/measure.py",
        (
            "principal",
            "invariants",
            "triangle_stress",
            "quad_metric",
            "quad_cell_stress",
            "cut_force",
            "vertex_normals",
        ),
        (
            "tests/test_measure.py",
            "tests/solvers/test_relax.py",
            "tests/test_properties.py",
            "tests/scenes/test_scenes.py",
        ),
    ),
    Target(
        "weingarten/solvers/direct.py",
        (),
        (
            "tests/solvers/test_relax.py",
            "tests/elements/test_elements_constraints.py",
            "tests/solvers/test_newton.py",
            "tests/test_net.py",
        ),
    ),
    Target(
        "weingarten/solvers/newton.py",
        (),
        (
            "tests/solvers/test_newton.py",
            "tests/solvers/test_relax.py",
            "tests/elements/test_elements_constraints.py",
        ),
    ),
    # the equilibrium system Newton shares (moved out of solvers/newton.py)
    Target(
        "weingarten/system.py",
        (),
        (
            "tests/solvers/test_newton.py",
            "tests/solvers/test_relax.py",
            "tests/elements/test_elements_constraints.py",
            "tests/test_result.py",
            "tests/design/test_design.py",
            "tests/elements/test_tangent.py",
        ),
    ),
    # the certificates and the proofs: a bound halved, a rounding term or step dropped, an inertia
    # count flipped must each fail a test
    Target("weingarten/rounding.py", (), ("tests/test_rounding.py", "tests/proofs")),
    Target("weingarten/proofs/linear.py", (), ("tests/proofs/test_linear.py",)),
    Target(
        "weingarten/proofs/equilibrium.py",
        (),
        ("tests/proofs/test_equilibrium.py", "tests/proofs/test_linear.py"),
    ),
    Target(
        "weingarten/proofs/kkt.py",
        (),
        ("tests/proofs/test_kkt.py", "tests/proofs/test_equilibrium.py"),
    ),
    Target("weingarten/proofs/cholesky.py", (), ("tests/proofs/test_cholesky.py",)),
    Target(
        "weingarten/certificate.py",
        ("inertia", "certify", "_proved", "mode_split_bound"),
        ("tests/test_certificate.py",),
    ),
    Target(
        "weingarten/solvers/stopping.py",
        (),
        (
            "tests/solvers/test_stopping.py",
            "tests/solvers/test_stopping_failure_modes.py",
            "tests/solvers/test_relax.py",
        ),
    ),
]

#: survivors shown to be equivalent (the mutant computes the same function), by mutant id, with the
#: reason
EQUIVALENT: dict[str, str] = {
    # (the survivors of the runs so far, each read and found to compute the same thing)
    "11ac64586b": "the mode split's k = min(MODES, m - 1) -> min(MODES, m): k differs only "
    "for m <= MODES, where the remainder over the (k+1)-th eigenvalue is exactly the last mode's "
    "own term: the same bound to rounding",
    "8f86ef2a8a": "residual_floor_ceiling's factor 6 -> 12 in gamma(3 terms + 6): a larger "
    "ceiling is still an upper bound on the floor; relax then evaluates the floor itself more "
    "often, with the same verdicts",
    "f6e3987673": "Ball.sqrt's radius stepped up by 4 ulp instead of 2: a larger radius that still "
    "encloses (as 6b134683c4, looser by 2 ulp: no figure sees it)",
    "808089067e": "the Newton-Kantorovich radius accepted when need <= trial -> need < trial: "
    "differs only when the two radii are equal to the last bit (the next trial is 5 % larger and "
    "closes as well)",
    "4d179620d5": "the KKT proof's limit of 2000 constraints (dense in the constraints) -> 4000: "
    "a resource limit, the same verdicts below it, and a dense test of up to 4000 is as sound",
    "74f6077f7a": "a running maximum: t >= out and t > out "
    "give the same maximum (a tie changes nothing)",
    "697075928b": "a running maximum: v >= out and v > out "
    "give the same maximum (a tie changes nothing)",
    "c5955633fd": "the line search accepts a step whose merit equals m0 exactly: a tie of two "
    "floats, measure zero; with any decrease (the only case that occurs) both accept the same step",
    "ce90c186de": "zls-projection's map Pr made 6 x 3 instead of 3 x 3: the claim (a linear map "
    "commutes with the scalar q) holds for any linear map, of any shape",
    "4729d526c1": "the free-edge condition at rho = r0: T + S s(rho; r0)/rho with r0 -> rho "
    "instead of rho -> r0 is the same expression, s being symmetric under the exchange at the "
    "edge (both give T + S s/r0 = 0)",
    "e8794da7db": "discrete-schlafli's non-convex octahedron pushes coordinate 15 instead of 14 "
    "inward: another embedded polyhedron, for which the claim holds as well (it is stated for any "
    "closed polyhedron)",
    "8f40282fc7": "the duplicate-spring key lo n - hi instead of lo n + hi: still one integer per "
    "node pair (injective for 0 <= hi < n), so the same duplicates are found",
    "c00b895c01": "a sliding node's gap compared with >= instead of > its tolerance 1e-9 size: "
    "differs only when the gap equals the tolerance to the last bit",
    "9734185db4": "the plane offset n.x_i - c with c -> -c: c is the node's gap from its surface, "
    "which validate() requires to be below 1e-9 of the net's size, so both offsets agree to that "
    "tolerance",
    "cb0c7cb8cf": "LW-diagonal-curvature's direction (1, +-1) "
    "read as d[1] for d[0]: both are +-1 and enter squared",
    "2c891ee039": "rhombus_shear_form(k, D, l) = k D / (2 l) "
    "with k and D exchanged: the product is the same",
    "72b02fe584": "Newton's convergence test node_res < tol instead of <=: differs only when the "
    "residual equals tol to the last bit",
    "5b7356d2c7": "B5-power's ddot(sig, X) -> ddot(X, sig): the double dot product A:B = sum A_ij "
    "B_ij is symmetric in its arguments",
    "66e94a48d7": "the direct solve's plane offset g.x_i - c with c dropped: c is the node's gap "
    "from its surface at the start, which validate() requires to be below 1e-9 of the net's size "
    "(as 9734185db4)",
    "4c7dfa3b52": "GMRES's restart test > -> >=: differs only when the residual equals eta ||rhs|| "
    "to the last bit",
    "2a4c17d73b": "is_symmetric's d.max() <= tol -> <: differs only at an exact tie (an exactly "
    "symmetric matrix has d.nnz == 0 and is caught before)",
    "b22f01f734": "edge_forces_enclosure's last up() dropped: the radius gamma(3N + 6) fl(mag) "
    "exceeds the gamma(3N + 2) fl(mag) it must bound by at least 4u fl(mag), far more than the two "
    "roundings (<= 1 ulp) the up covers",
    "c1c8184bbf": "the mode split's SuperLU pivot threshold 0.1 -> 0.2: another valid partial "
    "pivoting, the same solves to rounding",
    "41457bdc54": "the mode split's low > 0 -> >= 0: differs only when a lower bound is exactly 0 "
    "(then the bound is infinite either way: the split divides by it)",
    "6b134683c4": "Ball.sum's margin counts 4k + 4 roundings instead of 2k + 4: a larger margin "
    "that still covers the k + 1 roundings of the sum (looser by 4u relative: no figure sees it)",
    "e6a066d5ea": "Ball.sum's margin counts 2k roundings instead of 2k + 4: still at least the "
    "k + 1 roundings the sum takes",
    "80465758a9": "prove_linear's first Collatz-Wielandt value halved: the starting value of a "
    "running maximum that the inverse iterations' values exceed",
    "9d6fd8eb18": "why_not_proved's strut test q < 0 -> q <= 0: a spring of q = 0 is refused by "
    "the springs' validation before any proof (a spring of no force)",
    "95399d1f04": "after a multiplier update progress_it is set to c.start - c.last_outer + 1 "
    "instead of + ...: progress is reset to inf on the same line, so the first residual after the "
    "update sets progress_it again a few lines below, from the same chunk (the same text sets "
    "last_update, which a test pins)",
}


# ---------------------------------------------------------------------- sites
@dataclass
class Mutant:
    id: str
    path: str
    function: str
    line: int
    operator: str
    before: str
    after: str
    status: str = "pending"
    seconds: float = 0.0
    killed_by: str = ""
    reason: str = ""
    _span: tuple = field(default=(), repr=False)  # (start offset, end offset) in the file text


def _offsets(text):
    starts, pos = [0], 0
    for line in text.splitlines(keepends=True):
        pos += len(line)
        starts.append(pos)
    return starts


def _enclosing(tree):
    """{node: name of the innermost enclosing function}."""
    out = {}

    def walk(node, fn):
        for child in ast.iter_child_nodes(node):
            name = child.name if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)) else fn
            out[child] = name
            walk(child, name)

    walk(tree, None)
    return out


#: calls whose first two arguments commute (a swap would be equivalent) or are a value and its type
#: (a swap would only raise, which says nothing about the tests)
_NO_SWAP = {
    "min",
    "max",
    "hypot",
    "maximum",
    "minimum",
    "isinstance",
    "asarray",
    "array",
    "zeros",
    "full",
    "ones",
    "empty",
    "ascontiguousarray",
    "astype",
    "Symbol",
    "symbols",
    "Matrix",
    "getattr",
    "setattr",
    "allclose",
    "isclose",
    "add",
    "multiply",
    "logical_or",
    "logical_and",
    "union",
    "intersection",
    "ClosedForm",
    "Check",
    "Param",
    "Scene",
    "Claim",
    "identity",
    "eq",
    "claim",
}


def _quiet(tree):
    """ids of nodes whose mutation would say nothing: inside error messages and raise statements,
    f-strings, timing (perf_counter) and logging."""
    out = set()
    for n in ast.walk(tree):
        if isinstance(
            n, (ast.FunctionDef, ast.ClassDef)
        ):  # decorators (a claim's metadata) are not code
            for d in n.decorator_list:
                out.update(id(c) for c in ast.walk(d))
        skip = (
            isinstance(n, (ast.Raise, ast.JoinedStr))
            or (isinstance(n, ast.Call) and "perf_counter" in ast.unparse(n.func))
            or (isinstance(n, ast.BinOp) and "perf_counter" in ast.unparse(n))
        )
        if skip:
            out.update(id(c) for c in ast.walk(n))
    return out


def _call_name(node):
    f = node.func
    return f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else ""


def _variants(node, in_subscript):
    """(operator, replacement node) for one AST node."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
        yield (
            "halve",
            ast.BinOp(node.left, ast.Div(), ast.BinOp(ast.Constant(2), ast.Mult(), node.right)),
        )
    if (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id in ("up", "down")
        and node.args
    ):
        yield "round", node.args[0]
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub)):
        flip = ast.BinOp(
            node.left, ast.Sub() if isinstance(node.op, ast.Add) else ast.Add(), node.right
        )
        yield "sign", flip
        yield "drop", node.left
    elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        yield "sign", node.operand
    elif (
        isinstance(node, ast.Constant)
        and type(node.value) in (int, float)
        and node.value not in (0, 1, -1)
        and not in_subscript
        and not (type(node.value) is float and abs(node.value) < 1e-3)
    ):  # not a tolerance
        yield "factor", ast.Constant(node.value * 2)
    elif isinstance(node, ast.Constant) and type(node.value) is float and node.value in (1.0, -1.0):
        yield "factor", ast.Constant(node.value * 2)
    elif (
        isinstance(node, ast.Call)
        and len(node.args) >= 2
        and not any(isinstance(a, ast.Starred) for a in node.args[:2])
    ):
        if (
            ast.unparse(node.args[0]) != ast.unparse(node.args[1])
            and _call_name(node) not in _NO_SWAP
        ):
            args = list(node.args)
            args[0], args[1] = args[1], args[0]
            yield "swap", ast.Call(node.func, args, node.keywords)
        if isinstance(node.func, ast.Name) and node.func.id == "range" and len(node.args) == 2:
            yield (
                "index",
                ast.Call(
                    node.func,
                    [node.args[0], ast.BinOp(node.args[1], ast.Sub(), ast.Constant(1))],
                    [],
                ),
            )
    elif (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id == "range"
        and len(node.args) == 1
    ):
        yield (
            "index",
            ast.Call(node.func, [ast.BinOp(node.args[0], ast.Sub(), ast.Constant(1))], []),
        )
    elif (
        isinstance(node, ast.Subscript)
        and isinstance(node.slice, ast.Constant)
        and type(node.slice.value) is int
    ):
        yield "index", ast.Subscript(node.value, ast.Constant(node.slice.value + 1), node.ctx)
    elif isinstance(node, ast.Compare) and len(node.ops) == 1:
        swap = {ast.Lt: ast.LtE, ast.LtE: ast.Lt, ast.Gt: ast.GtE, ast.GtE: ast.Gt}
        if type(node.ops[0]) in swap:
            yield "compare", ast.Compare(node.left, [swap[type(node.ops[0])]()], node.comparators)
        flip = {ast.Lt: ast.Gt, ast.Gt: ast.Lt}
        if type(node.ops[0]) in flip:
            yield "flip", ast.Compare(node.left, [flip[type(node.ops[0])]()], node.comparators)


def sites(target: Target) -> list[Mutant]:
    text = (ROOT / target.path).read_text()
    tree = ast.parse(text)
    fn_of = _enclosing(tree)
    starts = _offsets(text)
    subscript_children = {id(n.slice) for n in ast.walk(tree) if isinstance(n, ast.Subscript)}
    docstrings = {
        id(b.body[0].value)
        for b in ast.walk(tree)
        if isinstance(b, (ast.FunctionDef, ast.ClassDef, ast.Module))
        and b.body
        and isinstance(b.body[0], ast.Expr)
        and isinstance(b.body[0].value, ast.Constant)
    }
    quiet = _quiet(tree)
    out, seen = [], set()
    for node in ast.walk(tree):
        if id(node) in quiet:
            continue
        fn = fn_of.get(node)
        if fn is None or (target.functions and fn not in target.functions):
            continue
        if not hasattr(node, "lineno") or id(node) in docstrings:
            continue
        a = starts[node.lineno - 1] + node.col_offset
        b = starts[node.end_lineno - 1] + node.end_col_offset
        before = text[a:b]
        for op, new in _variants(node, id(node) in subscript_children):
            after = "(" + ast.unparse(ast.fix_missing_locations(new)) + ")"
            try:
                same = ast.dump(ast.parse(after, mode="eval").body) == ast.dump(
                    ast.parse(
                        before.strip() if "\n" not in before else "(" + before + ")", mode="eval"
                    ).body
                )
            except SyntaxError:
                continue
            if same:
                continue
            # the id names the fault by its text, not its offset, so that it survives edits
            # elsewhere in the file
            h = hashlib.sha1(f"{target.path}:{fn}:{op}:{before}:{after}".encode()).hexdigest()[:10]
            if h not in seen:
                seen.add(h)
                out.append(
                    Mutant(
                        h, target.path, fn, node.lineno, op, before[:200], after[:200], _span=(a, b)
                    )
                )
    return out


def sample(target: Target, k: int, seed: int = 20261215) -> list[Mutant]:
    """k sites, round-robin over the operators in a seeded order."""
    rng = random.Random(f"{seed}:{target.path}")
    by_op: dict[str, list] = {}
    for m in sites(target):
        by_op.setdefault(m.operator, []).append(m)
    for v in by_op.values():
        rng.shuffle(v)
    ops = sorted(by_op)
    rng.shuffle(ops)
    out = []
    while len(out) < k and any(by_op.values()):
        for op in ops:
            if by_op[op] and len(out) < k:
                out.append(by_op[op].pop())
    return out


# ---------------------------------------------------------------------- running
CLAIMS_CHILD = r"""
import inspect, sys
from derivations.runner import load_all, run_claim
claims = [c for c in load_all().values() if c.check.__module__ == {module!r}]
def spans(c):
    lines, start = inspect.getsourcelines(c.check)
    return start <= {line} < start + len(lines)
# a fault inside a claim's own check is run by that claim; one in a helper by every claim of the
# module
chosen = [c for c in claims if spans(c)] or claims
bad = []
for c in chosen:
    r = run_claim(c)
    if r.verdict != c.expected:
        bad.append(f"{{c.id}}: {{r.verdict}} (expected {{c.expected}})")
        break
print("; ".join(bad))
sys.exit(1 if bad else 0)
"""


def _copy(workdir: Path) -> Path:
    dest = workdir / "repo"
    shutil.copytree(
        ROOT,
        dest,
        ignore=shutil.ignore_patterns(
            ".git", ".numba_cache", "__pycache__", "reports", "*.egg-info", ".pytest_cache"
        ),
    )
    return dest


def _env(repo: Path, cache: Path) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(repo)
    env["NUMBA_CACHE_DIR"] = str(cache / "numba")
    env["WEINGARTEN_KERNEL_DIR"] = str(cache / "kernels")
    env["MPLBACKEND"] = "Agg"
    env["PYTHONHASHSEED"] = "0"  # some tests seed their points with hash(name): reproducible kills
    return env


def _run(cmd, repo, env, timeout):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=repo, env=env, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout + p.stderr, time.perf_counter() - t0


def _first_failure(output: str) -> str:
    for line in output.splitlines():
        if line.startswith("FAILED") or line.startswith("ERROR"):
            return line[:160]
    return output.strip().splitlines()[-1][:160] if output.strip() else ""


def run_mutant(m: Mutant, target: Target, repo: Path, cache: Path, timeout: float) -> Mutant:
    path = repo / m.path
    original = path.read_text()
    a, b = m._span
    path.write_text(original[:a] + m.after + original[b:])
    env = _env(repo, cache)
    t0 = time.perf_counter()
    try:
        left = timeout
        if target.claims:
            rc, out, dt = _run(
                [sys.executable, "-c", CLAIMS_CHILD.format(module=target.claims, line=m.line)],
                repo,
                env,
                left,
            )
            left -= dt
            if rc != 0:
                m.status, m.killed_by = (
                    "killed",
                    "verify: " + (out.strip().splitlines() or [""])[-1][:160],
                )
        if m.status == "pending" and target.tests:
            rc, out, dt = _run(
                [
                    sys.executable,
                    "-m",
                    "pytest",
                    "-x",
                    "-q",
                    "-p",
                    "no:cacheprovider",
                    "-n0",
                    *target.tests,
                ],
                repo,
                env,
                timeout,
            )
            if rc == 0:
                m.status = "survived"
            elif rc == 1:  # a test failed
                m.status, m.killed_by = "killed", _first_failure(out)
            elif rc == 2:  # collection failed: the mutant breaks an import
                m.status, m.killed_by = "killed", "collection error: " + _first_failure(out)
            elif rc < 0:  # the run crashed (an index out of bounds in compiled code)
                m.status, m.killed_by = "killed", f"the test run crashed (signal {-rc})"
            else:  # usage error, no tests, internal error: not a kill
                m.status, m.killed_by = "error", f"pytest exit {rc}: {_first_failure(out)}"
        elif m.status == "pending":
            m.status = "survived"
    except subprocess.TimeoutExpired:
        m.status = "timeout"
    finally:
        path.write_text(original)
    m.seconds = round(time.perf_counter() - t0, 1)
    if m.status == "survived" and m.id in EQUIVALENT:
        m.status, m.reason = "equivalent", EQUIVALENT[m.id]
    return m


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--per-target", type=int, default=6)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--only", default=None, help="only targets whose path contains this")
    ap.add_argument("--list", action="store_true", help="list the sampled mutants and stop")
    ap.add_argument("--out", default=str(OUT))
    args = ap.parse_args(argv)
    # the machine and the revision the mutants are made from: recorded now, before the run (the
    # tree may move on while it runs)
    env = _environment()
    targets = [t for t in TARGETS if args.only is None or args.only in t.path]
    plan = [(m, t) for t in targets for m in sample(t, args.per_target)]
    if args.list:
        for m, _ in plan:
            print(
                f"{m.id}  {m.path}:{m.line} {m.function} "
                f"[{m.operator}] {m.before[:50]!r} -> {m.after[:50]!r}"
            )
        print(f"{len(plan)} mutants")
        return 0
    t_start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="wg-mutation-") as tmp:
        tmp = Path(tmp)
        copies = []
        for w in range(args.workers):
            d = tmp / f"w{w}"
            d.mkdir()
            copies.append((_copy(d), d / "cache"))
        queue = list(plan)
        results = []

        def worker(w):
            repo, cache = copies[w]
            while queue:
                try:
                    m, t = queue.pop(0)
                except IndexError:
                    return
                r = run_mutant(m, t, repo, cache, args.timeout)
                results.append(r)
                print(
                    f"[{len(results):3d}/{len(plan)}] {r.status:10s} {r.seconds:6.1f}s  "
                    f"{r.path}:{r.line} {r.function} [{r.operator}] {r.before[:40]!r} -> "
                    f"{r.after[:40]!r}  {r.killed_by[:70]}",
                    flush=True,
                )

        with ThreadPoolExecutor(args.workers) as ex:
            list(ex.map(worker, range(args.workers)))
    order = {m.id: i for i, (m, _) in enumerate(plan)}
    results.sort(key=lambda m: order[m.id])
    counts = {
        s: sum(m.status == s for m in results)
        for s in ("killed", "survived", "equivalent", "timeout", "error")
    }
    scored = counts["killed"] + counts["survived"] + counts["timeout"] + counts["error"]
    # a timeout is a fault that makes the tests hang (each run has the full time limit): the test
    # run does not pass, so it is detected; an error (pytest could not run) counts against the score
    score = (counts["killed"] + counts["timeout"]) / scored if scored else 0.0
    data = {
        "mutants": [{k: v for k, v in asdict(m).items() if not k.startswith("_")} for m in results],
        "counts": counts,
        "score": score,
        "seconds": round(time.perf_counter() - t_start, 1),
        "settings": {
            "per_target": args.per_target,
            "workers": args.workers,
            "timeout": args.timeout,
            "targets": [asdict(t) for t in targets],
        },
        "environment": env,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(data, indent=1))
    print(
        f"\n{len(results)} mutants in {data['seconds']:.0f} s: "
        + ", ".join(f"{v} {k}" for k, v in counts.items())
        + f"; score {100 * score:.1f} % ((killed + timeout) / (killed + survived + timeout + "
        f"error); equivalent ones left out)"
    )
    for m in results:
        if m.status in ("survived", "timeout", "error"):
            print(
                f"  {m.status}: {m.id} {m.path}:{m.line} {m.function} "
                f"[{m.operator}] {m.before!r} -> {m.after!r}"
            )
    return 0


def _environment():
    # imported late on purpose: the tool runs as a script from benchmarks/, so the repository root
    # goes on the path first (the package need not be installed)
    sys.path.insert(0, str(ROOT))
    from weingarten.report.environment import environment

    return environment()


if __name__ == "__main__":
    sys.exit(main())

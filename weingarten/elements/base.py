"""The element-group base class: what every group of a :class:`~weingarten.net.Net` provides.

A group is one kind of element (zero-length springs, film triangles, folds, ...) and holds everything
about it: its fields (dtypes and units), construction, JSON in and out, validation, its edges for the
support graph, the driver snippets that call its numba kernels, its numpy reference forces, its Jacobian
for Newton, and the fields it adds to a :class:`~weingarten.result.Result`.  A new group is one new module
in ``weingarten/elements/`` defining a subclass, and one line in ``weingarten.elements.ORDERED``.

Field kinds
    index   the element's node indices, int64 (m, width) (width 0: (m,), one node per element)
    values  per-element values, broadcast from a scalar, float64 (m,) or (m, width) (dtype may be int64)
    params  anything else (laws, a target volume), normalised by the group's ``_params``

Driver snippets (:class:`Snippets`) are source lines the generated relaxation driver pastes into its
functions; they may use the group's ``ARGS`` (the flat arrays ``pack`` returns, by name) and the driver's
own names: ``x``, ``f``, ``v`` (flat (3n,) positions, forces, velocities), ``kd`` (per-node stiffness
bound), ``mf`` (largest member force), ``im`` (inverse masses per coordinate, 0 where held), ``tol_len``,
``ok`` (set False in ``outer`` to refuse convergence and restart after a multiplier update) and
``{args}`` (the driver's whole argument list).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
import scipy.sparse as sps


# ---------------------------------------------------------------------- array normalisation
def as_float_array(name, a, shape_tail):
    """A float64 copy of a (never a view of the caller's array: changing it afterwards does not change the net)."""
    try:
        arr = np.array(a, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: expected numbers, got {a!r:.80}") from exc
    if arr.size == 0:
        arr = arr.reshape((0,) + shape_tail)
    if arr.ndim != 1 + len(shape_tail) or arr.shape[1:] != shape_tail:
        raise ValueError(
            f"{name}: expected shape (n, {', '.join(map(str, shape_tail))}), got {arr.shape}"
        )
    return np.ascontiguousarray(arr)


def as_index_array(name, a, width):
    """int64 node indices of shape (m, width), or (m,) for width 0; a non-integer index is a ValueError."""
    arr = np.asarray(a)
    shape = (0,) if width == 0 else (0, width)
    if arr.size == 0:
        return np.zeros(shape, dtype=np.int64)
    if width == 0:
        arr = arr.reshape(-1)
    elif arr.ndim != 2 or arr.shape[1] != width:
        raise ValueError(f"{name}: expected shape (n, {width}), got {arr.shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        fl = arr.astype(float)
        bad = ~np.isfinite(fl) | (fl != np.round(fl))
        if bad.any():
            e = int(np.argmax(bad.reshape(len(arr), -1).any(axis=1)))
            raise ValueError(f"{name}: element {e} has a non-integer node index")
    return np.ascontiguousarray(arr.astype(np.int64))


def per_element(name, value, count, width=0, dtype=np.float64):
    """One value per element (broadcast from a scalar, or from one row when width > 0): a copy, never a view of
    the caller's array."""
    arr = np.array(value, dtype=dtype)
    shape = (count,) if width == 0 else (count, width)
    if arr.ndim == 0 or (width and arr.shape == (width,)):
        return np.ascontiguousarray(np.broadcast_to(arr, shape).copy())
    if arr.shape != shape:
        what = "one value" if width == 0 else f"one row of {width}"
        raise ValueError(
            f"{name}: expected {what} or {count} {'values' if width == 0 else 'rows'}, got shape {arr.shape}"
        )
    return np.ascontiguousarray(arr)


def json_rows(d: dict, key: str, form: str):
    """The rows of d[key] as a float array (m, width), width from ``form`` ('[i, j, q]'), or None when the key
    is absent or empty; a ValueError naming the key and the form expected when the rows do not fit it."""
    rows = d.get(key, [])
    if not len(rows):
        return None
    width = form.count(",") + 1
    try:
        return np.asarray(rows, dtype=float).reshape(-1, width)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{key}: expected [{form}, ...]") from exc


def check_keys(d: dict, known, where: str = ""):
    """ValueError for the first key of d not in known: "unknown key 'load' (did you mean 'loads'?)" (a format
    that silently dropped a misspelt key would relax a net without its loads and call it converged)."""
    import difflib

    known = list(known)
    for k in d:
        if k not in known:
            near = difflib.get_close_matches(str(k), known, n=1, cutoff=0.6)
            hint = (
                f" (did you mean {near[0]!r}?)" if near else f" (known: {', '.join(sorted(known))})"
            )
            raise ValueError(f"{where}unknown key {k!r}{hint}")


def first_bad(mask) -> int:
    """Index of the first True of a boolean mask over elements (rows of a 2-D mask count as one)."""
    m = np.asarray(mask)
    return int(np.argmax(m if m.ndim == 1 else m.any(axis=1)))


def degenerate_triangles(a, b, c, rel=1e-12):
    """(mask, area, longest side) of triangles a, b, c ((k, 3) each) whose area is at most rel x longest side^2."""
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    lmax = np.maximum.reduce(
        [
            np.linalg.norm(b - a, axis=1),
            np.linalg.norm(c - b, axis=1),
            np.linalg.norm(a - c, axis=1),
        ]
    )
    return area <= rel * np.maximum(lmax, np.finfo(float).tiny) ** 2, area, lmax


def point_rows_gradient(G, nodes, n_nodes) -> sps.csr_matrix:
    """dc/dx (k x 3n) of k constraint rows each on one node: row r has the gradient G[r] (3,) at node nodes[r]."""
    k = len(nodes)
    return sps.csr_matrix(
        (
            np.asarray(G).ravel(),
            (np.repeat(np.arange(k), 3), (3 * np.asarray(nodes)[:, None] + np.arange(3)).ravel()),
        ),
        shape=(k, 3 * n_nodes),
    )


def axial_jacobian(n, i, j, X, tension, dtension_dL):
    """d f / d x (3n x 3n) of axial members i-j with tension t(L) (force on i: t (x_j - x_i)/L): the member
    stiffness k = dt/dL e e^T + (t/L)(I - e e^T) with the signs of a spring (-k on the diagonal blocks)."""
    d = X[j] - X[i]
    L = np.linalg.norm(d, axis=1)
    e = d / L[:, None]
    t, dt = np.broadcast_to(tension, L.shape), np.broadcast_to(dtension_dL, L.shape)
    k = (dt - t / L)[:, None, None] * e[:, :, None] * e[:, None, :] + (t / L)[
        :, None, None
    ] * np.eye(3)
    rows, cols, vals = [], [], []
    for a, b, s in ((i, i, -1.0), (j, j, -1.0), (i, j, 1.0), (j, i, 1.0)):
        r = (3 * a[:, None, None] + np.arange(3)[None, :, None]) + 0 * np.arange(3)[None, None, :]
        c = (3 * b[:, None, None] + np.arange(3)[None, None, :]) + 0 * np.arange(3)[None, :, None]
        rows.append(r.ravel())
        cols.append(c.ravel())
        vals.append((s * k).ravel())
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


def element_columns(n_nodes, nodes, vectors) -> sps.csr_matrix:
    """d f / d theta (3n x m) of m elements whose unit of theta puts the force vectors[e, a] (3,) on node
    nodes[e, a] ((m, a) indices, (m, a, 3) vectors): the force derivative of a field the forces are linear in."""
    nodes = np.asarray(nodes).reshape(len(nodes), -1)
    m, a = nodes.shape
    V = np.asarray(vectors, float).reshape(m, a, 3)
    rows = (3 * nodes[:, :, None] + np.arange(3)).ravel()
    cols = np.repeat(np.arange(m), 3 * a)
    return sps.csr_matrix((V.ravel(), (rows, cols)), shape=(3 * n_nodes, m))


def fd_jacobian(forces, X, stencils, h=None):
    """d f / d x (3n x 3n, sparse) by central differences of ``forces(X) -> (n, 3)``, perturbing together
    the nodes of one colour of a greedy distance-2 colouring of the element stencils ((m, k) node indices)."""
    n = len(X)
    k = stencils.shape[1]
    rows = np.repeat(stencils, k, axis=1).ravel()
    cols = np.tile(stencils, (1, k)).ravel()
    A = sps.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    A = ((A + sps.identity(n)) != 0).astype(np.int8).tocsr()
    A2 = (A @ A).tocsr()
    colour = -np.ones(n, dtype=np.int64)
    for i in np.unique(stencils):
        used = set(colour[A2.indices[A2.indptr[i] : A2.indptr[i + 1]]].tolist())
        c = 0
        while c in used:
            c += 1
        colour[i] = c
    h = h or 1e-6 * max(np.ptp(X, axis=0).max(), 1e-300)
    rows, cols, vals = [], [], []
    for c in range(colour.max() + 1):
        members = np.flatnonzero(colour == c)
        for d in range(3):
            Xp, Xm = X.copy(), X.copy()
            Xp[members, d] += h
            Xm[members, d] -= h
            df = (forces(Xp) - forces(Xm)) / (2 * h)
            for b in members:
                nb = A.indices[A.indptr[b] : A.indptr[b + 1]]
                for e in range(3):
                    rows.append(3 * nb + e)
                    cols.append(np.full(len(nb), 3 * b + d))
                    vals.append(df[nb, e])
    if not rows:
        return sps.csr_matrix((3 * n, 3 * n))
    return sps.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * n, 3 * n)
    )


# ---------------------------------------------------------------------- driver snippets
@dataclass
class Snippets:
    """Source lines a group contributes to the generated driver (see the module docstring)."""

    imports: list = field(default_factory=list)  # "from weingarten.elements.x import a, b"
    forces: list = field(default_factory=list)  # in forces(x, f, ...), indented 4
    stiffness: list = field(default_factory=list)  # in masses(...), accumulate into kd, indented 4
    maxforce: list = field(default_factory=list)  # in max_member_force(...), update mf, indented 4
    project: list = field(
        default_factory=list
    )  # after forces in each step: remove constraint reactions, indented 8
    correct: list = field(
        default_factory=list
    )  # after the position update: restore the constraints, indented 8
    outer: list = field(
        default_factory=list
    )  # at force equilibrium: a multiplier update sets ok = False, indented 12


# ---------------------------------------------------------------------- the group base class
def required(method):
    """Mark a base-class method as one a concrete group of the kind must implement."""
    method.required = True
    return method


class Group:
    """One kind of element.  Subclasses set the class attributes and override what they provide."""

    NAME: ClassVar[str] = ""  # registry key, e.g. "springs"
    LABEL: ClassVar[str] = ""  # the word for one element in messages ("spring")
    INDEX: ClassVar[tuple] = ("", 2)  # (name of the index field, width)
    VALUES: ClassVar[dict] = {}  # name -> (default, width, dtype, unit/doc)
    PARAMS: ClassVar[dict] = {}  # name -> default (normalised by _params)
    FEATURES: ClassVar[tuple] = ()  # the features this group may contribute, in driver order
    ARGS: ClassVar[tuple] = ()  # the driver arguments (pack() returns exactly these names)
    STATE: ClassVar[tuple] = ()  # arguments the driver mutates that a replay must restore
    PROJECT_WRITES: ClassVar[
        tuple
    ] = ()  # arguments project_final writes (a trial projection copies them)
    RESULT: ClassVar[dict] = {}  # Result fields it adds -> their value when the group is absent
    #: the methods a concrete group of this kind must implement (checked when the class is defined)
    REQUIRES: ClassVar[tuple] = ()

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        if not cls.NAME:  # a kind or a helper base, not a group
            return
        need = list(cls.REQUIRES)
        if cls.FEATURES:  # driver code: the arrays and the snippets
            need += ["pack", "snippets"]
        if cls.JSON_KEYS:
            need += ["to_json", "from_json"]
        missing = [
            m for m in dict.fromkeys(need) if getattr(getattr(cls, m, None), "required", False)
        ]
        if missing:
            raise TypeError(
                f"element group {cls.NAME!r} ({cls.__name__}, a {cls.kind()}) does not implement "
                f"{', '.join(missing)}"
            )

    @classmethod
    def kind(cls) -> str:
        """The group's kind: the name of the first kind base class it derives from."""
        for base in cls.__mro__:
            if base in KINDS:
                return base.__name__
        return "Group"

    # -------------------------------------------------------------- construction
    def __init__(self, n_nodes: int, **kw):
        unknown = set(kw) - set(self.fields())
        if unknown:
            raise TypeError(f"{self.NAME}: unknown fields {sorted(unknown)}")
        self.n_nodes = int(n_nodes)
        name, width = self.INDEX
        object.__setattr__(self, name, as_index_array(name, kw.get(name, ()), width))
        m = len(getattr(self, name))
        for v, (default, w, dtype, _) in self.VALUES.items():
            val = kw.get(v)
            if val is None or (np.size(val) == 0 and m > 0 and not isinstance(val, (int, float))):
                val = default
            object.__setattr__(self, v, per_element(v, val, m, w, dtype))
        self._params({p: kw.get(p, d) for p, d in self.PARAMS.items()})

    def _params(self, params: dict):
        for k, v in params.items():
            object.__setattr__(self, k, copy.deepcopy(v))

    @classmethod
    def fields(cls) -> tuple:
        return (cls.INDEX[0], *cls.VALUES, *cls.PARAMS)

    def set(self, name, value):
        """Change one field.  A new index field re-broadcasts per-element values whose length no longer fits
        (from their first value, or their default when empty), so ``a.folds, a.fold_S = F, S`` works."""
        if name == self.INDEX[0]:
            object.__setattr__(self, name, as_index_array(name, value, self.INDEX[1]))
            m = len(getattr(self, name))
            for v, (default, w, dtype, _) in self.VALUES.items():
                cur = getattr(self, v)
                if len(cur) != m:
                    fill = cur[0] if len(cur) else default
                    object.__setattr__(self, v, per_element(v, fill, m, w, dtype))
        elif name in self.VALUES:
            default, w, dtype, _ = self.VALUES[name]
            object.__setattr__(self, name, per_element(name, value, len(self), w, dtype))
        elif name in self.PARAMS:
            self._params({name: value})
        else:
            raise AttributeError(f"{self.NAME} has no field {name!r}")

    def __len__(self) -> int:
        return len(getattr(self, self.INDEX[0]))

    @property
    def index(self) -> np.ndarray:
        return getattr(self, self.INDEX[0])

    def features(self) -> tuple:
        """The features (driver code paths) this group needs now; () means no code at all."""
        return self.FEATURES if len(self) else ()

    def finalise(self, net):
        """Defaults that need the rest of the net (e.g. a penalty scaled by the springs), after construction."""

    # -------------------------------------------------------------- validation and the support graph
    def check_range(self, n):
        el = self.index
        if not len(el):
            return
        out = (el < 0) | (el >= n)
        if out.any():
            e = first_bad(out)
            bad = el[e][out[e]] if el.ndim == 2 else [el[e]]
            raise ValueError(
                f"{self.LABEL} {e} refers to node {int(bad[0])} but the net has {n} nodes (0..{n - 1})"
            )

    def validate(self, net):
        """Raise ValueError naming the element and what is wrong."""

    def edges(self) -> np.ndarray:
        """Node pairs this group joins (the support graph: a connected part needs a support)."""
        el = self.index
        if el.ndim == 2 and el.shape[1] >= 2 and len(el):
            return np.concatenate([el[:, [0, k]] for k in range(1, el.shape[1])])
        return np.zeros((0, 2), np.int64)

    def held_directions(self, net):
        """[(node, unit direction)] this group holds (the support check of constraints); none by default."""
        return []

    # -------------------------------------------------------------- JSON
    JSON_KEYS: ClassVar[tuple] = ()  # the keys of a net's JSON object this group reads (and writes)

    @required
    def to_json(self) -> dict:
        raise NotImplementedError

    @classmethod
    @required
    def from_json(cls, d: dict, nodes):
        """The group read from a net's JSON object, or None when its keys are absent."""
        raise NotImplementedError

    # -------------------------------------------------------------- the driver
    @required
    def pack(self) -> dict:
        """The driver's flat arrays, by name (exactly ARGS); mutable ones are fresh copies."""
        raise NotImplementedError

    @classmethod
    @required
    def snippets(cls, features) -> Snippets:
        raise NotImplementedError

    def prepare(self, drv, x, f, packed, args):
        """Before the first masses (e.g. the slides' reactions, whose curvature enters the masses)."""

    def project_final(self, x, f, packed, im) -> dict:
        """At the returned state: remove this group's constraint reactions from f (flat, in place) and return
        the Result fields that come of it (the volume's pressure)."""
        return {}

    # -------------------------------------------------------------- references (numpy), Newton
    @required
    def forces_ref(self, X) -> np.ndarray:
        """Nodal forces (n, 3) N at positions X (numpy reference; a constraint's force is its multiplier's)."""
        raise NotImplementedError(f"element group {self.NAME!r} has no reference forces")

    @required
    def jacobian(self, X) -> sps.csr_matrix:
        """d f / d x (3n x 3n) at X."""
        raise NotImplementedError(f"element group {self.NAME!r} has no Jacobian")

    def no_forces(self, X) -> np.ndarray:
        """forces_ref of a pure constraint: its force is its multiplier's."""
        return np.zeros((self.n_nodes, 3))

    def no_jacobian(self, X) -> sps.csr_matrix:
        return sps.csr_matrix((3 * self.n_nodes, 3 * self.n_nodes))

    #: the fields (per-element values or law parameters) whose force or constraint derivative the group gives,
    #: name -> unit: the parameters inverse design may vary (weingarten.design)
    DERIVATIVES: ClassVar[dict] = {}

    def force_derivative(self, X, name) -> sps.csr_matrix:
        """d f / d (field ``name``) (3n x m) at X: the force derivative with respect to each element's value
        (a law parameter: one column)."""
        raise ValueError(
            f"element group {self.NAME!r} has no derivative with respect to {name!r} "
            f"(it has: {', '.join(self.DERIVATIVES) or 'none'})"
        )

    def constraint_derivative(self, X, name) -> sps.csr_matrix:
        """d c / d (field ``name``) (k x m) of a constraint group's equations (zero unless the field enters them)."""
        return sps.csr_matrix((len(self.constraint_values(X)), self.field_size(name)))

    def field_size(self, name) -> int:
        """The number of values of a field (a law parameter: 1)."""
        return len(self) if name in self.VALUES else 1

    def field_values(self, name) -> np.ndarray:
        """The field's current values as a float array (a law parameter: shape (1,))."""
        if name in self.VALUES:
            return np.asarray(getattr(self, name), float).copy()
        law, attr = name.split(".")
        return np.array([float(getattr(getattr(self, law), attr))])

    def set_field_values(self, name, values):
        """Set a field (or a law parameter) from a float array of field_size values."""
        if name in self.VALUES:
            self.set(name, np.asarray(values, float))
            return
        import dataclasses

        law, attr = name.split(".")
        self._params(
            {
                law: dataclasses.replace(
                    getattr(self, law), **{attr: float(np.asarray(values).reshape(-1)[0])}
                )
            }
        )

    def max_force_ref(self, X) -> float:
        """The largest member force (N) at X: the scale of the residual."""
        return 0.0

    #: its stiffness is, to leading order, a weighted graph Laplacian of the net's edges (the groups Newton-Krylov's
    #: multigrid preconditioner covers: those with :meth:`laplacian_weights`, and those riding on them)
    LAPLACIAN: ClassVar[bool] = False

    def laplacian_weights(self, X):
        """(edges (e, 2), weights (e,) N/m) of this group's share of the preconditioner's graph Laplacian, or
        None."""
        return None

    def linear(self) -> bool:
        """Its forces are linear in the positions with a constant stiffness, so the direct solve takes it."""
        return False

    def result_fields(self, X, packed: dict | None) -> dict:
        """Result fields at the final positions X (packed: the driver's arrays after a relaxation, or None for
        a solver that has none)."""
        return {}

    # -------------------------------------------------------------- constraints (CONSTRAINT = True)
    def constraint_values(self, X) -> np.ndarray:
        return np.zeros(0)

    def constraint_gradient(self, X) -> sps.csr_matrix:
        """dc/dx (k x 3n)."""
        return sps.csr_matrix((0, 3 * self.n_nodes))

    def constraint_hessian(self, X, mu) -> sps.csr_matrix:
        """sum_k mu_k d^2 c_k / dx^2 (3n x 3n)."""
        return sps.csr_matrix((3 * self.n_nodes, 3 * self.n_nodes))

    def constraint_scale(self, X) -> np.ndarray:
        """The natural size of each constraint row (m for positions; bars their length, the volume itself), the
        scale of Newton's merit function."""
        return np.full(
            len(self.constraint_values(X)),
            max(float(np.ptp(X, axis=0).max()), np.finfo(float).tiny),
        )

    def constraint_error(self, X) -> float:
        """The largest constraint violation, relative (bars: |L - L0|/L0), 0 when met."""
        return 0.0

    def monitor_error(self, x, packed) -> float:
        """constraint_error during a relaxation (x flat, the driver's arrays): called once per chunk."""
        return self.constraint_error(x.reshape(-1, 3))

    def multiplier_fields(self, X, mu) -> dict:
        """Result fields of Newton's multipliers mu (equilibrium f + (dc/dx)^T mu = 0)."""
        return {}

    def multiplier_max_force(self, X, mu) -> float:
        """The largest member force (N) the multipliers carry (bar tensions), for the residual's scale."""
        return 0.0

    # -------------------------------------------------------------- failures
    def diagnose(self, X, X_start, packed) -> str | None:
        """What broke at the last finite state X of a diverged run (started at X_start; packed: the driver's
        arrays), or None."""
        return None

    def watch(self, X, X_start, packed, policy, stop=None, iteration=0) -> str | None:
        """Called after every chunk of a relaxation (and before its convergence, stall or cap is accepted: ``stop``
        is then that stop's kind) with the positions X (n, 3) at ``iteration``: a reason to stop it as diverged
        (e.g. a regularised film pinching), or None."""
        return None

    def compression_note(self) -> str | None:
        """A word on what this group pushes with (for 'no equilibrium holds it'), or None."""
        return None

    # -------------------------------------------------------------- misc
    def __repr__(self):
        return f"<{type(self).__name__}: {len(self)} {self.LABEL}{'s' if len(self) != 1 else ''}>"


# ---------------------------------------------------------------------- the kinds
class ForceGroup(Group):
    """Elements that put forces on the nodes (springs, films, folds, cables, elastic bars): reference forces, their
    Jacobian and the largest member force."""

    REQUIRES = ("forces_ref", "jacobian", "max_force_ref")

    @required
    def max_force_ref(self, X) -> float:
        """The largest member force (N) at X: the scale of the residual."""
        raise NotImplementedError


class ConstraintGroup(Group):
    """Equations c(x) = 0 held by multipliers (Newton's KKT rows) whose forces are members' (bars: their
    tensions).  Its own forces are its multipliers': ``forces_ref`` and ``jacobian`` are zero."""

    REQUIRES = (
        "constraint_values",
        "constraint_gradient",
        "constraint_hessian",
        "constraint_error",
    )

    def forces_ref(self, X) -> np.ndarray:
        return self.no_forces(X)

    def jacobian(self, X) -> sps.csr_matrix:
        return self.no_jacobian(X)

    @required
    def constraint_values(self, X) -> np.ndarray:
        """c(X) (k,): zero where the constraints are met."""
        raise NotImplementedError

    @required
    def constraint_gradient(self, X) -> sps.csr_matrix:
        """dc/dx (k x 3n)."""
        raise NotImplementedError

    @required
    def constraint_hessian(self, X, mu) -> sps.csr_matrix:
        """sum_k mu_k d^2 c_k / dx^2 (3n x 3n)."""
        raise NotImplementedError

    @required
    def constraint_error(self, X) -> float:
        """The largest constraint violation, relative (bars: |L - L0|/L0), 0 when met."""
        raise NotImplementedError


class ReactionGroup(ConstraintGroup):
    """Constraints whose multipliers are support reactions, not members' forces (nodes sliding on planes, lines,
    spheres and curves; a prescribed volume, whose multiplier is the pressure)."""


class ProjectionGroup(Group):
    """A transformation of the other groups' total force, with no forces of its own (the regularised film nodes:
    their force balance is the film's along the normal and the regularising springs' in the tangent plane); held
    to its numpy reference ``project_ref`` and its Jacobian."""

    REQUIRES = ("project_ref", "project_jacobian", "project_columns")

    def forces_ref(self, X) -> np.ndarray:
        raise NotImplementedError(
            f"element group {self.NAME!r} has no reference forces of its own: it projects "
            "the others' (project_ref, project_jacobian)"
        )

    @required
    def project_ref(self, X, f) -> np.ndarray:
        """The total force f (n, 3) at X as the relaxation sees it."""
        raise NotImplementedError

    @required
    def project_jacobian(self, X, f, J) -> sps.csr_matrix:
        """d/dx of :meth:`project_ref` given f and J = df/dx."""
        raise NotImplementedError

    @required
    def project_columns(self, X, B) -> sps.csr_matrix:
        """Columns B (3n x k) of forces linear in some unknowns (a multiplier's (dc/dx)^T), projected."""
        raise NotImplementedError


#: the kinds a group's class derives from (its ``kind()``)
KINDS = (ReactionGroup, ConstraintGroup, ProjectionGroup, ForceGroup)

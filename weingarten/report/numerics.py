"""Numerics of the generated closed forms: float64 against mpmath at 50 digits.

On ordinary inputs and near each form's singular or cancelling regime (kappa_I -> kappa_II, T^2 ->
2Sp, a -> 0, r -> 0 at large theta2, a needle triangle, ...).

For each point: the relative error of the float64 function (the generated numba code, evaluated
exactly as the solver evaluates it) against the same sympy expression evaluated by mpmath at 50
digits at the same (exactly converted) inputs, and the condition number cond = sum_i |x_i df/dx_i|
/ |f| of the mathematical function there, so that an error of order cond x 1e-16 is the input's own
sensitivity (no formula does better) while an error far above it is the formula's rounding (a
rearrangement can do better).
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import sympy as sp

from weingarten import closed_forms as cfm

EPS = float(np.finfo(float).eps)


def _points(name, args):
    """Return the (label, {arg name: value}) points for a closed form.

    Ordinary, scaled and near its singular regimes.
    """
    import zlib

    rng = np.random.default_rng(zlib.crc32(name.encode()))
    base = {a: float(v) for a, v in zip(args, rng.uniform(0.5, 2.0, len(args)))}
    for x12, x11, x22 in (
        ("a12", "a11", "a22"),
        ("A12", "A11", "A22"),
    ):  # positive-definite metrics
        if x12 in base:
            base[x12] = 0.3 * math.sqrt(base[x11] * base[x22])
    if name.startswith("free_edge"):  # its domain: T < 0, S > 0, p < 0, rho >= r0 > 0
        base.update(T=-base["T"], p=-base["p"], rho=base["r0"] + base["rho"])
    if name.startswith("arch_"):  # N segments: a count, 2 or more
        base["N"] = 10.0
    pts = [("ordinary", dict(base))]
    # dimensionless inputs (ring indices, mu, angles) do not scale with the lengths and forces
    fixed = {"ring_radius": ("s", "J", "mu"), "ring_mu": ("h", "rho"), "rhombi_mu": ("h",)}.get(
        name, ("N",) if name.startswith("arch_") else ()
    )
    for s in (1e-6, 1e6):
        pts.append(
            (
                f"all inputs x {s:g}" if not fixed else f"lengths x {s:g}",
                {a: v if a in fixed else v * s for a, v in base.items()},
            )
        )
    b = dict(base)
    if name in ("linear_weingarten_kappa_II", "linear_weingarten_a11", "linear_weingarten_a22"):
        T, S, p = 3.0, 1.0, 1.0  # 2S k^2 + 2T k + p = 0 at the umbilic kI = kII
        root = (-T + math.sqrt(T * T - 2 * S * p)) / (2 * S)
        for e in (1e-4, 1e-8):
            pts.append(
                (
                    f"umbilic kI = kII (1 + {e:g})",
                    {**b, "kappa_I": root * (1 + e), "T": T, "S": S, "p": p},
                )
            )
        pts.append(
            (
                "pole 2S kI + T -> 0 (1e-8)",
                {**b, "kappa_I": -T / (2 * S) * (1 + 1e-8), "T": T, "S": S, "p": p},
            )
        )
    if name in ("linear_weingarten_P", "linear_weingarten_diagonal_constant"):
        for e in (1e-4, 1e-8):
            S, p = 1.3, 0.7
            pts.append(
                (
                    f"T^2 = 2Sp (1 + {e:g})",
                    {**b, "T": math.sqrt(2 * S * p * (1 + e)), "S": S, "p": p},
                )
            )
    if name in ("zero_length_spring_stress", "stress_mean_product"):
        for e in (1e-6, 1e-10):
            pts.append(
                (
                    f"a = a11 a22 - a12^2 -> 0 ({e:g})",
                    {**b, "a11": 1.0, "a22": 1.0, "a12": math.sqrt(1 - e)},
                )
            )
    if name in ("radial_position", "radial_radius"):
        pts.append(("theta2 = 300 (cosh ~ 1e130)", {**b, "theta2": 300.0}))
        pts.append(
            ("W = -U, theta2 = 30: r = U exp(-30)", {**b, "U": 1.0, "W": -1.0, "theta2": 30.0})
        )
    if name == "radial_D":
        pts.append(
            (
                "U^2 = V^2 + W^2 (1 + 1e-10): D -> 0",
                {"U": math.sqrt(2.0 * (1 + 1e-10)), "V": 1.0, "W": 1.0},
            )
        )
    if name == "soap_T":
        pts.append(
            ("T0 + w (z - z0) = 1e-10 T0", {"z": -1.0 + 1e-10, "T0": 1.0, "w": 1.0, "z0": 0.0})
        )
    if name == "sphere_pressure":
        pts.append(("R T = S (1 + 1e-10)", {"R": 1.0, "T": 1.0 + 1e-10, "S": 1.0}))
    if name in ("appD_principal_stresses",):
        pts.append(
            (
                "T + S kappa = 1e-10",
                {"kappa_I": -1.0 + 1e-10, "kappa_II": -1.0 + 1e-10, "T": 1.0, "S": 1.0},
            )
        )
    if name == "linear_weingarten_residual":
        pts.append(
            (
                "2TH + 2SK + p = 1e-10 (on the surface)",
                {"H": -1.0, "K": 1.0, "T": 1.0, "S": 0.5, "p": 1.0 + 1e-10},
            )
        )
    if name.startswith("free_edge"):
        for e in (1e-6, 1e-10):
            pts.append((f"at the free edge: rho = r0 (1 + {e:g})", {**b, "rho": b["r0"] * (1 + e)}))
    if name in ("ring_mu", "rhombi_mu"):
        pts.append(("fine rings: h = 1e-6 (1 - cos h ~ 5e-13)", {**b, "h": 1e-6}))
    if name == "ring_radius":
        pts.append(("mu J = 1e-8: nearly linear radii", {**b, "mu": 1e-8 / b["J"]}))
    if name.startswith("arch_"):
        pts.append(("N = 2: one interior node", {**b, "N": 2.0}))
        pts.append(("N = 1e8: sqrt(N^2 - 1) ~ N", {**b, "N": 1e8}))
    if name == "triangle_area_gradient":
        pts.append(
            (
                "needle triangle (aspect 1e8)",
                {
                    "xi": 0.0,
                    "yi": 0.0,
                    "zi": 0.0,
                    "xj": 1.0,
                    "yj": 0.0,
                    "zj": 0.0,
                    "xk": 0.5,
                    "yk": 1e-8,
                    "zk": 0.0,
                },
            )
        )
    return pts


def accuracy(dps: int = 50) -> list[dict]:
    """Return one record per (closed form, point, output): float64 against mpmath.

    Each generated closed form (as the solver evaluates it) at its points (ordinary, inputs scaled
    by 1e-6 and 1e6, near its singular or cancelling regimes), against the same sympy expression
    evaluated by mpmath at the same (exactly converted) inputs; cond = sum_i |x_i df/dx_i| / |f|
    from the expression's derivatives.

    Parameters
    ----------
    dps : int, default 50
        The working digits of mpmath.

    Returns
    -------
    list of dict
        ``form``, ``point`` (its label), ``output`` (the index of the form's output), ``float64``,
        ``mpmath``, ``error`` (relative), ``condition`` and ``error_over_cond_eps``; a point where
        float64 raised, or whose value is complex or beyond float64's range, has ``error`` inf or
        None and a ``note``.

    Examples
    --------
    >>> from weingarten.report.numerics import accuracy
    >>> # skipped: about a minute (every closed form at every point, mpmath at 50 digits)
    >>> rows = accuracy()  # doctest: +SKIP
    >>> sorted(rows[0])  # doctest: +SKIP
    ['condition', 'error', 'error_over_cond_eps', 'float64', 'form', 'mpmath', 'output', 'point']
    """
    # the derivations import sympy (0.3-0.5 s): loaded when the accuracy is measured
    from derivations.export import closed_forms

    out = []
    for cf in closed_forms():
        fn = getattr(cfm, cf.name)
        names = list(cf.arg_names)
        exprs = [sp.sympify(e) for e in cf.exprs]
        f_mp = sp.lambdify(cf.args, exprs, modules="mpmath")
        grads = sp.lambdify(
            cf.args, [[sp.diff(e, a) for a in cf.args] for e in exprs], modules="mpmath"
        )
        for label, pt in _points(cf.name, names):
            vals = [pt[a] for a in names]
            try:
                got = fn(*vals)
            except (ZeroDivisionError, OverflowError, ValueError) as exc:
                out.append(
                    {
                        "form": cf.name,
                        "point": label,
                        "output": 0,
                        "error": float("inf"),
                        "note": f"float64 raised {type(exc).__name__}",
                    }
                )
                continue
            got = list(got) if isinstance(got, tuple) else [got]
            with mp.workdps(dps):
                xs = [mp.mpf(v) for v in vals]
                ref = f_mp(*xs)
                G = grads(*xs)
                for k, (g64, r) in enumerate(zip(got, ref)):
                    if isinstance(r, mp.mpc) and abs(mp.im(r)) > 0:
                        out.append(
                            {
                                "form": cf.name,
                                "point": label,
                                "output": k,
                                "float64": float(g64),
                                "mpmath": float("nan"),
                                "error": None,
                                "condition": None,
                                "error_over_cond_eps": None,
                                "note": "outside the domain (complex value)",
                            }
                        )
                        continue
                    r = mp.mpf(mp.re(r))
                    scale = abs(r)
                    if scale > np.finfo(float).max:
                        out.append(
                            {
                                "form": cf.name,
                                "point": label,
                                "output": k,
                                "float64": float(g64),
                                "mpmath": float("inf"),
                                "error": None,
                                "condition": None,
                                "error_over_cond_eps": None,
                                "note": "the value exceeds float64's range",
                            }
                        )
                        continue
                    err = abs(mp.mpf(g64) - r) / scale if scale != 0 else abs(mp.mpf(g64))
                    cond = (
                        (mp.fsum(abs(x * d) for x, d in zip(xs, G[k])) / scale)
                        if scale != 0
                        else mp.inf
                    )
                    out.append(
                        {
                            "form": cf.name,
                            "point": label,
                            "output": k,
                            "float64": float(g64),
                            "mpmath": float(r),
                            "error": float(err),
                            "condition": float(cond),
                            "error_over_cond_eps": float(err / (cond * EPS))
                            if cond not in (0, mp.inf)
                            else None,
                        }
                    )
    return out


def printed_arrangements() -> list[dict]:
    """Return the two printed arrangements that lose more than their conditioning.

    Each against the generated one at the point that shows the loss (mpmath at 50 digits as the
    reference): a_22 of (3) at inputs x 1e6, and r of (8), U cosh t + W sinh t, at W = -U, t = 30
    (r = U e^-30: the printed sum cancels to its last digit).

    Returns
    -------
    list of dict
        ``form``, ``printed``, ``point``, ``printed_error``, ``generated_error`` (relative) and the
        ``claim`` proving the rearrangement; for a_22 also ``condition`` and
        ``printed_over_cond_eps``.

    Examples
    --------
    >>> from weingarten.report.numerics import printed_arrangements
    >>> a22, r = printed_arrangements()
    >>> a22["form"], bool(a22["printed_error"] > 1e-12 > a22["generated_error"])
    ('linear_weingarten_a22', True)
    >>> r["claim"], r["printed_error"], bool(r["generated_error"] < 1e-15)
    ('unloaded-radial-stable-form', 1.0, True)
    """
    out = []
    kI, T, S, p, L = 1.2e6, 0.9e6, 1.7e6, 1.1e6, 1.4e6
    kII = -(T * kI + p) / (2 * S * kI + T)
    printed = L / ((2 * S * kII + T) * (kI - kII))
    with mp.workdps(50):
        K, Tm, Sm, Pm, Lm = (mp.mpf(v) for v in (kI, T, S, p, L))
        ref = (
            Lm
            * (2 * Sm * K + Tm) ** 2
            / ((Tm**2 - 2 * Sm * Pm) * (2 * Sm * K**2 + 2 * Tm * K + Pm))
        )
        e_p = float(abs(printed - ref) / abs(ref))
        e_g = float(abs(cfm.linear_weingarten_a22(kI, T, S, p, L) - ref) / abs(ref))

        def a22(*v):
            K, Tm, Sm, Pm, Lm = v
            return (
                Lm
                * (2 * Sm * K + Tm) ** 2
                / ((Tm**2 - 2 * Sm * Pm) * (2 * Sm * K**2 + 2 * Tm * K + Pm))
            )

        xs = [mp.mpf(v) for v in (kI, T, S, p, L)]
        cond = float(
            mp.fsum(
                abs(x * mp.diff(lambda t, i=i: a22(*(xs[:i] + [t] + xs[i + 1 :])), x))
                for i, x in enumerate(xs)
            )
            / abs(ref)
        )
    out.append(
        {
            "form": "linear_weingarten_a22",
            "printed": "a_22 of (3)",
            "point": "inputs x 1e6",
            "printed_error": e_p,
            "generated_error": e_g,
            "condition": cond,
            "printed_over_cond_eps": e_p / (cond * EPS),
            "claim": "LW-a11-a22-stable",
        }
    )
    U, W, t = 1.0, -1.0, 30.0
    with mp.workdps(50):
        ref = mp.mpf(U) * mp.cosh(t) + mp.mpf(W) * mp.sinh(t)
        e_p = float(abs(U * np.cosh(t) + W * np.sinh(t) - ref) / abs(ref))
        e_g = float(abs(cfm.radial_radius(t, U, W) - ref) / abs(ref))
    out.append(
        {
            "form": "radial_radius",
            "printed": "r of (8)",
            "point": "W = -U, theta2 = 30 (exact inputs)",
            "printed_error": e_p,
            "generated_error": e_g,
            "claim": "unloaded-radial-stable-form",
        }
    )
    return out

r"""The measured fields a scene or a result carries, with what each is and its SI unit.

The colour bars of the pictures and the field names of output files read from here.  Lengths in m,
stresses (membrane forces per length) in N/m, pressures and loads per area in N/m^2, curvatures in
1/m.  A net's metric a_ab = r_,a . r_,b is per unit step of the net's coordinates (one spring), so
in m^2.  :data:`FIELDS` maps each name to (what it is, in matplotlib's mathtext; unit).

Examples
--------
>>> from weingarten import fields
>>> print(fields.label("sigma_II"))
minor principal stress $\sigma_{II}$ (N/m)
>>> fields.FIELDS["H"]
('mean curvature $H$', '1/m')
"""

from __future__ import annotations

# name: (what it is, in matplotlib's mathtext, unit)
FIELDS = {
    "error": ("distance to the continuum solution", "m"),
    "a12": ("metric $a_{12}$ of the net", "m$^2$"),
    "D": ("$D = (a_{11} - a_{22})/2$ of (9)", "m$^2$"),
    "a11_minus_a22": ("$a_{11} - a_{22}$ of the principal net", "m$^2$"),
    "H": ("mean curvature $H$", "1/m"),
    "K": ("Gaussian curvature $K$", "1/m$^2$"),
    "T": ("film stress $T$ (negative: compression)", "N/m"),
    "sigma_I": ("major principal stress $\\sigma_I$", "N/m"),
    "sigma_II": ("minor principal stress $\\sigma_{II}$", "N/m"),
    "M": ("mean stress $M = (\\sigma_I + \\sigma_{II})/2$", "N/m"),
    "P": ("stress product $P = \\sigma_I\\,\\sigma_{II}$", "N$^2$/m$^2$"),
    "residual": ("out-of-balance force at the node", "N"),
    "residual_2TH_wnk": (
        "residual $2TH - w\\,\\mathbf{n}\\cdot\\mathbf{k}$ of the soap film's own weight",
        "N/m$^2$",
    ),
    "residual_D4": ("residual $2TH + 2SK + p$ of (D4)", "N/m$^2$"),
    "radius_error": ("radius minus the sphere's $R$", "m"),
    "radius": ("distance from the axis", "m"),
    "patch_dP": ("$|P_{after}/P_{before} - 1|$ per patch", "1"),
    "z": ("height $z$", "m"),
    "p": ("fill pressure $p(z)$ (negative: pushes up)", "N/m$^2$"),
    "misalignment": (
        "angle between the principal stress and principal curvature directions",
        "degrees",
    ),
    "tau_g": ("geodesic torsion $\\tau_g = b_{12}/\\sqrt{a_{11}a_{22}}$", "1/m"),
}


def label(name: str) -> str:
    """Return the colour-bar label of a field: what it is and its unit.

    Parameters
    ----------
    name : str
        The field's name, a key of :data:`FIELDS`.

    Returns
    -------
    str
        ``"<what it is> (<unit>)"``, with ``(dimensionless)`` for a unit of ``"1"``.

    Raises
    ------
    KeyError
        For a field nobody described (the tests hold every scene's fields to this table).

    Examples
    --------
    >>> from weingarten.fields import label
    >>> label("residual")
    'out-of-balance force at the node (N)'
    >>> label("patch_dP")
    '$|P_{after}/P_{before} - 1|$ per patch (dimensionless)'
    """
    what, unit = FIELDS[name]
    return f"{what} ({unit})" if unit != "1" else f"{what} (dimensionless)"

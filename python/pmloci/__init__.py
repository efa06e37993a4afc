"""pmloci: singularity analysis of parallel manipulators with five-bar legs (Monsarrat 2001).

The library, not the command line: mechanisms, inverse kinematics, Jacobians and dexterity
vectorised over (N, 6) pose arrays, the Type II loci (generated kernels or exact derivation),
exact classification of the actuated lines, workspaces V1/V2, sections and stiffness.

Units: every length and angle is in ``units`` (default: the mechanism file's units, e.g.
``("mm", "deg")``); give ``units="m,rad"`` (or a tuple) to override. Poses are rows
``[x, y, z, phi, theta, psi]`` with the standard Euler angles of eq. (1.1) (``euler="modified"``:
eq. (3.17)). Errors are Python exceptions carrying the C++ messages: ``MechanismFileError``
(a ``ValueError``) for a bad file, ``ValueError`` for bad input, ``RuntimeError`` otherwise.

From the build tree: ``PYTHONPATH=<build>/python /usr/bin/python3 -c "import pmloci"``.
"""
import json as _json
from fractions import Fraction as _Fraction

from ._pmloci import (  # noqa: F401
    __version__,
    Mechanism,
    MechanismFileError,
    Type2Locus,
    XyzPolynomial,
    classify,
    conic_5a,
    data_dir,
    ik,
    jacobians,
    load_locus_table,
    load_mechanism,
    parse_mechanism,
    sections,
    shell_section,
    stiffness,
    type2_locus,
    workspace_v1,
    workspace_v2,
)
from . import _pmloci


def mechanism_from_dict(d, origin="<dict>"):
    """A mechanism from a dict of the pmloci-mechanism/1 JSON form (data/README.md).

    Validated as a file is; errors name ``origin`` and the JSON path."""
    return parse_mechanism(_json.dumps(d), origin)


def dexterity(mechanism, poses, units=None, euler="standard", characteristic_length=None):
    """Dexterity index sigma_min/sigma_max of J_h = [J_p, J_omega/L] (section 3.5) at every row
    of an (N, 6) pose array; NaN where unreachable. ``characteristic_length`` L in the length
    unit (default: the file's)."""
    return jacobians(mechanism, poses, units, euler, characteristic_length)["dexterity"]


class DerivedLocus(dict):
    """The exact Type II locus of one actuation case, from :func:`derive`: a dict with
    ``exponents`` ((K, 9) ints of x, y, z, cphi, sphi, ctheta, stheta, cpsi, spsi),
    ``coefficients`` (K exact ``Fraction``s), ``values`` (their doubles), ``content_factors``
    (factors free of x, y, z, with multiplicities), ``primitive_irreducible`` and its
    ``certificate``, ``text`` (the polynomial). Lengths in metres."""

    def locus(self):
        """The fast evaluator (:class:`Type2Locus`) of this table."""
        rationals = [f"{c.numerator}/{c.denominator}" for c in self["coefficients"]]
        return _pmloci._type2_locus_from_table(
            self["case"], [list(map(int, e)) for e in self["exponents"]], rationals,
            [float(v) for v in self["values"]])

    def evaluate(self, x, y, z, phi, theta, psi):
        """Exact value at rational arguments: x, y, z in metres and the (cos, sin) of the
        standard Euler angles given as ``(c, s)`` pairs of Fractions for phi, theta, psi."""
        args = [_Fraction(x), _Fraction(y), _Fraction(z), *map(_Fraction, phi),
                *map(_Fraction, theta), *map(_Fraction, psi)]
        total = _Fraction(0)
        for e, c in zip(self["exponents"], self["coefficients"]):
            term = c
            for a, k in zip(args, e):
                if k:
                    term *= a ** int(k)
            total += term
        return total


def derive(mechanism):
    """Exact Type II loci of both actuation cases for this mechanism's geometry (eqs. (4.5),
    (4.30); `pmloci derive`): ``{"case1": DerivedLocus, "case2": DerivedLocus}`` with exact
    rational coefficients as ``fractions.Fraction`` (lengths in metres)."""
    return {k: DerivedLocus(v) for k, v in _pmloci._derive(mechanism).items()}


def data_path(relative):
    """A file of the bundled data (e.g. ``"mechanisms/prototype_table_3_1.json"``)."""
    import os
    return os.path.join(data_dir(), relative)

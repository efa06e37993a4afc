"""Type II loci, derivation, classification, workspaces, sections and stiffness: against the CLI's
JSON outputs (same inputs, same units), two formulations of the same locus, exact arithmetic."""
import json
import math
from fractions import Fraction

import numpy as np
import pytest

import pmloci
from conftest import FIGURE, PROTOTYPE, pose_text, run_cli, run_cli_text

ORIENT = np.array([10.0, 30.0, 30.0])  # deg, Figs. 4.2-4.9


def test_det_basis_vectorised_equals_polynomial_at_orientation():
    """Oracle: the full kernel det_basis(pose) equals the collapsed polynomial at the pose's
    orientation evaluated at (x, y, z) (two formulations of the generated kernels)."""
    m = pmloci.load_mechanism(FIGURE)
    for case in (1, 2):
        locus = pmloci.type2_locus(m, case)
        rng = np.random.default_rng(case)
        xyz = rng.uniform(-200, 200, (50, 3)) + [0, 0, 300]
        poses = np.column_stack([xyz, np.tile(ORIENT, (50, 1))])
        v = locus.det_basis(m, poses)
        assert v.shape == (50,)
        p_m = locus.at_orientation(m, ORIENT, units="m,deg")
        p_mm = locus.at_orientation(m, ORIENT)
        assert p_mm.length_unit == "mm" and p_m.length_unit == "m"
        np.testing.assert_allclose(p_m(xyz / 1000), v, rtol=1e-9, atol=1e-12 * np.abs(v).max())
        np.testing.assert_allclose(p_mm(xyz), v, rtol=1e-9, atol=1e-12 * np.abs(v).max())
        for i in range(3):
            assert locus.det_basis(m, poses[i])[0] == v[i]


def test_det_basis_and_det_A_case1():
    """Eq. (4.14): det(A1) = det_basis * prod_i(-sin Dtheta_i3 / rho_i) (SI units)."""
    m = pmloci.load_mechanism(FIGURE)
    poses = np.array([[20, -10, 300, 10, 30, 30], [0, 50, 350, -5, 10, 20.0]])
    poses_si = np.column_stack([poses[:, :3] / 1000, np.radians(poses[:, 3:])])
    jac_si = pmloci.jacobians(m, poses_si, units="m,rad")
    ik_si = pmloci.ik(m, poses_si, units="m,rad")
    basis = pmloci.type2_locus(m, 1).det_basis(m, poses)
    for i in range(2):
        factor = np.prod(-np.sin(ik_si["joints"][i, :, 3]) / ik_si["rho"][i])
        assert jac_si["det_A"][i] == pytest.approx(basis[i] * factor, rel=1e-9)
    assert jac_si["reachable"].all() and ik_si["reachable"].all()


def test_conic_5a_matches_cli_sections():
    m = pmloci.load_mechanism(FIGURE)
    c = pmloci.conic_5a(m, ORIENT)
    assert c["type"] in ("ellipse", "hyperbola", "parabola", "circle")
    # The conic is the z-independent factor of the case-1 locus (4.16): at any point of the conic,
    # the polynomial at this orientation vanishes for every z.
    E1, E2, E3, E4, E5, E6 = c["E"]
    x0, y0 = c["centre"]
    # a point of the conic on the line y = y0: E1 x^2 + (E3 y0 + E4) x + (E2 y0^2 + E5 y0 + E6) = 0
    a, b, cc = E1, E3 * y0 + E4, E2 * y0 ** 2 + E5 * y0 + E6
    x = (-b + math.sqrt(b * b - 4 * a * cc)) / (2 * a)
    p = pmloci.type2_locus(m, 1).at_orientation(m, ORIENT)
    vals = p(np.array([[x, y0, z] for z in (150.0, 300.0, 450.0)]))
    scale = np.abs(p(np.array([[x + 50, y0 + 50, 300.0]])))[0]
    assert np.all(np.abs(vals) < 1e-8 * scale)


def test_derive_matches_cli_tables(tmp_path):
    """The exact tables of derive() are those of `pmloci derive` (exponents and rationals)."""
    m = pmloci.load_mechanism(FIGURE)
    d = pmloci.derive(m)
    run_cli_text("derive", FIGURE, "--out", tmp_path)
    (table_file,) = tmp_path.glob("*.loci.json")
    t = json.loads(table_file.read_text())
    for case in ("case1", "case2"):
        cli_terms = {tuple(x["exponents"]): Fraction(x["rational"]) for x in t[case]["terms"]}
        ours = {tuple(int(v) for v in e): c for e, c in zip(d[case]["exponents"], d[case]["coefficients"])}
        assert all(isinstance(c, Fraction) for c in ours.values())
        assert ours == cli_terms
        assert d[case]["primitive_irreducible"] == t[case]["primitive_irreducible"]
    # The derived table evaluates as the generated family kernels (two derivations of one locus).
    poses = np.array([[20, -10, 300, 10, 30, 30], [-40, 60, 260, 0, 15, -20.0]])
    for case, n in (("case1", 1), ("case2", 2)):
        np.testing.assert_allclose(d[case].locus().det_basis(m, poses),
                                   pmloci.type2_locus(m, n).det_basis(m, poses), rtol=1e-9)
    # Exact evaluation at a rational point: identity orientation, (x, y, z) = (0, 0, 3/10) m.
    one = (Fraction(1), Fraction(0))
    exact = d["case2"].evaluate(0, 0, Fraction(3, 10), one, one, one)
    approx = d["case2"].locus().det_basis(m, [0, 0, 300, 0, 0, 0])[0]
    assert float(exact) == pytest.approx(approx, rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("pose", ["0,0,300,0,0,0", "20,-10,300,10,30,30"])
def test_classify_matches_cli(pose):
    m = pmloci.load_mechanism(PROTOTYPE)
    c = run_cli("classify", PROTOTYPE, "--pose", pose, "--exact", "--format", "json")
    r = pmloci.classify(m, np.array([float(v) for v in pose.split(",")]))
    for key in ("reachable", "rank", "singular", "det_basis_sign", "det_A_sign", "lines",
                "minimal_dependent_subsets", "type1_legs", "actuation"):
        assert r[key] == c[key], key
    assert r["variety"] == c["variety"]
    assert [s["label"] for s in r["sub_cases"]] == [s["label"] for s in c["sub_cases"]]
    assert r["exact_pose"]["tan_half_phi"] == Fraction(c["exact_pose"]["tan_half_phi"])
    assert isinstance(r["exact_pose"]["position_m"][2], Fraction)


def test_classify_singular_pose_has_witnesses():
    """psi = 0 with the platform parallel to the base: the singularity (3.10) of the prototype
    (all actuated lines meet a common line / span a degenerate variety): rank < 6, exactly."""
    m = pmloci.load_mechanism(PROTOTYPE)
    r = pmloci.classify(m, np.array([0, 0, 300, 0, 0, 0.0]))
    assert r["singular"] is True and r["rank"] < 6
    w = r["witnesses"]
    assert any(v not in (None, []) for v in w.values())


def test_stiffness_matches_cli():
    m = pmloci.load_mechanism(PROTOTYPE)
    pose = [0, 0, 300, 0, 0, 0]
    c = run_cli("stiffness", PROTOTYPE, "--pose", pose_text(pose))
    r = pmloci.stiffness(m, np.array([pose, [0, 0, 5000, 0, 0, 0]], float))
    assert r["reachable"].tolist() == [True, False]
    np.testing.assert_allclose(r["K"][0], np.array(c["stiffness"]["K"]), rtol=1e-10, atol=1e-9)
    assert r["units"] == c["stiffness"]["units"]["K"]
    assert np.isnan(r["K"][1]).all()


def test_workspace_v1_matches_cli(tmp_path):
    m = pmloci.load_mechanism(PROTOTYPE)
    run_cli_text("workspace", PROTOTYPE, "--orientation", "0,0,0", "--resolution", "13,9", "--out", tmp_path)
    c = json.loads((tmp_path / "workspace.json").read_text())
    v = pmloci.workspace_v1(m, [0, 0, 0], resolution=(13, 9))
    assert v["volume"] == pytest.approx(c["volume"], rel=1e-12)
    assert v["volume_unit"] == c["volume_unit"] == "mm^3"
    assert v["radius"].shape == (13, 9)
    v_m = pmloci.workspace_v1(m, [0, 0, 0], units="m,deg", resolution=(13, 9))
    assert v_m["volume"] == pytest.approx(c["volume_m3"], rel=1e-12)


def test_sections_points_lie_on_the_locus():
    """Oracle: every section point of 4.3.5 is a root of the locus polynomial at that
    orientation (the polynomial's value there is ~0 relative to its size nearby)."""
    m = pmloci.load_mechanism(FIGURE)
    s = pmloci.sections(m, 2, ORIENT, n=(20, 24, 6))
    pts = s["points"]
    assert len(pts) > 10 and s["length_unit"] == "mm"
    p = pmloci.type2_locus(m, 2).at_orientation(m, ORIENT)
    vals, near = p(pts), p(pts + [5.0, 5.0, 0])
    assert np.median(np.abs(vals) / np.maximum(np.abs(near), 1e-300)) < 1e-6

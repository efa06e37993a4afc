"""Mechanisms, IK, Jacobians and dexterity: against `pmloci ik` / `pmloci jacobian` JSON (same
poses, same units), vectorised against one-pose calls, and across unit systems."""
import json
import math

import numpy as np
import pytest

import pmloci
from conftest import FIGURE, PROTOTYPE, data, pose_text, run_cli


def test_load_and_dict_agree():
    m = pmloci.load_mechanism(PROTOTYPE)
    with open(PROTOTYPE) as f:
        d = json.load(f)
    m2 = pmloci.mechanism_from_dict(d)
    assert m.to_json() == m2.to_json()
    assert m.units == ("mm", "deg")
    assert m.actuated == ["theta_12", "theta_22", "theta_32", "theta_13", "theta_23", "theta_33"]
    assert m.legs == 3


def test_bad_file_raises_with_json_path():
    with open(PROTOTYPE) as f:
        d = json.load(f)
    d["legs"][1]["l5"] = -1
    with pytest.raises(pmloci.MechanismFileError) as e:
        pmloci.mechanism_from_dict(d, origin="bad.json")
    assert "bad.json" in str(e.value) and "/legs/1/l5" in str(e.value)
    with pytest.raises(pmloci.MechanismFileError) as e:
        pmloci.load_mechanism("/nonexistent/m.json")
    assert "/nonexistent/m.json" in str(e.value)
    assert issubclass(pmloci.MechanismFileError, ValueError)


def test_bad_arrays_and_units_raise():
    m = pmloci.load_mechanism(PROTOTYPE)
    with pytest.raises(ValueError, match=r"\(N, 6\)"):
        pmloci.ik(m, np.zeros((3, 5)))
    with pytest.raises(ValueError, match="finite"):
        pmloci.ik(m, [[0, 0, math.nan, 0, 0, 0]])
    with pytest.raises(ValueError, match="mm|m"):
        pmloci.ik(m, [[0, 0, 300, 0, 0, 0]], units="inch,deg")


def test_ik_matches_cli(poses_mm_deg, tmp_path):
    m = pmloci.load_mechanism(PROTOTYPE)
    csv = tmp_path / "poses.csv"
    csv.write_text("x,y,z,phi,theta,psi\n" + "\n".join(pose_text(r) for r in poses_mm_deg) + "\n")
    cli = run_cli("ik", PROTOTYPE, "--poses", csv, "--units", "mm,deg", "--format", "json")["poses"]
    r = pmloci.ik(m, poses_mm_deg)
    assert len(cli) == len(poses_mm_deg)
    assert not r["reachable"][1] and r["failed_leg"][1] >= 1
    for i, c in enumerate(cli):
        assert bool(r["reachable"][i]) == c["reachable"]
        assert r["reason"][i] == c["reason"]
        if c["reachable"]:
            np.testing.assert_allclose(r["actuated"][i], c["actuated"], rtol=1e-12, atol=1e-9)
            for leg, cl in enumerate(c["legs"]):
                np.testing.assert_allclose(r["leg_length"][i, leg], cl["M"], rtol=1e-12)
                for k, name in enumerate(r["joint_names"]):
                    assert r["joints"][i, leg, k] == pytest.approx(cl[name], rel=1e-12, abs=1e-9)
        else:
            assert c["failed_leg"] == r["failed_leg"][i]
            assert np.all(np.isnan(r["actuated"][i]))


@pytest.mark.parametrize("units", ["mm,deg", "m,rad"])
def test_jacobians_match_cli(units):
    m = pmloci.load_mechanism(FIGURE)
    pose_mm = np.array([20.0, -10.0, 300.0, 10.0, 30.0, 30.0])
    if units == "m,rad":
        pose = np.concatenate([pose_mm[:3] / 1000, np.radians(pose_mm[3:])])
    else:
        pose = pose_mm
    c = run_cli("jacobian", FIGURE, "--pose", pose_text(pose), "--units", units, "--format", "json")
    p = c["poses"][0]
    r = pmloci.jacobians(m, pose[None, :], units=units)
    assert r["reachable"][0]
    for key in ("det_A", "det_B", "det_J", "dexterity"):
        assert r[key][0] == pytest.approx(p[key], rel=1e-10), key
        if key != "dexterity":
            assert r["units"][key] == c["matrix_units"][key]
    np.testing.assert_allclose(r["J"][0], np.array(p["J"]), rtol=1e-10, atol=1e-12 * np.abs(p["J"]).max())
    assert r["rows"] == p["rows"]


def test_units_are_consistent():
    """The same poses in mm/deg and m/rad: angles and det J convert by the unit factors."""
    m = pmloci.load_mechanism(PROTOTYPE)
    mmdeg = np.array([[10.0, 20.0, 300.0, 5.0, -10.0, 15.0], [0, 0, 250, 0, 0, 20]])
    mrad = np.column_stack([mmdeg[:, :3] / 1000, np.radians(mmdeg[:, 3:])])
    a = pmloci.jacobians(m, mmdeg)
    b = pmloci.jacobians(m, mrad, units=("m", "rad"))
    np.testing.assert_allclose(a["dexterity"], b["dexterity"], rtol=1e-12)
    # J columns vx..vz are [angle/length]: deg/mm = (180/pi) / 1000 rad/m
    np.testing.assert_allclose(a["J"][:, :, :3], b["J"][:, :, :3] * (180 / math.pi) / 1000, rtol=1e-10)
    np.testing.assert_allclose(a["J"][:, :, 3:], b["J"][:, :, 3:], rtol=1e-10)
    ia, ib = pmloci.ik(m, mmdeg), pmloci.ik(m, mrad, units="m,rad")
    np.testing.assert_allclose(np.radians(ia["actuated"]), ib["actuated"], rtol=1e-12)


def test_vectorised_equals_scalar(poses_mm_deg):
    m = pmloci.load_mechanism(PROTOTYPE)
    v = pmloci.jacobians(m, poses_mm_deg)
    for i, row in enumerate(poses_mm_deg):
        s = pmloci.jacobians(m, row)  # one (6,) pose
        for key in ("det_A", "det_B", "det_J", "dexterity"):
            np.testing.assert_array_equal(s[key][0], v[key][i])
        np.testing.assert_array_equal(s["J"][0], v["J"][i])
    np.testing.assert_array_equal(pmloci.dexterity(m, poses_mm_deg), v["dexterity"])


def test_dexterity_characteristic_length():
    """dexterity with L given explicitly equals the file's default when L is the file's."""
    m = pmloci.load_mechanism(PROTOTYPE)
    pose = np.array([[0, 0, 300, 10, 5, 0]])
    L = m.characteristic_length()
    assert pmloci.dexterity(m, pose, characteristic_length=L)[0] == pmloci.dexterity(m, pose)[0]
    assert pmloci.dexterity(m, pose, characteristic_length=2 * L)[0] != pmloci.dexterity(m, pose)[0]


def test_six_actuated_required():
    with open(PROTOTYPE) as f:
        d = json.load(f)
    m = pmloci.mechanism_from_dict(d).with_actuation("theta2")
    with pytest.raises(ValueError, match="6"):
        pmloci.jacobians(m, [[0, 0, 300, 0, 0, 0]])


def test_data_dir_holds_the_mechanisms():
    assert pmloci.load_mechanism(pmloci.data_path("mechanisms/prototype_table_3_1.json")).name

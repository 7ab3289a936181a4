"""Dynamics on numpy in Pinocchio's order, against the committed Pinocchio 4.1 fixtures
(tests/fixtures/pinocchio_a1.json, pinocchio_derivatives.json; written in URDF order and
mapped here by joint name, so this test needs no Pinocchio)."""

import json

import numpy as np
import pytest

import lunar_leap
from conftest import FIXTURES, ROOT

TOL = 1e-9


def rel(ours, pin):
    pin = np.asarray(pin)
    return np.linalg.norm(ours - pin) / max(np.linalg.norm(pin), 1e-300)


def maps(model, urdf_names):
    """Index maps from the fixture's URDF order into the model's (Pinocchio's) order."""
    perm = [urdf_names.index(n) for n in model.joint_names]
    q_of = list(range(7)) + [7 + p for p in perm]
    v_of = list(range(6)) + [6 + p for p in perm]
    return np.array(q_of), np.array(v_of)


@pytest.fixture(scope="module")
def a1():
    fx = json.loads((FIXTURES / "pinocchio_a1.json").read_text())
    m = lunar_leap.Model(str(ROOT / fx["urdf"]))
    m.gravity = fx["gravity"]
    return m, fx


def test_a1_joint_order_is_pinocchios(a1):
    m, _ = a1
    legs = [n.split("_")[0] for n in m.joint_names]
    assert legs == [leg for leg in ["FL", "FR", "RL", "RR"] for _ in range(3)]
    assert (m.nq, m.nv) == (19, 18)


def test_a1_equals_pinocchio(a1, capsys):
    m, fx = a1
    qi, vi = maps(m, fx["joint_names"])
    worst = {}
    for s in fx["states"]:
        q, v = np.array(s["q"])[qi], np.array(s["v"])[vi]
        tau, a = np.array(s["tau"])[vi], np.array(s["a"])[vi]
        M = np.array(s["mass_matrix"])[np.ix_(vi, vi)]
        errs = {
            "aba": rel(m.aba(q, v, tau), np.array(s["qdd"])[vi]),
            "rnea": rel(m.rnea(q, v, a), np.array(s["rnea"])[vi]),
            "crba": rel(m.crba(q), M),
        }
        for f in s["frames"]:
            X = m.frame_placement(q, f["name"])
            errs["placement"] = max(
                errs.get("placement", 0.0),
                np.abs(X[:3, :3] - np.array(f["rotation"])).max(),
                np.linalg.norm(X[:3, 3] - np.array(f["translation"])) / max(np.linalg.norm(f["translation"]), 1.0),
            )
            J = np.array(f["jacobian"])[:, vi]
            errs["jacobian"] = max(errs.get("jacobian", 0.0), rel(m.frame_jacobian(q, f["name"]), J))
        for k, e in errs.items():
            worst[k] = max(worst.get(k, 0.0), e)
    with capsys.disabled():
        print(f"\nA1 vs Pinocchio 4.1 ({len(fx['states'])} states): " + ", ".join(f"{k} {e:.1e}" for k, e in worst.items()))
    assert max(worst.values()) < TOL, worst


def test_a1_derivatives_equal_pinocchio(capsys):
    fx = json.loads((FIXTURES / "pinocchio_derivatives.json").read_text())
    robot = next(r for r in fx["robots"] if r["urdf"] == "assets/a1/a1.urdf")
    m = lunar_leap.Model(str(ROOT / robot["urdf"]))
    m.gravity = fx["gravity"]
    qi, vi = maps(m, robot["joint_names"])
    sub = lambda x: np.array(x)[np.ix_(vi, vi)]  # noqa: E731
    worst = {}
    for s in robot["states"]:
        q, v = np.array(s["q"])[qi], np.array(s["v"])[vi]
        tau, a = np.array(s["tau"])[vi], np.array(s["a"])[vi]
        dq, dv, minv = m.aba_derivatives(q, v, tau)
        tq, tv, mm = m.rnea_derivatives(q, v, a)
        errs = {
            "daba_dq": rel(dq, sub(s["daba_dq"])),
            "daba_dv": rel(dv, sub(s["daba_dv"])),
            "daba_dtau": rel(minv, sub(s["daba_dtau"])),
            "drnea_dq": rel(tq, sub(s["drnea_dq"])),
            "drnea_dv": rel(tv, sub(s["drnea_dv"])),
            "drnea_da": rel(mm, sub(s["drnea_da"])),
        }
        for k, e in errs.items():
            worst[k] = max(worst.get(k, 0.0), e)
    with capsys.disabled():
        print(f"\nA1 derivatives vs Pinocchio 4.1 ({len(robot['states'])} states): " + ", ".join(f"{k} {e:.1e}" for k, e in worst.items()))
    assert max(worst.values()) < TOL, worst


def test_urdf_order_is_available_and_bad_input_is_named(a1):
    m, fx = a1
    urdf = lunar_leap.Model(str(ROOT / fx["urdf"]), joint_order=fx["joint_names"])
    assert urdf.joint_names == fx["joint_names"]
    with pytest.raises(ValueError, match="joint_order"):
        lunar_leap.Model(str(ROOT / fx["urdf"]), joint_order=fx["joint_names"][:3])
    with pytest.raises(ValueError, match="`q`"):
        m.aba(np.zeros(18), np.zeros(18), np.zeros(18))
    with pytest.raises(ValueError, match="no frame `nose`"):
        m.frame_jacobian(np.r_[np.zeros(6), 1.0, np.zeros(12)], "nose")
    with pytest.raises(ValueError, match="no-such.urdf"):
        lunar_leap.Model("no-such.urdf")

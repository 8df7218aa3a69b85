"""Every URDF of ../shared/models, loaded as shipped, against Pinocchio's own URDF parser: the total mass, and
the world pose of every link (fixed-joint links included) at random configurations, to 1e-12. Fixed base, and
with a floating base added where the file has none (legged robots are used that way)."""
import glob
import os

import numpy as np
import pinocchio as pin
import pytest

import mot
from conftest import MODELS, random_q

URDFS = sorted(glob.glob(os.path.join(MODELS, "**", "*.urdf"), recursive=True))


def has_floating_joint(path):
    with open(path) as f:
        return 'type="floating"' in f.read()


CASES = [(p, False) for p in URDFS] + [(p, True) for p in URDFS if not has_floating_joint(p)]


def name(case):
    path, floating = case
    return os.path.relpath(path, MODELS) + (" +floating base" if floating else "")


def base_pose(q_mot):
    w, x, y, z = q_mot[3:7]
    return pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.array(q_mot[0:3]))


def pinocchio_q(model, mot_model, q_mot):
    """Pinocchio's q for MoT's q, joint by joint by name. The floating base: MoT's q is the world pose of the
    body that carries the free joint; Pinocchio's is the free flyer's motion after the joint's placement, on
    a root that may sit above that body (a URDF 'world' link, which MoT takes as the world itself)."""
    q = pin.neutral(model)
    for j in range(1, model.njoints):
        jm, jname = model.joints[j], model.names[j]
        if jm.nq == 7:
            T = base_pose(q_mot)
            bodies = [f for f in model.frames if f.type == pin.BODY and f.parentJoint == j and f.name != "world"]
            mot_model.setJointPosition(q_mot)
            mot_model.update()
            match = [f for f in bodies if np.abs(mot_model.getPose(f.name) - T.homogeneous).max() < 1e-12]
            assert len(match) >= 1, "no link of MoT carries the floating base"
            M = model.jointPlacements[j].inverse() * T * match[0].placement.inverse()
            q[jm.idx_q:jm.idx_q + 7] = pin.SE3ToXYZQUAT(M)
        elif jm.nq == 2:  # continuous: cos, sin
            theta = q_mot[mot_model.jointIndexQ(jname)]
            q[jm.idx_q:jm.idx_q + 2] = [np.cos(theta), np.sin(theta)]
        else:
            q[jm.idx_q] = q_mot[mot_model.jointIndexQ(jname)]
    return q


@pytest.mark.parametrize("case", CASES, ids=[name(c) for c in CASES])
def test_mass_and_link_poses_match_pinocchio(case):
    path, floating = case
    model = mot.model.loadModel(path, floating_base=floating)
    ref = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(path)
    data = ref.createData()
    assert abs(model.getMass() - sum(I.mass for I in ref.inertias)) < 1e-12

    rng = np.random.default_rng(7)
    # A URDF root link named 'world' is the world in MoT (the free joint goes on its child); Pinocchio's
    # added free flyer moves it. Every other link is compared.
    links = [l for l in model.linkNames() if ref.existFrame(l) and ref.frames[ref.getFrameId(l)].type == pin.BODY
             and not (floating and l == "world")]
    assert len(links) >= len(model.linkNames()) - 1  # all but MuJoCo's world body
    for _ in range(5):
        q = random_q(model, rng)
        model.setJointPosition(q)
        model.update()
        pin.framesForwardKinematics(ref, data, pinocchio_q(ref, model, q))
        for link in links:
            T = model.getPose(link)
            oMf = data.oMf[ref.getFrameId(link)]
            assert np.abs(T[:3, 3] - oMf.translation).max() < 1e-12, link
            assert np.abs(T[:3, :3] - oMf.rotation).max() < 1e-12, link

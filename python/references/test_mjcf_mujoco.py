"""Every MJCF of ../shared/models, loaded as shipped, against MuJoCo's own Python bindings (MuJoCo compiling the
same file): the robot's mass (world objects, e.g. a scene's mocap targets, are left out of MoT's model), and
the world pose of every body and named site at random configurations, to 1e-12."""
import glob
import os

import mujoco
import numpy as np
import pytest

import mot
from conftest import MODELS, random_q

MJCFS = sorted(p for p in glob.glob(os.path.join(MODELS, "**", "*.xml"), recursive=True)
               if "<worldbody" in open(p).read() or "<include" in open(p).read())


@pytest.mark.parametrize("path", MJCFS, ids=[os.path.relpath(p, MODELS) for p in MJCFS])
def test_mass_and_frames_match_mujoco(path):
    model = mot.model.loadModel(path)
    ref = mujoco.MjModel.from_xml_path(path)
    data = mujoco.MjData(ref)
    world_objects = {b for b in range(ref.nbody) if ref.body_mocapid[b] >= 0}
    robot_mass = sum(ref.body_mass[b] for b in range(1, ref.nbody) if b not in world_objects)
    assert abs(model.getMass() - robot_mass) < 1e-12

    rng = np.random.default_rng(3)
    for _ in range(5):
        q = random_q(model, rng)
        model.setJointPosition(q)
        model.update()
        qpos = ref.qpos0.copy()
        for k, j in enumerate(model.jointNames()):
            jid = mujoco.mj_name2id(ref, mujoco.mjtObj.mjOBJ_JOINT, j)
            jid = jid if jid >= 0 else k  # an unnamed joint (MoT names it joint<k>): the same order
            adr, n = ref.jnt_qposadr[jid], {0: 7, 1: 4, 2: 1, 3: 1}[ref.jnt_type[jid]]
            i = model.jointIndexQ(j)
            qpos[adr:adr + n] = q[i:i + n]
        data.qpos[:] = qpos
        mujoco.mj_kinematics(ref, data)
        checked = 0
        for link in model.linkNames():
            b = mujoco.mj_name2id(ref, mujoco.mjtObj.mjOBJ_BODY, link)
            if b >= 0:
                pos, rot = data.xpos[b], data.xmat[b].reshape(3, 3)
            else:
                s = mujoco.mj_name2id(ref, mujoco.mjtObj.mjOBJ_SITE, link)
                assert s >= 0, link
                pos, rot = data.site_xpos[s], data.site_xmat[s].reshape(3, 3)
            T = model.getPose(link)
            assert np.abs(T[:3, 3] - pos).max() < 1e-12, link
            assert np.abs(T[:3, :3] - rot).max() < 1e-12, link
            checked += 1
        assert checked == len(model.linkNames())

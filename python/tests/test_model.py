# mot.model: loading, sizes, names, limits, configuration space, and every query as numpy arrays.
import os

import numpy as np
import pytest

import mot
from conftest import random_configuration


def coman_path(models_dir, name="coman_floating_base"):
    return os.path.join(models_dir, "coman", name + ".urdf"), os.path.join(models_dir, "coman", name + ".srdf")


def test_load_floating_base_with_srdf(models_dir):
    urdf, srdf = coman_path(models_dir)
    model = mot.model.loadModel(urdf, srdf_path=srdf)
    assert model.isFloatingBase()
    assert model.nq() == model.nv() + 1 and model.nu() == model.nv() - 6
    assert "l_sole" in model.linkNames() and "Waist" in model.linkNames()
    assert len(model.jointNames()) == model.nv() - 5  # the free joint has 6 velocity coordinates
    assert [model.jointNameOfV(i) for i in range(6)] == ["base_x", "base_y", "base_z", "base_wx", "base_wy", "base_wz"]
    assert model.jointNameOfV(6) == model.jointNames()[1]
    assert len(model.srdf().groups) > 0 and model.srdf().robot_name
    group = model.srdf().groups[0]
    assert model.srdf().findGroup(group.name).name == group.name
    assert model.srdf().findGroup("no such group") is None
    assert model.getMass() > 10


def test_load_options_object_and_keywords_agree(models_dir):
    urdf, _ = coman_path(models_dir, "coman")
    fixed = mot.model.loadModel(urdf)
    floating = mot.model.loadModel(urdf, floating_base=True)
    floating2 = mot.model.loadModel(urdf, mot.model.LoadOptions(floating_base=True))
    assert not fixed.isFloatingBase() and floating.isFloatingBase() and floating2.isFloatingBase()
    assert floating.nv() == fixed.nv() + 6 and floating2.nq() == floating.nq()
    assert fixed.nu() == floating.nu()


def test_limits_are_read_only_views(models_dir):
    model = mot.model.loadModel(coman_path(models_dir)[0])
    q_min, q_max, v_max, tau = model.qMin(), model.qMax(), model.vMax(), model.effortMax()
    assert q_min.shape == (model.nq(),) and q_max.shape == (model.nq(),)
    assert v_max.shape == (model.nv(),) and tau.shape == (model.nv(),)
    assert np.all(np.isinf(q_max[:7])) and np.all(np.isinf(v_max[:6]))
    assert np.all(q_min[7:] < q_max[7:]) and np.all(v_max[6:] > 0) and np.all(np.isfinite(v_max[6:]))
    assert not q_min.flags.writeable
    with pytest.raises(ValueError):
        q_min[0] = 1.0
    knee = model.jointIndexQ("LKneeSag")
    assert 7 <= knee < model.nq() and model.jointIndexV("LKneeSag") == knee - 1


def test_neutral_integrate_difference(models_dir):
    model = mot.model.loadModel(coman_path(models_dir)[0])
    rng = np.random.default_rng(1)
    q0 = random_configuration(model, rng)
    v = rng.normal(size=model.nv())
    q1 = model.integrate(q0, v, 0.01)
    assert q1.shape == (model.nq(),)
    assert abs(np.linalg.norm(q1[3:7]) - 1) < 1e-12
    np.testing.assert_allclose(model.difference(q1, q0), 0.01 * v, atol=1e-10)
    np.testing.assert_allclose(model.difference(q0, q0), np.zeros(model.nv()), atol=1e-14)
    q = model.neutral()
    assert q.shape == (model.nq(),) and q[3] == 1.0


def test_state_and_queries(panda):
    model = panda
    rng = np.random.default_rng(2)
    q = random_configuration(model, rng)
    v = rng.normal(size=model.nv())
    model.setJointPosition(q)
    model.setJointVelocity(v)
    model.update()
    np.testing.assert_array_equal(model.getJointPosition(), q)
    np.testing.assert_array_equal(model.getJointVelocity(), v)
    hand = model.linkId("panda_hand")
    T = model.getPose(hand)
    assert T.shape == (4, 4)
    np.testing.assert_allclose(T[:3, :3].T @ T[:3, :3], np.eye(3), atol=1e-12)
    np.testing.assert_array_equal(T, model.getPose("panda_hand"))
    J = model.getJacobian(hand)
    assert J.shape == (6, model.nv())
    np.testing.assert_array_equal(J, model.getJacobian("panda_hand"))
    np.testing.assert_allclose(model.getTwist(hand), J @ v, atol=1e-12)
    # first-order check of the Jacobian's linear rows
    dt = 1e-6
    model.setJointPosition(model.integrate(q, v, dt))
    model.update()
    np.testing.assert_allclose((model.getPose(hand)[:3, 3] - T[:3, 3]) / dt, J[:3] @ v, atol=1e-4)
    model.setJointPosition(q)
    model.update()
    base = model.linkId("panda_link0")
    assert model.getPose(hand, base).shape == (4, 4)
    np.testing.assert_allclose(model.getPose("panda_hand", "panda_link0"), model.getPose(hand, base))
    Jr = model.getRelativeJacobian(hand, base)
    np.testing.assert_allclose(model.getRelativeTwist(hand, base), Jr @ v, atol=1e-12)
    assert model.getJacobian(hand, np.array([0, 0, 0.1])).shape == (6, model.nv())
    assert model.getJdotTimesV(hand).shape == (6,)
    com, Jc = model.getCOM(), model.getCOMJacobian()
    assert com.shape == (3,) and Jc.shape == (3, model.nv())
    np.testing.assert_allclose(model.getCOMVelocity(), Jc @ v, atol=1e-12)
    assert model.getCOMJdotTimesV().shape == (3,)
    M = model.getInertiaMatrix()
    np.testing.assert_allclose(M, M.T, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    A = model.getCentroidalMomentumMatrix()
    np.testing.assert_allclose(A[:3], model.getMass() * Jc, atol=1e-10)
    np.testing.assert_allclose(model.getCentroidalMomentum(), A @ v, atol=1e-10)
    np.testing.assert_allclose(model.gravityVector(), [0, 0, -9.81], atol=1e-12)
    # h(q, 0) = g(q)
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    np.testing.assert_allclose(model.getNonlinearTerms(), model.getGravity(), atol=1e-10)


def test_mujoco_model_from_mjcf_string():
    xml = """<mujoco><worldbody><body name="link"><joint name="hinge" type="hinge" axis="0 0 1"/>
             <inertial pos="0.1 0 0" mass="2" diaginertia="0.01 0.01 0.01"/></body></worldbody></mujoco>"""
    model = mot.model.MujocoModel.fromMjcfString(xml)
    assert isinstance(model, mot.model.ModelInterface)
    assert model.nq() == 1 and model.nv() == 1 and model.getMass() == pytest.approx(2.0)
    model.setJointPosition(np.array([np.pi / 2]))
    model.update()
    np.testing.assert_allclose(model.getCOM(), [0, 0.1, 0], atol=1e-12)

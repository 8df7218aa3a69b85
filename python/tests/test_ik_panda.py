# A whole IK loop in Python on Panda: reach the hand pose of another (reachable) configuration.
import numpy as np

import mot
from conftest import random_configuration
from mot.constraints.velocity import JointLimits, VelocityLimits
from mot.tasks.velocity import Cartesian, Postural


def test_ik_loop_reaches_the_pose_of_another_configuration(panda):
    model, dt = panda, 0.01
    rng = np.random.default_rng(3)
    q_target = random_configuration(model, rng, spread=1.5)
    model.setJointPosition(q_target)
    model.update()
    target = model.getPose("panda_hand")

    q = 0.5 * (model.qMin() + model.qMax())  # start mid-range, far from the target
    model.setJointPosition(q)
    model.update()
    hand = Cartesian(model, "panda_hand", name="hand")
    posture = Postural(model)
    hand.setReference(target)
    hand.setLambda(20.0)
    posture.setLambda(1.0)
    joint_limits, velocity_limits = JointLimits(model, dt), VelocityLimits(model)
    auto = mot.stack.AutoStack(hand / posture << joint_limits << velocity_limits)
    solver = mot.solvers.Ihqp(auto)
    assert np.linalg.norm(target[:3, 3] - model.getPose("panda_hand")[:3, 3]) > 0.1

    for _ in range(3000):
        model.setJointPosition(q)
        model.update()
        auto.update()
        status, v = solver.solve(auto)
        assert status == mot.solvers.Status.Optimal
        assert auto.constraintViolation(v) < 1e-9
        q = model.integrate(q, v, dt)
        if np.linalg.norm(hand.error()[:3]) < 1e-5 and np.linalg.norm(hand.error()[3:]) < 1e-5:
            break
    model.setJointPosition(q)
    model.update()
    pose = model.getPose("panda_hand")
    assert np.linalg.norm(pose[:3, 3] - target[:3, 3]) < 1e-4
    np.testing.assert_allclose(pose[:3, :3], target[:3, :3], atol=1e-4)
    # joint limits held all along (first-order prediction, so up to round-off)
    assert np.all(q >= model.qMin() - 1e-9) and np.all(q <= model.qMax() + 1e-9)

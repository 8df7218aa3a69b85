# Bad input raises ValueError (C++ std::invalid_argument) with the culprit named, never a crash.
import os

import numpy as np
import pytest

import mot
from mot.tasks import Constant
from mot.tasks.velocity import Cartesian, Postural


def test_unknown_link_suggests_close_names(panda):
    with pytest.raises(ValueError, match=r"panda_hnd.*did you mean.*'panda_hand'"):
        Cartesian(panda, "panda_hnd", name="ee")
    with pytest.raises(ValueError, match="panda_hand"):
        panda.linkId("panda_hand_")
    with pytest.raises(ValueError, match="did you mean"):
        panda.jointIndexQ("panda_joint")


def test_wrong_sizes(panda):
    with pytest.raises(ValueError, match="size"):
        panda.setJointPosition(np.zeros(3))
    with pytest.raises(ValueError):
        panda.setJointVelocity(np.zeros(panda.nv() + 1))
    with pytest.raises(ValueError):
        Postural(panda).setReference(np.zeros(2))
    with pytest.raises(ValueError):
        Constant("c", np.eye(3), np.zeros(2))
    with pytest.raises(ValueError):  # tasks on different numbers of variables
        Constant("a", np.eye(2), np.zeros(2)) + Constant("b", np.eye(3), np.zeros(3))
    with pytest.raises(ValueError):  # row out of range
        Constant("a", np.eye(2), np.zeros(2)) % [0, 5]


def test_nan_in_q_keeps_the_last_good_state(panda):
    q = panda.neutral()
    q[2] = np.nan
    with pytest.raises(ValueError, match="NaN|nan"):
        panda.setJointPosition(q)
    np.testing.assert_array_equal(panda.getJointPosition(), panda.neutral())
    panda.update()  # still usable
    assert np.all(np.isfinite(panda.getCOM()))


def test_other_bad_input(models_dir, panda):
    with pytest.raises(ValueError):
        mot.model.loadModel(os.path.join(models_dir, "no_such_robot.urdf"))
    task = Cartesian(panda, "panda_hand", name="ee")
    with pytest.raises(ValueError, match="homogeneous"):
        task.setReference(np.ones((4, 4)))
    with pytest.raises(ValueError):
        task.setWeight(-1.0)
    with pytest.raises(ValueError):
        task.setLambda(-1.0)
    with pytest.raises(ValueError):
        task.setActiveJointsMask([True] * 3)
    with pytest.raises(ValueError):
        mot.constraints.velocity.JointLimits(panda, dt=0.0)
    with pytest.raises(ValueError):
        mot.force.Contacts(panda, ["panda_hand", "panda_hand"])
    with pytest.raises(TypeError):  # the operators only combine tasks, levels, stacks and constraints
        task + 1.0
    with pytest.raises(TypeError):
        task / mot.constraints.velocity.VelocityLimits(panda)


def test_solver_reports_invalid_problem_instead_of_raising():
    a = Constant("a", np.eye(2), np.zeros(2))
    auto = mot.stack.AutoStack(a)
    solver = mot.solvers.Ihqp(auto.problem())
    status, x = solver.solve(auto)
    assert status == mot.solvers.Status.Optimal
    a.setB(np.array([np.nan, 0.0]))
    auto.update()
    status, x = solver.solve(auto)
    assert status == mot.solvers.Status.InvalidProblem
    np.testing.assert_array_equal(x, np.zeros(2))  # the last good solution

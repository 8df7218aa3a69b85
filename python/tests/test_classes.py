# Every task and constraint class of include/mot/{tasks,constraints}/{velocity,force}: built from Python,
# updated, with the numbers of its header's equation.
import numpy as np
import pytest

import mot
from mot.constraints import velocity as cv, force as cf
from mot.tasks import velocity as tv, force as tf


def test_velocity_tasks(coman):
    nv = coman.nv()
    sole = coman.linkId("l_sole")
    cart = tv.Cartesian(coman, "l_sole", name="foot")
    cart.update()
    np.testing.assert_allclose(cart.A(), coman.getJacobian(sole), atol=1e-12)
    np.testing.assert_allclose(cart.b(), np.zeros(6), atol=1e-12)
    ref = cart.reference()
    ref[:3, 3] += [0.01, 0, 0]
    cart.setReference(ref)
    cart.setLambda(10.0)
    cart.update()
    np.testing.assert_allclose(cart.b(), [0.1, 0, 0, 0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(cart.error(), [0.01, 0, 0, 0, 0, 0], atol=1e-12)
    cart.setReference(ref, np.ones(6))
    cart.update()
    np.testing.assert_allclose(cart.b(), [1.1, 1, 1, 1, 1, 1], atol=1e-12)
    cart.resetReference()
    cart.setOffset(np.array([0.0, 0.0, 0.1]))
    cart.setBodyFrame(True)
    assert cart.isBodyFrame() and cart.link() == sole and cart.baseLink() == -1
    cart.update()
    assert cart.pose().shape == (4, 4) and cart.offset()[2] == 0.1
    assert tv.Cartesian(coman, "l_wrist", "Waist", name="wrist").baseLink() == coman.linkId("Waist")

    com = tv.CoM(coman)
    com.setReference(com.reference() + [0, 0, -0.01], np.array([0, 0, -0.5]))
    com.setLambda(10.0)
    com.update()
    np.testing.assert_allclose(com.A(), coman.getCOMJacobian(), atol=1e-12)
    np.testing.assert_allclose(com.b(), [0, 0, -0.6], atol=1e-12)
    np.testing.assert_allclose(com.referenceVelocity(), [0, 0, -0.5])
    assert com.actualPosition().shape == (3,) and com.error()[2] == pytest.approx(-0.01)

    gaze = tv.Gaze(coman, "gaze")
    gaze.setTarget(coman.getPose("gaze")[:3, 3] + [0, 1, 0])
    gaze.update()
    assert gaze.A().shape == (3, nv) and np.linalg.norm(gaze.error()) > 0.1 and gaze.direction().shape == (3,)

    A_G = coman.getCentroidalMomentumMatrix()
    lin, ang = tv.LinearMomentum(coman), tv.AngularMomentum(coman)
    lin.setReference(np.array([1.0, 2, 3]))
    ang.setReference(np.array([0.1, 0, 0]))
    lin.update()
    ang.update()
    np.testing.assert_allclose(lin.A(), A_G[:3], atol=1e-10)
    np.testing.assert_allclose(ang.A(), A_G[3:], atol=1e-10)
    np.testing.assert_array_equal(lin.b(), [1, 2, 3])
    np.testing.assert_array_equal(ang.reference(), [0.1, 0, 0])

    acc = tv.MinimumAcceleration(coman)
    acc.setPreviousSolution(np.arange(nv, dtype=float))
    acc.update()
    np.testing.assert_array_equal(acc.b(), np.arange(nv))
    vel = tv.MinimumVelocity(5)
    vel.update()
    assert vel.n() == 5 and np.all(vel.b() == 0) and tv.MinimumVelocity(coman).n() == nv

    q_before = coman.getJointPosition().copy()
    effort = tv.MinimumEffort(coman)
    effort.update()
    assert effort.effort() > 0 and effort.gradient().shape == (nv,) and np.all(effort.gradient()[:6] == 0)
    manip = tv.Manipulability(coman, "l_wrist", "Waist", name="manip")
    manip.setStep(1e-6)
    manip.update()
    assert manip.manipulability() > 0 and manip.gradient().shape == (nv,)
    np.testing.assert_array_equal(coman.getJointPosition(), q_before)  # both restore the model

    posture = tv.Postural(coman)
    q_ref = coman.getJointPosition().copy()
    q_ref[coman.jointIndexQ("LKneeSag")] += 0.1
    posture.setReference(q_ref, np.zeros(nv))
    posture.update()
    assert posture.b()[coman.jointIndexV("LKneeSag")] == pytest.approx(0.1)
    np.testing.assert_array_equal(posture.reference(), q_ref)


def test_velocity_constraints(coman):
    nv, dt = coman.nv(), 0.01
    q = coman.getJointPosition()
    jl = cv.JointLimits(coman, dt, gain=0.5)
    jl.update()
    np.testing.assert_allclose(jl.lowerBound()[6:], 0.5 * (coman.qMin()[7:] - q[7:]) / dt, atol=1e-9)
    assert np.all(np.isinf(jl.lowerBound()[:6]))
    q_min, q_max = coman.qMin().copy(), coman.qMax().copy()
    q_max[7:] = q[7:] + 0.01
    jl.setLimits(q_min, q_max)
    jl.setGain(1.0)
    jl.setDt(0.1)
    jl.update()
    np.testing.assert_allclose(jl.upperBound()[6:], 0.1, atol=1e-9)

    vl = cv.VelocityLimits(coman, scale=0.5)
    vl.update()
    np.testing.assert_allclose(vl.upperBound(), 0.5 * coman.vMax())
    vl.setLimits(np.ones(nv))
    vl.update()
    np.testing.assert_array_equal(vl.upperBound(), np.ones(nv))
    np.testing.assert_array_equal(vl.limits(), np.ones(nv))

    twist_max = np.array([0.1, 0.1, 0.1, 1, 1, 1])
    cvel = cv.CartesianVelocity(coman, "l_wrist", twist_max, name="hand_vel")
    cvel.update()
    np.testing.assert_allclose(cvel.A(), coman.getJacobian("l_wrist"), atol=1e-12)
    np.testing.assert_array_equal(cvel.upperA(), twist_max)
    cvel.setLimits(2 * twist_max)
    cvel.update()
    np.testing.assert_array_equal(cvel.lowerA(), -2 * twist_max)

    comv = cv.CoMVelocity(coman, np.array([0.1, 0.1, 0.1]))
    comv.setLimits(np.array([0.2, 0.2, 0.2]))
    comv.update()
    np.testing.assert_allclose(comv.A(), coman.getCOMJacobian(), atol=1e-12)
    np.testing.assert_array_equal(comv.upperA(), [0.2, 0.2, 0.2])

    z = coman.getPose("l_wrist")[2, 3]
    plane = cv.CartesianPosition(coman, "l_wrist", np.array([[0, 0, -1.0]]), np.array([0.0]), dt, name="floor")
    plane.update()
    assert plane.rows() == 1 and plane.upperA()[0] == pytest.approx(z / dt)
    plane.setPlanes(np.array([[0, 0, 1.0]]), np.array([z + 0.1]))
    plane.update()
    assert plane.upperA()[0] == pytest.approx(0.1 / dt)
    com_plane = cv.CartesianPosition(coman, cv.CartesianPosition.CoM(), np.eye(3), np.full(3, 10.0), dt, name="com_box")
    com_plane.update()
    np.testing.assert_allclose(com_plane.A(), coman.getCOMJacobian(), atol=1e-12)

    feet = ["l_foot_upper_right_link", "l_foot_upper_left_link", "l_foot_lower_right_link", "l_foot_lower_left_link",
            "r_foot_upper_right_link", "r_foot_upper_left_link", "r_foot_lower_right_link", "r_foot_lower_left_link"]
    hull = cv.ConvexHull(coman, feet, dt, margin=0.01)
    hull.update()
    assert hull.rows() == 8 and 3 <= hull.hullSize() <= 8 and hull.hull().shape == (hull.hullSize(), 2)
    assert hull.violation(np.zeros(nv)) == 0  # the CoM is over the feet
    hull.setMargin(0.0)
    hull2 = cv.ConvexHull(coman, ["l_sole", "r_sole", "LFoot"], [np.zeros(3)] * 3, dt)  # given points
    hull2.update()
    assert hull2.rows() == 3


def test_force_tasks_and_constraints(coman):
    contacts = mot.force.Contacts(coman, ["l_sole", "r_sole"])
    assert len(contacts) == 2 and contacts.n() == 12 and contacts.wrenchSize() == 6 and contacts.offset(1) == 6
    assert contacts.index("r_sole") == 1 and contacts.linkName(0) == "l_sole"
    assert contacts.type() == mot.force.ContactType.Surface and contacts.pose(0).shape == (4, 4)
    point = mot.force.Contacts(coman, ["l_sole", "r_sole"], mot.force.ContactType.Point)
    assert point.n() == 6

    com = tf.CoM(contacts)
    com.update()
    m_g = coman.getMass() * np.array([0, 0, 9.81])
    np.testing.assert_allclose(com.b()[:3], m_g, atol=1e-9)
    com.setReference(coman.getCOM() + [0, 0, 0.01])
    com.setGains(100.0, 10.0)
    com.setAccelerationReference(np.zeros(3))
    com.setAngularMomentumRateReference(np.zeros(3))
    com.update()
    np.testing.assert_allclose(com.desiredAcceleration(), [0, 0, 1.0], atol=1e-6)

    wrench = tf.Wrench(contacts, "r_sole")
    wrench.setReference(np.arange(6.0))
    wrench.update()
    np.testing.assert_array_equal(wrench.A()[:, 6:], np.eye(6))
    np.testing.assert_array_equal(wrench.b(), np.arange(6.0))
    wrenches = tf.Wrenches(contacts)
    wrenches.setReference(np.ones(12))
    wrenches.setReference("l_sole", np.zeros(6))
    wrenches.update()
    np.testing.assert_array_equal(wrenches.b(), [0] * 6 + [1] * 6)
    reg = tf.Regularization(contacts)
    reg.update()
    np.testing.assert_allclose(reg.W(), 1e-3 * np.eye(12))

    cones = cf.FrictionCones(contacts, 0.5)
    cones.update()
    assert cones.rows() == 10 and cones.pyramidCoefficient(0) == pytest.approx(0.5 / np.sqrt(2))
    cones.setFrictionCoefficient(np.array([0.3, 0.4]))
    cones.setMinimumNormalForce(1.0)
    np.testing.assert_array_equal(cones.frictionCoefficient(), [0.3, 0.4])
    per_axis = cf.FrictionCones(contacts, np.array([0.5, 0.6]), cf.ConeLinearization.PerAxis)
    assert per_axis.linearization() == cf.ConeLinearization.PerAxis and per_axis.pyramidCoefficient(1) == 0.6
    standing = np.zeros(12)
    standing[[2, 8]] = 100.0  # vertical forces on flat feet
    cones.update()
    assert cones.violation(standing) == 0

    rect = cf.Rectangle(-0.05, 0.1, -0.04, 0.04)
    cop = cf.CoP(contacts, rect)
    cop.setRectangle("r_sole", cf.Rectangle(-0.1, 0.1, -0.05, 0.05))
    cop.update()
    assert cop.rows() == 8 and cop.rectangle(1).x_min == -0.1 and cop.violation(standing) == 0
    torque = cf.NormalTorque(contacts, 0.1, 0.05, 0.5)
    torque.update()
    assert torque.rows() == 16 and torque.violation(standing) == 0
    limits = cf.WrenchLimits(contacts, 300.0)
    limits.setLimits("l_sole", -np.ones(6), np.ones(6))
    limits.update()
    np.testing.assert_array_equal(limits.upperBound(), [1] * 6 + [300] * 6)
    limits2 = cf.WrenchLimits(contacts, -np.ones(6), 2 * np.ones(6))
    limits2.update()
    np.testing.assert_array_equal(limits2.upperBound(), 2 * np.ones(12))


def test_generic_classes_and_activity(panda):
    n = panda.nv()
    c = mot.constraints.Constant("box", -np.ones(n), np.ones(n))
    c.setBounds(-2 * np.ones(n), 2 * np.ones(n))
    c.setActive(False)
    c.update()
    assert not c.isActive() and np.all(np.isinf(c.upperBound()))
    rows = mot.constraints.Constant("rows", np.ones((2, n)), [0, 0], [1, 1])
    rows.setRows(np.eye(2, n), [-1, -1], [1, 1])
    rows.update()
    assert rows.violation(np.full(n, 3.0)) == pytest.approx(2.0)
    task = mot.tasks.Constant("t", np.eye(3, n), np.ones(3), np.ones(n))
    assert task.hasLinearTerm()
    task.setA(2 * np.eye(3, n))
    task.setB(np.zeros(3))
    task.setC(np.zeros(n))
    task.update()
    np.testing.assert_array_equal(task.A(), 2 * np.eye(3, n))
    ge = mot.constraints.TaskToConstraint(task, mot.constraints.TaskToConstraint.Type.GreaterEqual)
    ge.update()
    assert np.all(np.isinf(ge.upperA())) and ge.childTasks()[0] is task
    agg = mot.tasks.Aggregated([task, task], "twice")
    assert agg.name() == "twice" and agg.rows() == 6 and agg.isFlattenable()
    sub = mot.constraints.SubConstraint(c, [0, 1])
    assert sub.n() == n
    level = mot.stack.Level(task, [c])
    stack = mot.stack.Stack(level).addLevel(mot.stack.Level(agg)).addGlobal(rows)
    assert len(stack.levels()) == 2 and len(stack.globalConstraints()) == 1


def test_diagnostics_name_the_conflicting_rows(coman):
    """A knee equality beyond the velocity limits: Infeasible, and diagnose() names exactly those two rows."""
    import mot.constraints.velocity as cv
    import mot.tasks.velocity as tv

    nv, knee = coman.nv(), coman.jointIndexV("LKneeSag")
    v_max = coman.vMax()[knee]
    posture = tv.Postural(coman)
    limits = cv.VelocityLimits(coman, 0.1, "VelocityLimits")
    a = np.zeros((1, nv))
    a[0, knee] = 1.0
    equality = mot.constraints.Constant("KneeEquality", a, [0.5 * v_max], [0.5 * v_max])
    stack = mot.stack.AutoStack((posture << equality) << limits)
    stack.update()
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions())
    status, x = solver.solve(stack)
    assert status == mot.solvers.Status.Infeasible
    report = mot.stack.diagnose(stack, solver, status, x, ["Posture"], coman.vNames())
    assert report[0]["conflict"] == ["KneeEquality[0]", "VelocityLimits[LKneeSag].upper"]
    assert not report[0]["solved"]


def test_level_watch_names_the_bound_that_stops_a_posture(coman):
    """A posture driving the left knee past its velocity limits: every cycle unattained, the bound counted."""
    import mot.constraints.velocity as cv
    import mot.tasks.velocity as tv

    knee = coman.jointIndexV("LKneeSag")
    posture = tv.Postural(coman)
    posture.setLambda(10.0)
    limits = cv.VelocityLimits(coman, 0.1, "VelocityLimits")
    stack = mot.stack.AutoStack(posture << limits)
    q = np.array(coman.getJointPosition(), dtype=float)
    q_ref = q.copy()
    q_ref[coman.jointIndexQ("LKneeSag")] += 1.0
    posture.setReference(q_ref)
    stack.update()
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions())
    watch = mot.stack.LevelWatch(stack, solver)
    for k in range(5):
        status, x = solver.solve(stack)
        assert status == mot.solvers.Status.Optimal
        watch.add(stack, solver, status, 0.001 * k, x)
    assert watch.cycles() == 5
    assert watch.levels()[0]["unattained"] == 5 and watch.levels()[0]["since"] == 0.0
    assert "saturated: VelocityLimits[LKneeSag].upper (5 cycles)" in watch.summary(stack, ["Posture"], coman.vNames())


def test_one_solver_interface_chosen_by_typed_options(coman):
    """makeSolver: the options' type picks the solver; diagnose() and LevelWatch take either through the interface."""
    import mot.constraints.velocity as cv
    import mot.tasks.velocity as tv

    posture = tv.Postural(coman)
    q_ref = np.array(coman.getJointPosition(), dtype=float)
    q_ref[coman.jointIndexQ("LKneeSag")] += 0.2
    posture.setReference(q_ref)
    stack = mot.stack.AutoStack(posture << cv.VelocityLimits(coman, 0.1, "VelocityLimits"))
    stack.update()
    assert mot.solvers.solverNames() == ["iHQP", "eHQP"]
    for options, concrete in ((mot.solvers.IhqpOptions(), mot.solvers.Ihqp), (mot.solvers.EhqpOptions(), mot.solvers.Ehqp)):
        solver = mot.solvers.makeSolver(stack, options)
        assert isinstance(solver, concrete) and isinstance(solver, mot.solvers.HierarchicalSolver)
        status, x = solver.solve(stack)
        status_c, x_c = concrete(stack, options).solve(stack)
        assert status == status_c == mot.solvers.Status.Optimal
        np.testing.assert_array_equal(x, x_c)
        assert solver.levelSolved(0) and solver.failedLevel() == -1
        report = mot.stack.diagnose(stack, solver, status, x, ["Posture"], coman.vNames())
        assert report[0]["solved"] and report[0]["attained"]
        watch = mot.stack.LevelWatch(stack, solver)
        watch.add(stack, solver, status, 0.0, x)
        assert watch.levels()[0]["unattained"] == 0
        # Multipliers only where the solver has them (eHQP: none, it has no inequalities).
        assert solver.hasMultipliers() == (solver.name() == "iHQP")
        assert (solver.levelMultipliers(0) is None) == (solver.name() == "eHQP")


def test_one_spelling_and_one_argument_order(coman):
    """CoM is spelled one way (the problem files'), and every task takes the model first and its name last."""
    for family in (tv, tf, mot.tasks.acceleration):
        assert hasattr(family, "CoM") and not hasattr(family, "Com")
    assert tv.Cartesian(coman, "l_sole").name() == "l_sole"
    assert tv.Cartesian(coman, "l_wrist", "Waist", name="LWrist").name() == "LWrist"
    assert mot.tasks.acceleration.Cartesian(coman, "l_sole").name() == "l_sole"
    assert tv.CoM(coman).name() == "com"

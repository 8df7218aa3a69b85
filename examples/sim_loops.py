"""The two user loops of MoT in MuJoCo's physics (mot.sim.Simulator), shared by the Python examples.

velocity_loop: sense (q) -> model update -> stack update -> solve -> afterSolve -> the servos track the integrated
               command.
torque_loop:   sense (q, v) -> model update -> stack update -> solve -> inverse dynamics -> the motors' torques.
Both call `each(k)` before cycle k (references along a trajectory) and return what they measured.
"""
import os

import numpy as np

import mot

MODELS = os.environ.get("MOT_MODELS_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "models"))


def model_path(*parts):
    return os.path.join(MODELS, *parts)


def minimum_jerk(t, start, duration):
    """Position and velocity fractions (0 → 1) of a minimum-jerk profile at time t."""
    s = min(max((t - start) / duration, 0.0), 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5, (30 * s**2 - 60 * s**3 + 30 * s**4) / duration if 0 < s < 1 else 0.0


def velocity_stack(model, feet, upright_link, com_free=(), hand=None, a_max=20.0, dt=0.001):
    """The robot stack of examples/squat.yaml on any legged robot: (feet + upright trunk) / CoM on the legs /
    [hand] / (posture + smooth) << joint limits (viable at a_max, 0.02 rad inside, bounding the command) <<
    velocity limits << acceleration limits within them. `com_free`: joints the CoM level leaves alone."""
    from mot.constraints.velocity import AccelerationLimits, JointLimits, VelocityLimits
    from mot.tasks.velocity import Cartesian, CoM, MinimumAcceleration, Postural
    soles = [Cartesian(model, link) for link in feet]
    upright = Cartesian(model, upright_link, name="Upright")
    com = CoM(model)
    mask = [True] * model.nv()
    for j in com_free:
        mask[model.jointIndexV(j)] = False
    com.setActiveJointsMask(mask)
    posture, smooth = Postural(model), MinimumAcceleration(model)
    smooth.setWeight(1e-2)
    for t in soles + [upright, com]:
        t.setLambda(50.0)  # on the tasks themselves: a row selection (%) shares its task's gain
    posture.setLambda(5.0)
    limits = JointLimits(model, dt)
    limits.setAccelerationLimits(a_max)
    limits.setBoundCommand(True)
    limits.setLimits(model.qMin() + 0.02, model.qMax() - 0.02)
    vlimits = VelocityLimits(model)
    alimits = AccelerationLimits(model, dt, a_max, [limits, vlimits])
    level0 = upright % [3, 4, 5]
    for t in soles:
        level0 = t + level0
    levels = level0 / com
    if hand is not None:
        levels = levels / hand
    return mot.stack.AutoStack((levels / (posture + smooth)) << limits << vlimits << alimits), com


def motors(path, model, contact_links, load=None):
    """MuJoCo's scene of `path` with a torque motor on every joint (the inverse dynamics drives them),
    reporting the wrenches of `contact_links`."""
    options = mot.sim.Options()
    options.actuation = mot.sim.Actuation.Torque
    options.contact_links = contact_links
    return mot.sim.Simulator(path, options, model, load or mot.model.LoadOptions())


def servos(path, model, contact_links, kp, kd, load=None, boxes=(), dt=0.001):
    """MuJoCo's scene of `path` with a position servo (gains kp, kd on every joint) per joint, reporting the
    wrenches of `contact_links`, the world's `boxes` (mot.sim.Box) beside the robot."""
    options = mot.sim.Options()
    options.dt = dt
    options.contact_links = contact_links
    options.world.boxes = list(boxes)
    options.kp, options.kd = np.full(model.nv(), float(kp)), np.full(model.nv(), float(kd))
    return mot.sim.Simulator(path, options, model, load or mot.model.LoadOptions())


def velocity_loop(model, sim, stack, solver, q0, seconds, dt=0.001, each=None):
    sim.reset(q0)
    q_ref, v_prev, max_dv, failed = q0.copy(), np.zeros(model.nv()), 0.0, 0
    first = 6 if model.isFloatingBase() else 0
    for k in range(int(round(seconds / dt))):
        if each:
            each(k)
        model.setJointPosition(sim.q())            # sense
        model.update()
        stack.update()
        status, v = solver.solve(stack)
        failed += status != mot.solvers.Status.Optimal
        v, _ = stack.afterSolve(status, v)         # a failed cycle brakes
        sim.setReference(q_ref, v)                 # act: the servos track the integrated command
        sim.step()
        q_ref = model.integrate(q_ref, v, dt)
        max_dv = max(max_dv, np.abs(v[first:] - v_prev[first:]).max())
        v_prev = v
    return {"failed": failed, "max_dv": max_dv}


def torque_loop(model, contacts, sim, stack, solver, q0, seconds, dt=0.001, each=None):
    sim.reset(q0)
    inverse = mot.dynamics.InverseDynamics(model, contacts)
    nv, failed = model.nv(), 0
    for k in range(int(round(seconds / dt))):
        if each:
            each(k)
        model.setJointPosition(sim.q())            # sense
        model.setJointVelocity(sim.v())
        model.update()
        stack.update()
        status, sol = solver.solve(stack)
        failed += status != mot.solvers.Status.Optimal
        inverse.compute(sol[:nv], sol[nv:])        # τ = S (M q̈ + h + D v − Σ Jᵀ w)
        sim.setTorque(inverse.generalizedForces())  # act
        sim.step()
    return {"failed": failed}


def torque_stack(model, contacts, feet, upright_link, com_free=(), cop=None, contact_rows=None, cone_normal=None,
                 mu=0.8, dt=0.001, hand=None):
    """The torque stack of examples/torque_squat.yaml on any legged robot: (feet + upright) / CoM / (posture +
    wrench regularisation) << dynamics << joint limits (viable at 20 rad/s², 5 mrad inside) << torque limits
    << CoP (a rectangle per foot, if given) << friction cones (about `cone_normal` in world axes, if given).
    `com_free`: joints the CoM level leaves alone; `contact_rows`: the rows each Contact task keeps; `hand`: a
    task (an acceleration one) for a level between the CoM and the posture."""
    from mot.constraints import TaskToConstraint
    from mot.constraints.acceleration import JointLimits, TorqueLimits
    from mot.constraints.force import CoP, FrictionCones, Rectangle
    from mot.tasks import acceleration as acc
    from mot.tasks.force import Regularization
    x = mot.stack.Layout.inverseDynamics(model, contacts)
    tasks = [acc.Contact(model, link, contacts.type()) for link in feet]  # a point foot may turn
    if contact_rows is not None:
        tasks = [t % contact_rows for t in tasks]
    pelvis, com, posture = acc.Cartesian(model, upright_link, name="Upright"), acc.CoM(model), acc.Postural(model)
    mask = [True] * model.nv()
    for j in com_free:
        mask[model.jointIndexV(j)] = False
    com.setActiveJointsMask(mask)
    for t in (pelvis, com, posture):
        t.setGains(100.0)
    level0 = x(pelvis % [3, 4, 5])  # the trunk's orientation
    for t in tasks:
        level0 = x(t) + level0
    limits = JointLimits(model, dt, 20.0)
    limits.setLimits(model.qMin() + 0.005, model.qMax() - 0.005)
    cones = FrictionCones(contacts, mu)
    if cone_normal is not None:
        cones.setWorldNormal(np.array(cone_normal, dtype=float))
    levels = level0 / x(com)
    if hand is not None:
        levels = levels / x(hand)
    stack = (levels / (x(posture) + x(Regularization(contacts, 1e-4)))
             << x(TaskToConstraint(acc.DynamicFeasibility(model, contacts))) << x(limits)
             << x(TorqueLimits(model, contacts)))
    if cop is not None:
        stack = stack << x(CoP(contacts, Rectangle(*cop)))
    stack = stack << x(cones)
    return mot.stack.AutoStack(stack), com

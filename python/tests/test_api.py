# The API without surprises (what a first IK loop in Python ran into): each fix, tested.
import numpy as np
import pytest

import mot
from mot.tasks.velocity import Cartesian, CoM, Postural
from mot.constraints.velocity import VelocityLimits


def test_a_pose_only_reference_means_no_feed_forward(panda):
    hand = Cartesian(panda, "panda_hand", name="hand")
    target = hand.reference()
    hand.setReference(target, np.array([0.1, 0, 0, 0, 0, 0]))
    assert np.allclose(hand.referenceTwist(), [0.1, 0, 0, 0, 0, 0])
    hand.setReference(target)  # a still target: the earlier twist is gone
    assert np.allclose(hand.referenceTwist(), 0.0)
    hand.update()
    assert np.allclose(hand.b(), 0.0, atol=1e-12)  # at the reference, nothing moves


def test_com_and_posture_references_alike(coman):
    com = CoM(coman)
    com.setReference(com.reference(), np.array([0.0, 0.0, -0.1]))
    com.setReference(com.reference())
    assert np.allclose(com.referenceVelocity(), 0.0)
    posture = Postural(coman)
    posture.setReference(coman.getJointPosition(), np.ones(coman.nv()))
    posture.setReference(coman.getJointPosition())
    assert np.allclose(posture.referenceVelocity(), 0.0)


def test_coordinates_by_name(coman):
    names = coman.vNames()
    assert names[:6] == ["base_x", "base_y", "base_z", "base_wx", "base_wy", "base_wz"]
    assert coman.qNames()[:7] == ["base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"]
    q = mot.model.q_of(coman, {"LKneeSag": 1.0, "base_z": 0.5})
    assert q[coman.jointIndexQ("LKneeSag")] == 1.0 and q[2] == 0.5
    neutral = coman.neutral()
    others = [i for i in range(coman.nq()) if i not in (2, coman.jointIndexQ("LKneeSag"))]
    assert np.array_equal(q[others], neutral[others])
    start = coman.getJointPosition()
    q2 = mot.model.q_of(coman, {"RKneeSag": 0.3}, start)
    assert q2[coman.jointIndexQ("RKneeSag")] == 0.3 and q2[coman.jointIndexQ("LKneeSag")] == start[coman.jointIndexQ("LKneeSag")]
    v = mot.model.v_of(coman, {"base_wz": 0.2, "LKneeSag": -1.0})
    assert v[5] == 0.2 and v[coman.jointIndexV("LKneeSag")] == -1.0 and np.count_nonzero(v) == 2
    d = mot.model.q_dict(coman, q)
    assert list(d)[:3] == ["base_x", "base_y", "base_z"] and d["LKneeSag"] == 1.0 and len(d) == coman.nq()
    assert mot.model.v_dict(coman, v)["base_wz"] == 0.2
    with pytest.raises(ValueError, match="LKneeSag"):  # unknown names suggest the closest
        mot.model.q_of(coman, {"LKneeSagg": 1.0})
    with pytest.raises(ValueError, match="size"):
        mot.model.q_dict(coman, np.zeros(3))


def test_postural_joints_only_leaves_the_base_free(coman):
    all_rows = Postural(coman)
    joints = Postural(coman, coordinates="joints")
    assert all_rows.coordinates() == "all" and joints.coordinates() == "joints"
    assert all_rows.rows() == coman.nv() and joints.rows() == coman.nv() - 6
    q_ref = coman.getJointPosition().copy()
    q_ref[2] += 0.1                       # the base 10 cm higher
    q_ref[coman.jointIndexQ("LKneeSag")] += 0.2
    for t in (all_rows, joints):
        t.setReference(q_ref)
        t.update()
    assert np.allclose(joints.A()[:, :6], 0.0) and np.allclose(joints.A()[:, 6:], np.eye(coman.nv() - 6))
    assert np.isclose(all_rows.b()[2], all_rows.gain * 0.1)     # All pulls the base up
    k = coman.jointIndexV("LKneeSag")
    assert np.isclose(joints.b()[k - 6], joints.gain * 0.2) and np.isclose(all_rows.b()[k], all_rows.gain * 0.2)
    assert joints.error().shape == (coman.nv() - 6,)
    with pytest.raises(ValueError, match="coordinates"):
        Postural(coman, coordinates="base")


def test_readable_names_gain_and_global_constraints(panda):
    hand = Cartesian(panda, "panda_hand", name="hand")
    hand.gain = 3.0
    assert hand.gain == 3.0
    hand.setLambda(2.0)
    assert hand.gain == 2.0
    assert not hasattr(hand, "lambda_")
    stack = mot.stack.AutoStack(hand / Postural(panda) << VelocityLimits(panda))
    p = stack.problem()
    assert p.global_constraints.rows() == 0 and not hasattr(p, "global_")


def test_level_multipliers_are_the_kkt_prices(panda):
    # One level, a posture asking for 10x the velocity limits: every bound is active, and the multipliers
    # satisfy the level's stationarity (H x + g + z = 0, H = AᵀA + λI, g = −Aᵀb) with the right signs.
    posture = Postural(panda)
    q_ref = panda.getJointPosition() + 10.0 * panda.vMax() / posture.gain
    posture.setReference(q_ref)
    stack = mot.stack.AutoStack(posture << VelocityLimits(panda))
    stack.update()
    solver = mot.solvers.Ihqp(stack)
    status, v = solver.solve(stack)
    assert status == mot.solvers.Status.Optimal
    assert solver.levelSolved(0)
    rows, bounds = solver.levelMultipliers(0)
    p = stack.problem()
    A, b = p.levels[0].A, p.levels[0].b
    lam = solver.options().regularization
    gradient = A.T @ (A @ v - b) + lam * v
    # rows: the global constraints, then level 0's local ones (VelocityLimits here)
    C = np.vstack([p.global_constraints.C, p.levels[0].constraints.C])
    assert C.shape == (rows.shape[0], p.n) and rows.shape[0] == panda.nv()
    residual = gradient + C.T @ rows + bounds
    assert np.linalg.norm(residual) < 1e-6 * (1 + np.linalg.norm(gradient))
    pushed = np.abs(b) > 1e-9
    # at the side b pushes towards: z ≥ 0 at an upper side (b > 0), ≤ 0 at a lower one
    assert np.all((bounds[pushed] + (C.T @ rows)[pushed]) * np.sign(b[pushed]) >= -1e-9)
    assert np.any(np.abs(bounds) + np.abs(C.T @ rows) > 1e-3)


def test_the_safe_pattern_brakes_on_a_failed_solve(panda):
    # A hand pose held as a hard equality that needs 100x the velocity limits: the solve fails, solve()
    # hands back the last good solution, and afterSolve replaces it by the safe fallback (zero here: within
    # every bound), which is what the README's loop applies.
    posture = Postural(panda)
    hand = Cartesian(panda, "panda_hand", name="hand")
    stack = mot.stack.AutoStack((posture << VelocityLimits(panda)) << hand)
    solver = mot.solvers.Ihqp(stack)
    stack.update()
    status, v = solver.solve(stack)
    assert status == mot.solvers.Status.Optimal
    target = hand.reference()
    target[:3, 3] += [10.0, 0, 0]
    hand.setReference(target)
    stack.update()
    status, v = solver.solve(stack)
    assert status != mot.solvers.Status.Optimal
    applied, fallback = stack.afterSolve(status, v)
    assert fallback and np.allclose(applied, 0.0)


def test_self_collision_and_obstacles_from_python(models_dir):
    import os
    urdf = os.path.join(models_dir, "panda", "panda.urdf")
    panda = mot.model.loadModel(urdf)
    q = 0.5 * (panda.qMin() + panda.qMax())
    panda.setJointPosition(q)
    panda.update()
    geometry = mot.collision.RobotGeometry(panda, urdf, radius={"panda_link4": 0.05})
    assert all(s.size[0] == 0.05 for s in geometry.links()["panda_link4"])
    self = mot.constraints.velocity.SelfCollision(panda, geometry, d_s=0.02, d_i=0.3)
    self.update()
    assert self.minimumDistance() > 0.02 and self.pairs() > 0
    # Pairs closer than d_s at construction: dropped by name with their distance, or kept.
    wide = mot.constraints.velocity.SelfCollision(panda, geometry, d_s=0.2, d_i=0.3)
    dropped = wide.droppedPairs()
    assert dropped and all(isinstance(n, str) and "/" in n and d < 0.2 for n, d in dropped)
    assert wide.linkPairs() + len(dropped) == wide.candidatePairs()
    a, b = dropped[0][0].split("/")
    assert len(mot.constraints.velocity.SelfCollision(panda, geometry, d_s=0.2, d_i=0.3, keep=[(a, b)]).droppedPairs()) == len(dropped) - 1
    assert mot.constraints.velocity.SelfCollision(panda, geometry, d_s=0.2, d_i=0.3, keep_all=True).droppedPairs() == []
    hand = panda.getPose("panda_hand")
    top = np.eye(4)
    top[:3, 3] = hand[:3, 3] - [0, 0, 0.3]
    table = mot.collision.Shape.box([0.6, 0.6, 0.05], top)
    avoid = mot.constraints.velocity.CollisionAvoidance(panda, geometry, [table], links=["panda_hand"], d_i=0.5)
    avoid.update()
    assert 0.1 < avoid.minimumDistance() < 0.3 and avoid.closestPair().startswith("panda_hand/")
    assert mot.constraints.velocity.StaticStability is mot.constraints.velocity.ConvexHull
    with pytest.raises(ValueError, match="d_i must be > d_s"):
        mot.constraints.velocity.SelfCollision(panda, geometry, d_s=0.2, d_i=0.1)


def test_admittance_from_python(models_dir):
    import os
    coman = mot.model.loadModel(os.path.join(models_dir, "coman", "coman.urdf"),
                                srdf_path=os.path.join(models_dir, "coman", "coman.srdf"))
    assert coman.forceTorqueSensors() == ["l_leg_ft", "r_leg_ft", "l_arm_ft", "r_arm_ft"]
    q = coman.neutral()
    coman.setJointPosition(q)
    coman.update()
    hand = mot.tasks.velocity.CartesianAdmittance(coman, "l_arm_ft", "l_arm_ft", 1e-3, name="hand")
    hand.setCompliance([0.002, 0.002, 0.002, 0, 0, 0])
    hand.setCutoffFrequency(float("inf"))
    hand.setLambda(0.0)
    R = coman.getPose("l_arm_ft")[:3, :3]
    hand.setMeasuredWrench(np.concatenate([R.T @ [10.0, 0, 0], [0, 0, 0]]))
    hand.update()
    assert np.allclose(hand.b(), [0.02, 0, 0, 0, 0, 0], atol=1e-12)  # C·F, world axes
    assert np.allclose(hand.taskWrench()[:3], [10, 0, 0], atol=1e-12)
    with pytest.raises(ValueError, match="l_arm_ft"):
        mot.tasks.velocity.CartesianAdmittance(coman, "l_arm_ft", "l_arm_fx", 1e-3, name="bad")
    with pytest.raises(ValueError, match="compliance"):
        hand.setCompliance([-1, 0, 0, 0, 0, 0])

    arm = mot.tasks.velocity.JointAdmittance(coman, 1e-3, measurement="external_torque")
    c = np.zeros(coman.nv())
    c[coman.jointIndexV("LElbj")] = 0.1
    arm.setCompliance(c)
    arm.setCutoffFrequency(float("inf"))
    arm.setLambda(0.0)
    tau = np.zeros(coman.nv())
    tau[coman.jointIndexV("LElbj")] = 2.0
    arm.setMeasuredTorque(tau)
    arm.update()
    assert abs(arm.b()[coman.jointIndexV("LElbj")] - 0.2) < 1e-12

    options = mot.sim.Options()
    options.ft_sensors = ["l_arm_ft"]
    sim = mot.sim.Simulator(os.path.join(models_dir, "coman", "coman.urdf"), options, coman)
    sim.reset(q)
    sim.setExternalWrench("l_arm_ft", [0, 0, -5.0, 0, 0, 0])
    for _ in range(200):
        sim.setReference(q, np.zeros(coman.nv()))
        sim.step()
    assert sim.forceTorqueSensors() == 1 and sim.forceTorqueSensorLink(0) == "l_arm_ft"
    coman.setJointPosition(sim.q())
    coman.update()
    R = coman.getPose("l_arm_ft")[:3, :3]
    assert np.allclose(sim.forceTorque(0)[:3], R.T @ [0, 0, -5.0], atol=1e-5)


def test_torque_limits_from_python(panda):
    k = mot.constraints.velocity.TorqueLimits(panda, 1e-3, scale=0.5, wrench_links=["panda_hand"])
    k.update()
    v = np.zeros(panda.nv())
    M = panda.getInertiaMatrix()
    h = panda.getNonlinearTerms()
    assert np.allclose(k.torque(v), h, atol=1e-9)
    v[1] = 0.01
    assert np.allclose(k.torque(v), M @ v / 1e-3 + h, atol=1e-9)
    assert abs(k.load(v) - np.max(np.abs(k.torque(v))[:7] / (0.5 * panda.effortMax()[:7]))) < 1e-12
    with pytest.raises(ValueError, match="scale"):
        mot.constraints.velocity.TorqueLimits(panda, 1e-3, scale=0.0)


def test_mesh_shapes_from_python(tmp_path, panda):
    obj = tmp_path / "cube.obj"
    corners = [(x, y, z) for z in (-0.05, 0.05) for y in (-0.05, 0.05) for x in (-0.05, 0.05)]
    obj.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in corners) +
                   "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n")
    cube = mot.collision.Shape.mesh(str(obj), scale=[2, 1, 1])
    assert cube.type == "mesh" and cube.vertices.shape == (8, 3)
    assert np.allclose(cube.size, [0.2, 0.1, 0.1])
    (tmp_path / "cube.xyz").write_text("1 2 3\n")
    with pytest.raises(ValueError, match="unknown mesh format"):
        mot.collision.Shape.mesh(str(tmp_path / "cube.xyz"))
    (tmp_path / "cube.ply").write_text("ply\n")
    with pytest.raises(ValueError, match="cube.ply': assimp cannot read it"):
        mot.collision.Shape.mesh(str(tmp_path / "cube.ply"))

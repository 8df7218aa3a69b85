# The Math of Tasks in Python: same structure and same solutions as the C++ operators.
import numpy as np
import pytest

import mot
from mot.constraints import Constant as ConstantConstraint
from mot.stack import AutoStack, Level, Stack
from mot.solvers import Ehqp, Ihqp, IhqpOptions, Status
from mot.tasks import Aggregated, Constant, SubTask

N = 6


def random_task(rng, name, rows, n=N):
    return Constant(name, rng.normal(size=(rows, n)), rng.normal(size=rows))


def solve(expr, regularization=1e-14):
    auto = AutoStack(expr)
    solver = Ihqp(auto, IhqpOptions(regularization=regularization))
    status, x = solver.solve(auto)
    assert status == Status.Optimal
    return x, auto


def test_weighted_sum_is_weighted_least_squares():
    rng = np.random.default_rng(10)
    a, b = random_task(rng, "a", 4), random_task(rng, "b", 5)
    agg = 2.0 * a + 0.5 * b
    assert isinstance(agg, Aggregated) and agg.rows() == 9
    agg.update()
    np.testing.assert_array_equal(agg.A(), np.vstack([a.A(), b.A()]))
    np.testing.assert_array_equal(agg.b(), np.concatenate([a.b(), b.b()]))
    np.testing.assert_allclose(agg.W(), np.diag([2.0] * 4 + [0.5] * 5), atol=1e-15)
    x, _ = solve(agg)
    # hand-built: min 2‖A_a x − b_a‖² + 0.5‖A_b x − b_b‖²
    A = np.vstack([np.sqrt(2.0) * a.A(), np.sqrt(0.5) * b.A()])
    y = np.concatenate([np.sqrt(2.0) * a.b(), np.sqrt(0.5) * b.b()])
    np.testing.assert_allclose(x, np.linalg.lstsq(A, y, rcond=None)[0], atol=1e-9)
    # the cost of the aggregate is the weighted sum of the costs
    assert agg.computeCost(x) == pytest.approx(2.0 * a.computeCost(x) + 0.5 * b.computeCost(x), rel=1e-12)
    # w * task leaves the task itself unchanged
    a.update()
    np.testing.assert_array_equal(a.W(), np.eye(4))


def test_numpy_scalar_times_task():
    rng = np.random.default_rng(11)
    a = random_task(rng, "a", 3)
    scaled = np.float64(3.0) * a
    assert isinstance(scaled, Aggregated)
    scaled.update()
    np.testing.assert_allclose(scaled.W(), 3.0 * np.eye(3))


def test_strict_priority_keeps_the_higher_level_optimum():
    rng = np.random.default_rng(12)
    high = random_task(rng, "high", 3)   # 3 rows on 6 variables: 3 free directions left
    low = random_task(rng, "low", 6)     # full rank and conflicting with high
    x, auto = solve(high / low)
    assert auto.levels() == 2
    high.update()
    low.update()
    # the higher level is solved exactly, as if alone
    x_high, _ = solve(Stack(high))
    np.testing.assert_allclose(high.A() @ x, high.b(), atol=1e-9)
    np.testing.assert_allclose(high.A() @ x - high.b(), high.A() @ x_high - high.b(), atol=1e-9)
    # the lower level is optimal within the null space of the higher: x = x0 + Z y
    x0 = np.linalg.lstsq(high.A(), high.b(), rcond=None)[0]
    Z = np.linalg.svd(high.A())[2][3:].T
    y = np.linalg.lstsq(low.A() @ Z, low.b() - low.A() @ x0, rcond=None)[0]
    np.testing.assert_allclose(x, x0 + Z @ y, atol=1e-8)
    # the lower level alone would do better (it really conflicts), and worse than the hierarchy for high
    x_low, _ = solve(Stack(low))
    assert low.computeCost(x_low) < low.computeCost(x) - 1e-3
    # eHQP gives the same answer on this equality-only problem
    status, xe = Ehqp(auto).solve(auto)
    assert status == Status.Optimal
    np.testing.assert_allclose(xe, x, atol=1e-8)


def test_subtask_selects_rows():
    rng = np.random.default_rng(13)
    a = random_task(rng, "a", 5)
    sub = a % [4, 0, 2]
    assert isinstance(sub, SubTask) and sub.selectedRows() == [4, 0, 2]
    sub.update()
    np.testing.assert_array_equal(sub.A(), a.A()[[4, 0, 2]])
    np.testing.assert_array_equal(sub.b(), a.b()[[4, 0, 2]])
    assert (a % range(2)).rows() == 2


def test_plus_is_cpps_aggregate_and_nests():
    """`+` binds C++'s aggregate(a, b). Python holds both operands, so none is a temporary to splice:
    `a + b + c` nests, with the flat sum's A, b, W; Aggregated([a, b, c]) is the flat one."""
    rng = np.random.default_rng(14)
    a, b, c = (random_task(rng, n, 2) for n in "abc")
    nested, flat = a + b + c, Aggregated([a, b, c])
    assert [t.name() for t in flat.children()] == ["a", "b", "c"]
    assert [t.name() for t in nested.children()] == ["a+b", "c"]
    for t in (nested, flat):
        t.update()
    for get in ("A", "b", "W"):
        np.testing.assert_allclose(getattr(nested, get)(), getattr(flat, get)(), atol=0)
    named = a + b          # an operand is kept as a child: changing it later still acts
    later = named + c
    assert later.children()[0] is named
    named.setWeight(4.0)
    later.update()
    np.testing.assert_allclose(later.W(), np.diag([4.0] * 4 + [1.0] * 2))


def test_constraint_sum_intersects_bounds_and_deduplicates():
    lo1, hi1 = -np.ones(N), np.ones(N)
    lo2, hi2 = np.full(N, -2.0), np.full(N, 0.5)
    c1, c2 = ConstantConstraint("c1", lo1, hi1), ConstantConstraint("c2", lo2, hi2)
    both = c1 + c2
    both.update()
    np.testing.assert_array_equal(both.lowerBound(), -np.ones(N))
    np.testing.assert_array_equal(both.upperBound(), np.full(N, 0.5))
    assert len((c1 + c1).childConstraints()) == 1
    assert len((c1 + c2 + c1).childConstraints()) == 2
    rows = ConstantConstraint("rows", np.ones((1, N)), [-1.0], [1.0])
    sub = (c1 + rows) % [0, N]  # bound of x_0 and the general row
    sub.update()
    assert sub.rows() == 1 and sub.lowerBound()[0] == -1 and np.isinf(sub.lowerBound()[1])


def test_local_and_global_constraints():
    rng = np.random.default_rng(15)
    a, b = random_task(rng, "a", 2), random_task(rng, "b", 3)
    box = ConstantConstraint("box", -np.ones(N), np.ones(N))
    row = ConstantConstraint("row", np.ones((1, N)), [-0.1], [0.1])
    local = a << row
    assert isinstance(local, Level) and local.constraints[0] is row
    stack = (local / b) << box << b  # box and the task b as a global equality
    assert isinstance(stack, Stack) and len(stack) == 2
    glob = stack.globalConstraints()
    assert glob[0] is box and isinstance(glob[1], mot.constraints.TaskToConstraint)
    assert glob[1].type() == mot.constraints.TaskToConstraint.Type.Equality
    auto = AutoStack(stack)
    p = auto.problem()
    assert p.n == N and len(p.levels) == 2
    assert p.levels[0].constraints.rows() == 1 and p.levels[1].constraints.rows() == 0
    assert p.global_constraints.rows() == 3 and p.lower_bound.shape == (N,)
    # `a / b << c` makes c global, `a / (b << c)` local to b (precedence as in C++)
    assert len((a / b << row).globalConstraints()) == 1
    s2 = a / (b << row)
    assert len(s2.globalConstraints()) == 0 and len(s2.levels()[1].constraints) == 1


def test_the_readme_expression_builds_the_cpp_hierarchy(coman):
    from mot.constraints.velocity import JointLimits, VelocityLimits
    from mot.tasks.velocity import Cartesian, CoM, Postural
    lfoot, rfoot = Cartesian(coman, "l_sole", name="LFoot"), Cartesian(coman, "r_sole", name="RFoot")
    lwrist, rwrist = Cartesian(coman, "l_wrist", "Waist", name="LWrist"), Cartesian(coman, "r_wrist", "Waist", name="RWrist")
    com, posture = CoM(coman), Postural(coman)
    joint_limits, velocity_limits = JointLimits(coman, 0.001), VelocityLimits(coman)
    stack = ((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits << velocity_limits
    assert [l.task.name() for l in stack.levels()] == ["LFoot+RFoot", "com", "LWrist+RWrist", "postural"]
    assert [c.name() for c in stack.globalConstraints()] == ["joint_limits", "velocity_limits"]
    auto = AutoStack(stack)
    order = [t.name() for t in auto.tasksInUpdateOrder()]
    assert order.index("LFoot") < order.index("LFoot+RFoot")
    assert [c.name() for c in auto.constraintsInUpdateOrder()] == ["joint_limits", "velocity_limits"]
    p = auto.problem()
    assert [lv.rows() for lv in p.levels] == [12, 3, 12, coman.nv()]
    lv = p.levels[0]
    assert not lv.A.flags.writeable and lv.A.shape == (12, coman.nv())
    A_before = lv.A.copy()
    np.testing.assert_array_equal(lv.A, np.vstack([lfoot.A(), rfoot.A()]))
    # the views are refilled in place by update()
    q = coman.getJointPosition().copy()
    q[coman.jointIndexQ("LKneeSag")] += 0.3
    coman.setJointPosition(q)
    coman.update()
    auto.update()
    assert not np.allclose(lv.A, A_before)
    np.testing.assert_array_equal(lv.A, np.vstack([lfoot.A(), rfoot.A()]))
    np.testing.assert_array_equal(p.lower_bound, np.maximum(joint_limits.lowerBound(), velocity_limits.lowerBound()))


def test_task_views_and_setters(panda):
    from mot.tasks.velocity import Postural
    posture = Postural(panda)
    A = posture.A()
    assert not A.flags.writeable
    posture.update()
    np.testing.assert_array_equal(A, np.eye(panda.nv()))  # a view: it sees the update
    q_ref = panda.neutral() + 0.1
    posture.setReference(q_ref)
    posture.setLambda(2.0)
    posture.update()
    np.testing.assert_allclose(posture.b(), 2.0 * 0.1 * np.ones(panda.nv()), atol=1e-12)
    mask = [True] * panda.nv()
    mask[1] = False
    posture.setActiveJointsMask(mask)
    posture.update()
    assert np.all(posture.A()[:, 1] == 0) and posture.A()[1, 0] == 0 and posture.A()[0, 0] == 1
    W = np.diag(np.arange(1.0, panda.nv() + 1))
    posture.setWeight(W)
    np.testing.assert_array_equal(posture.W(), W)
    posture.setActive(False)
    posture.update()
    assert not posture.isActive() and np.all(posture.A() == 0) and np.all(posture.b() == 0)


def test_tasks_keep_their_model_alive(models_dir):
    import gc
    import os

    def build():  # the model's Python object dies with this frame; the stack's tasks still reference it
        model = mot.model.loadModel(os.path.join(models_dir, "panda", "panda.urdf"))
        model.setJointPosition(model.neutral())
        model.update()
        posture = mot.tasks.velocity.Postural(model)
        contacts = mot.force.Contacts(model, ["panda_leftfinger", "panda_rightfinger"])
        joint_limits = mot.constraints.velocity.JointLimits(model, 0.01)
        return AutoStack(posture << joint_limits), mot.tasks.force.CoM(contacts)  # both read the model

    auto, force_com = build()
    gc.collect()
    auto.update()
    force_com.update()
    assert auto.problem().levels[0].A.shape == (9, 9) and force_com.n() == 12

"""mot.io: the problem files' registered types are the C++ loader's (mot/io/schema.h), and the Python module
offers a class for each of them under the same name."""
import os

import mot

HERE = os.path.dirname(__file__)


def test_the_registry_is_the_loaders_and_the_document():
    types = mot.io.problemTypes()
    assert len(types) >= 40
    names = {(t["family"], t["kind"], t["name"]) for t in types}
    assert ("acceleration", "task", "Contact") in names
    assert ("velocity", "constraint", "SelfCollision") in names
    com = next(t for t in types if t["family"] == "acceleration" and t["name"] == "CoM")
    assert com["header"] == "mot/tasks/acceleration/com.h"
    assert [k for k, _ in com["keys"]] == ["reference", "kp", "kd"]
    assert [k for k, _ in mot.io.commonKeys("constraint")] == ["type", "active", "indices"]
    with open(os.path.join(HERE, "..", "..", "docs", "problem_file_types.md"), encoding="utf-8") as f:
        assert f.read() == mot.io.schemaMarkdown()


# Types registered under a file name that differs from the Python class's (the C++ class's) name.
PYTHON_NAMES = {"StaticStability": "ConvexHull"}


def test_every_registered_type_has_its_python_class():
    missing = []
    for t in mot.io.problemTypes():
        kind = "tasks" if t["kind"] == "task" else "constraints"
        # The header says where the type lives: mot/tasks/force/wrenches.h -> mot.tasks.force.
        parts = t["header"].split("/")
        module = getattr(getattr(mot, parts[1]), parts[2]) if parts[1] == kind else None
        name = PYTHON_NAMES.get(t["name"], t["name"])
        if t["name"] == "DynamicFeasibility" and t["kind"] == "constraint":
            continue  # the task of that name as a constraint (TaskToConstraint), not a class of its own
        if module is None or not hasattr(module, name):
            missing.append(f'{t["family"]} {t["kind"]} {t["name"]} ({t["header"]})')
    assert not missing, "registered types without a Python class: " + ", ".join(missing)


def test_load_problem_gives_the_file_and_keeps_it_alive():
    import gc
    import numpy as np

    path = os.path.join(HERE, "..", "..", "examples", "torque_squat.yaml")
    p = mot.io.loadProblem(path)
    assert p.variablesName() == "inverse_dynamics" and p.isInverseDynamics()
    assert p.levelLabels() == ["LSole + RSole + Upright", "CoM", "Posture + Forces"]
    assert p.layout().n() == 47 and p.contacts().n() == 12
    assert p.run()["cycles"] == 5001
    model, com = p.model(), p.task("CoM")
    assert isinstance(com, mot.tasks.acceleration.CoM)
    p.update()
    status, x = p.solve()
    assert status == mot.solvers.Status.Optimal and x.shape == (47,)
    # The model and the task outlive the problem's Python object: they hold the problem.
    del p
    gc.collect()
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    com.update()
    assert com.A().shape == (3, 35)
    # Overrides as mot's --solver and --stack, and errors by name.
    q = mot.io.loadProblem(os.path.join(HERE, "..", "..", "examples", "squat.yaml"), solver="eHQP",
                           stack="(LFoot + RFoot) / CoM")
    assert q.solverName() == "eHQP" and q.levelLabels() == ["LFoot + RFoot", "CoM"]
    q.update()
    assert q.solve()[0] == mot.solvers.Status.Optimal
    for kwargs, part in (({"solver": "iHQ"}, "iHQP"), ({"stack": "LFoot / Nope"}, "Nope")):
        try:
            mot.io.loadProblem(path, **kwargs)
            raise AssertionError("loaded")
        except ValueError as e:
            assert part in str(e)


def test_step_is_the_whole_cycle_and_matches_the_three_calls():
    # examples/squat.yaml for 300 cycles, once with step() and once with update(), solve(), afterSolve():
    # the same numbers; without afterSolve the memory of MinimumAcceleration and JointLimits never advances.
    import numpy as np

    path = os.path.join(HERE, "..", "..", "examples", "squat.yaml")

    def drift(loop):
        p = mot.io.loadProblem(path)
        model, q0 = p.model(), p.initialConfiguration()
        q, dt = q0.copy(), p.run()["dt"]
        for k in range(300):
            p.setTime(k * dt)
            model.setJointPosition(q)
            if loop == "step":
                status, v, fallback = p.step()
                assert status == mot.solvers.Status.Optimal and not fallback
            else:
                p.update()
                status, v = p.solve()
                if loop == "three":
                    v, fallback = p.afterSolve(status, v)
            q = model.integrate(q, v, dt)
        return np.linalg.norm(q - q0)

    step, three, without = drift("step"), drift("three"), drift("without")
    assert step == three
    assert abs(step - without) > 1e-3


def test_autostack_step_advances_an_admittance_once_per_cycle(panda):
    import numpy as np
    from mot.tasks.velocity import CartesianAdmittance

    hand = CartesianAdmittance(panda, "panda_hand", "panda_hand", 1e-3, name="hand")
    hand.setCompliance(np.array([0.01, 0, 0, 0, 0, 0]))
    hand.setCutoffFrequency(float("inf"))
    R = panda.getPose("panda_hand")[:3, :3]
    hand.setMeasuredWrench(np.concatenate([R.T @ np.array([5.0, 0, 0]), np.zeros(3)]))
    stack = mot.stack.AutoStack(hand)
    solver = mot.solvers.Ehqp(stack)
    stack.update()
    stack.update()  # pure: still one cycle's displacement
    assert abs(hand.displacement()[0] - 1e-3 * 0.05) < 1e-15
    for k in range(1, 4):
        status, v, fallback = stack.step(solver)
        assert status == mot.solvers.Status.Optimal and not fallback and v.shape == (panda.nv(),)
        assert abs(hand.displacement()[0] - k * 1e-3 * 0.05) < 1e-15


def test_solve_report_is_the_commands_json():
    # The same report as `mot solve` prints (mot/io/solve_json.h), from one C++ function.
    import json
    import subprocess

    path = os.path.join(HERE, "..", "..", "examples", "two_rocks.yaml")
    report = mot.io.loadProblem(path).solveReport()
    app = os.path.join(HERE, "..", "..", "build", "release", "apps", "mot")
    if not os.path.exists(app):
        import pytest
        pytest.skip("the mot command is not built next to this module")
    printed = json.loads(subprocess.run([app, "solve", path], capture_output=True, text=True, check=True).stdout)
    assert report["status"] == printed["status"] == "Optimal"
    assert report["solution"] == printed["solution"]
    assert report["wrenches"] == printed["wrenches"]
    for key in ("file", "model", "problem", "solver", "stack", "n", "levels", "constraint_violation"):
        assert report[key] == printed[key], key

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

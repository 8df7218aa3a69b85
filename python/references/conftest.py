# The independent references (Pinocchio, MuJoCo's own Python bindings), run by the project's .venv interpreter
# (requirements.txt pins them). MOT_MODELS_DIR is set by ctest; the built module is on PYTHONPATH.
import os

import numpy as np

MODELS = os.environ.get("MOT_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "models"))


def random_q(model, rng):
    """Joints uniform within their limits (±π where unbounded); on a floating base, a random base pose."""
    q = model.neutral()
    lo, hi = model.qMin(), model.qMax()
    first = 7 if model.isFloatingBase() else 0
    for i in range(first, model.nq()):
        q[i] = rng.uniform(max(lo[i], -np.pi), min(hi[i], np.pi))
    if model.isFloatingBase():
        q[:3] = rng.normal(size=3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
    return q

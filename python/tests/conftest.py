# Shared fixtures: the robot models of ../shared/models (MOT_MODELS_DIR, set by ctest).
import os

import numpy as np
import pytest

import mot

MODELS = os.environ.get("MOT_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "models"))


@pytest.fixture(scope="session")
def models_dir():
    assert os.path.isdir(MODELS), f"robot models not found at {MODELS} (set MOT_MODELS_DIR)"
    return MODELS


@pytest.fixture
def panda(models_dir):
    model = mot.model.loadModel(os.path.join(models_dir, "panda", "panda.urdf"))
    model.setJointPosition(model.neutral())
    model.update()
    return model


@pytest.fixture
def coman(models_dir):
    """COMAN, floating base, in the bent posture of examples/squat_paper.cpp, updated."""
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    model.setJointPosition(bent_posture(model))
    model.update()
    return model


def bent_posture(model):
    q = model.neutral()
    for knee in ("LKneeSag", "RKneeSag"):
        q[model.jointIndexQ(knee)] = 1.0
    for joint in ("LHipSag", "RHipSag", "LAnkSag", "RAnkSag"):
        q[model.jointIndexQ(joint)] = -0.5
    return q


def random_configuration(model, rng, spread=1.0):
    """Joints uniform within their limits (clipped to ±spread around 0); on a floating base, a random pose."""
    q = model.neutral()
    lo, hi = model.qMin(), model.qMax()
    first = 7 if model.isFloatingBase() else 0
    for i in range(first, model.nq()):
        q[i] = rng.uniform(max(lo[i], -spread), min(hi[i], spread))
    if model.isFloatingBase():
        q[:3] += rng.normal(scale=0.1, size=3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
    return q

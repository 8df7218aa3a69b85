# The independent references (Pinocchio, MuJoCo's own Python bindings), run by the project's .venv interpreter
# (requirements.txt pins them). MOT_MODELS_DIR is set by ctest; the built module is on PYTHONPATH.
import os

MODELS = os.environ.get("MOT_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "models"))

# MuJoCo 3 from its PyPI wheel (requirements.txt), installed by scripts/deps.sh into the project's virtual
# environment: the wheel carries the C library (mujoco/libmujoco.so.X.Y.Z) and its headers (mujoco/include).
# Defines the imported target mujoco::mujoco and MOT_MUJOCO_VERSION, MOT_MUJOCO_LIBRARY_DIR.
# MOT_PYTHON_VENV: the environment to look in (default: <source>/.venv).
set(MOT_PYTHON_VENV "${PROJECT_SOURCE_DIR}/.venv" CACHE PATH "The virtual environment holding MuJoCo's wheel")
file(GLOB _mot_mujoco_libs "${MOT_PYTHON_VENV}/lib/python3*/site-packages/mujoco/libmujoco.so.*")
list(LENGTH _mot_mujoco_libs _mot_mujoco_count)
if(NOT _mot_mujoco_count EQUAL 1)
  message(FATAL_ERROR "MuJoCo: expected one libmujoco.so.* in ${MOT_PYTHON_VENV}/lib/python3*/site-packages/mujoco, "
                      "found ${_mot_mujoco_count} (${_mot_mujoco_libs}). Run scripts/deps.sh, which installs "
                      "requirements.txt into .venv, or set MOT_PYTHON_VENV.")
endif()
list(GET _mot_mujoco_libs 0 _mot_mujoco_lib)
get_filename_component(MOT_MUJOCO_LIBRARY_DIR "${_mot_mujoco_lib}" DIRECTORY)
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+$" MOT_MUJOCO_VERSION "${_mot_mujoco_lib}")
if(MOT_MUJOCO_VERSION VERSION_LESS 3.0 OR NOT EXISTS "${MOT_MUJOCO_LIBRARY_DIR}/include/mujoco/mujoco.h")
  message(FATAL_ERROR "MuJoCo: ${_mot_mujoco_lib} is not MuJoCo 3 with its headers (include/mujoco/mujoco.h)")
endif()
add_library(mujoco::mujoco SHARED IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${_mot_mujoco_lib}"
  IMPORTED_SONAME "libmujoco.so.${MOT_MUJOCO_VERSION}"
  INTERFACE_INCLUDE_DIRECTORIES "${MOT_MUJOCO_LIBRARY_DIR}/include")
message(STATUS "MuJoCo ${MOT_MUJOCO_VERSION} (wheel): ${_mot_mujoco_lib}")

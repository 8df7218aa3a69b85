# The Python module `mot` (pybind11 + numpy): the C++ API with the same names, Math of Tasks operators included.
# Built into ${PROJECT_BINARY_DIR}/python so that `PYTHONPATH=<build>/python python3 -c "import mot"` works.
# Skipped (with a message) when Python 3 or pybind11 is missing: the C++ library does not need them.
# Debian's interpreter by default, its numpy and pytest (another python3 may come first on PATH); pybind11's
# headers from the project's .venv (requirements.txt: a pybind11 that supports numpy 1 and 2 alike, so the
# same module serves Debian's python3 and the .venv's).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the mot module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development)
if(NOT Python3_FOUND)
  message(STATUS "mot Python module: Python3 (interpreter + development files) not found, skipped")
  return()
endif()
file(GLOB _mot_pybind11_dir "${MOT_PYTHON_VENV}/lib/python3*/site-packages/pybind11/share/cmake/pybind11")
find_package(pybind11 2.12 CONFIG QUIET HINTS ${_mot_pybind11_dir} NO_DEFAULT_PATH)
if(NOT pybind11_FOUND)
  message(STATUS "mot Python module: pybind11 >= 2.12 not found in ${MOT_PYTHON_VENV} (scripts/deps.sh installs it), skipped")
  return()
endif()
message(STATUS "mot Python module: pybind11 ${pybind11_VERSION} (${pybind11_DIR})")

file(GLOB MOT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (it only slows the build on small machines; the hot loops are in libmot).
pybind11_add_module(mot_python NO_EXTRAS ${MOT_PYTHON_SOURCES})
target_link_libraries(mot_python PRIVATE mot)
target_compile_options(mot_python PRIVATE -Wall -Wextra)
set_target_properties(mot_python PROPERTIES
  OUTPUT_NAME mot
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# Installed with the library (`cmake --install`): into <prefix>/lib/python3.X/dist-packages, which Debian's
# python3 has on sys.path for the prefix /usr/local (for /usr: lib/python3/dist-packages, Debian's own place;
# any other prefix: PYTHONPATH=<prefix>/lib/python3.X/dist-packages). It finds libmot by a relative RPATH.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(MOT_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING "Where the mot Python module installs, relative to the prefix")
set(MOT_PYTHON_INSTALL_DIR ${MOT_PYTHON_INSTALL_DIR} PARENT_SCOPE)
file(RELATIVE_PATH py_to_lib ${CMAKE_INSTALL_PREFIX}/${MOT_PYTHON_INSTALL_DIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(mot_python PROPERTIES INSTALL_RPATH "$ORIGIN/${py_to_lib}")
install(TARGETS mot_python LIBRARY DESTINATION ${MOT_PYTHON_INSTALL_DIR})

if(MOT_BUILD_TESTS)
  # pytest on the built module; -p no:cacheprovider keeps the source tree free of .pytest_cache.
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MOT_MODELS_DIR=${PROJECT_SOURCE_DIR}/../shared/models"
    TIMEOUT 900 LABELS python)
  # The independent references (Pinocchio, MuJoCo's Python bindings) from requirements.txt, with the
  # project's .venv interpreter (cmake/mujoco_wheel.cmake: MOT_PYTHON_VENV), on the same built module.
  add_test(NAME python.references
    COMMAND ${MOT_PYTHON_VENV}/bin/python -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/references)
  set_tests_properties(python.references PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MOT_MODELS_DIR=${PROJECT_SOURCE_DIR}/../shared/models"
    TIMEOUT 900 LABELS python)
endif()

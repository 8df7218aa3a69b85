# Tests: one GoogleTest binary per folder (tests/<area>/*.cpp -> test_<area>), discovered by ctest.
# Folders mirror src/. Tests read the robot models in place at ../shared/models.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(ALGLIB REQUIRED)  # independent QP solver, tests only

set(MOT_MODELS_DIR "${PROJECT_SOURCE_DIR}/../shared/models" CACHE PATH "Robot models used by the tests")

add_library(mot_test_common STATIC common/test_utils.cpp common/finite_difference.cpp common/qp_reference.cpp common/two_rocks_problem.cpp common/hierarchy_reference.cpp common/qp_suite.cpp common/knee_conflict.cpp common/id_problem.cpp)
target_include_directories(mot_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples
                           ${ALGLIB_INCLUDE_DIRS})
target_link_libraries(mot_test_common PUBLIC mot mujoco::mujoco tinyxml2::tinyxml2 GTest::gtest ${ALGLIB_LIB})
target_compile_definitions(mot_test_common PUBLIC MOT_MODELS_DIR="${MOT_MODELS_DIR}"
  MOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOT_BINARY_DIR="${PROJECT_BINARY_DIR}")

function(mot_add_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${folder})
  add_executable(${target} ${sources} ${ARGN})
  target_link_libraries(${target} PRIVATE mot_test_common GTest::gtest_main)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900 LABELS ${folder})
endfunction()

file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND NOT child MATCHES "^(common|no_alloc|consumer|browser|fuzz)$")
    mot_add_test_folder(${child})
  endif()
endforeach()

# test_io runs the `mot` command: it needs the binary's path, and the binary built before it.
if(TARGET test_io)
  target_compile_definitions(test_io PRIVATE MOT_APP="$<TARGET_FILE:mot_app>")
  add_dependencies(test_io mot_app)
  target_link_libraries(test_io PRIVATE PkgConfig::MATIO nlohmann_json::nlohmann_json)  # reads back .mat and JSON
endif()

# test_collision compares MoT's closed-form distances with FCL's own.
if(TARGET test_collision)
  target_link_libraries(test_collision PRIVATE fcl)
endif()

# Allocation tests replace malloc/operator new in their binary; sanitizers own malloc, so these run in the
# plain (Release) configuration only.
if(NOT MOT_SANITIZE)
  mot_add_test_folder(no_alloc common/alloc_counter.cpp)
endif()

# A downstream project finds the installed MoT with find_package(mot) and builds against it.
set(consumer_flags "")
if(MOT_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")  # libmot is instrumented: so must its user be
endif()
# The same prefix's `mot` runs (install RPATH, share/mot) and its Python module imports.
set(consumer_python "")
if(TARGET mot_python)
  set(consumer_python -DMOT_PYTHON_INSTALL_DIR=${MOT_PYTHON_INSTALL_DIR} -DPYTHON=${Python3_EXECUTABLE})
endif()
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND} -DMOT_BINARY_DIR=${PROJECT_BINARY_DIR} -DMOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          "-DCONSUMER_CXX_FLAGS=${consumer_flags}" -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DMOT_MODELS_DIR=${MOT_MODELS_DIR} ${consumer_python} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer.find_package PROPERTIES TIMEOUT 600 LABELS consumer)

# The replay in a real browser (Debian's chromium, headless, driven by puppeteer-core from viewer/node_modules):
# the squat's and the two rocks' pages load without errors, draw, animate, and their plot cursors follow.
# Release only: it tests the page, which the sanitizers do not change.
if(NOT MOT_SANITIZE)
  add_test(NAME browser.replay
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/replay_test.sh $<TARGET_FILE:mot_app> ${PROJECT_BINARY_DIR}/browser-test)
  set_tests_properties(browser.replay PROPERTIES TIMEOUT 600 LABELS browser WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

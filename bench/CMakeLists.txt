# Google Benchmark suites: every bench/*.cpp goes into one binary, mot_bench (run it from a Release build).
# The benchmarks share the tests' scenario builders (tests/common: the paper's squat stack, model paths).
find_package(benchmark REQUIRED)
if(NOT TARGET mot_test_common)
  message(STATUS "mot_bench needs MOT_BUILD_TESTS=ON (it uses tests/common); not built")
  return()
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sources)
  add_executable(mot_bench ${sources})
  target_link_libraries(mot_bench PRIVATE mot_test_common mujoco::mujoco benchmark::benchmark benchmark::benchmark_main)
endif()
# The suites and the engine's answers and times for bench/qp_peers.py (peer QP solvers on the same problems).
add_executable(mot_qp_suite_dump qp_peers/dump_suites.cpp)
target_link_libraries(mot_qp_suite_dump PRIVATE mot_test_common nlohmann_json::nlohmann_json)

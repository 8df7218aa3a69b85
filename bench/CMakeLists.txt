# Google Benchmark suites: every bench/*.cpp goes into one binary, mot_bench (run it from a Release build).
find_package(benchmark REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sources)
  add_executable(mot_bench ${sources})
  target_link_libraries(mot_bench PRIVATE mot mujoco::mujoco benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(mot_bench PRIVATE MOT_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models")
endif()

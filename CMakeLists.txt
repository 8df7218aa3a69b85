cmake_minimum_required(VERSION 3.25)
project(mot VERSION 0.1.0 LANGUAGES CXX)

# MoT: Math of Tasks. One library target `mot`, its tests, benchmarks, examples and the `mot` command.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release: -O2 and no CPU-specific -march (Eigen's alignment must match Debian's prebuilt libraries).
# The numerical folders get -O3 below (their small loops vectorise: 3–4% on the squat cycle); the rest
# stays at -O2, where GCC 12 has no false -Wrestrict on string concatenation (GCC bug 105329).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(MOT_BUILD_TESTS "Build the test suite" ON)
option(MOT_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(MOT_BUILD_EXAMPLES "Build the examples" ON)
option(MOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOT_BUILD_APPS "Build the mot command (the tests run it)" ON)
if(MOT_BUILD_TESTS AND NOT MOT_BUILD_APPS)
  message(FATAL_ERROR "MOT_BUILD_TESTS needs MOT_BUILD_APPS (test_io and the consumer test run the mot command)")
endif()
# libFuzzer harnesses (tests/fuzz): clang only. The whole build gets coverage instrumentation for libFuzzer
# and ASan+UBSan (an error aborts, which the fuzzer reports as a crash); only the harnesses link libFuzzer.
option(MOT_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)

if(MOT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MOT_BUILD_FUZZERS needs clang (libFuzzer): use the preset `fuzz` (clang++-14)")
  endif()
  # The suite's harnesses run under ASan + UBSan; MOT_FUZZ_SANITIZERS=OFF gives plain libFuzzer binaries,
  # several times faster, for long offline campaigns (a crash found there is re-run under the sanitizers).
  option(MOT_FUZZ_SANITIZERS "Build the libFuzzer harnesses with ASan + UBSan" ON)
  if(MOT_FUZZ_SANITIZERS)
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  else()
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(cmake/mujoco_wheel.cmake)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
# mot::io: YAML problem files (yaml-cpp) and MATLAB .mat logs (matio, found through pkg-config).
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# JSON (mot solve's report, the replay's data): nlohmann-json, header-only.
find_package(nlohmann_json 3.10 REQUIRED)
# Distances between collision shapes (mot::collision): FCL 0.7, for the pairs without a closed form.
find_package(fcl 0.7 REQUIRED)
# Mesh files (STL, OBJ, COLLADA and the rest), with their node transforms, units and up axis: assimp.
find_package(assimp 5 REQUIRED)

# The library: every .cpp under src/ (folders mirror include/mot/ and the namespaces).
file(GLOB_RECURSE MOT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(mot SHARED ${MOT_SOURCES})
set(MOT_NUMERIC_SOURCES ${MOT_SOURCES})
list(FILTER MOT_NUMERIC_SOURCES INCLUDE REGEX "/src/(qp|solvers|model|tasks|constraints|stack|force|collision|dynamics)/")
set_source_files_properties(${MOT_NUMERIC_SOURCES} PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
add_library(mot::mot ALIAS mot)
target_include_directories(mot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mot PUBLIC Eigen3::Eigen PRIVATE mujoco::mujoco urdfdom::urdfdom_model tinyxml2::tinyxml2)
target_compile_options(mot PRIVATE -Wall -Wextra -Wpedantic)
# The headers are C++20 (concepts, designated initializers): a project linking mot::mot compiles as C++20.
target_compile_features(mot PUBLIC cxx_std_20)
target_link_libraries(mot PRIVATE yaml-cpp PkgConfig::MATIO nlohmann_json::nlohmann_json fcl assimp::assimp)
# libmot finds MuJoCo's library where the wheel put it (the project's .venv), built or installed.
set_target_properties(mot PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 INSTALL_RPATH "${MOT_MUJOCO_LIBRARY_DIR}")

# Installed programs find libmot through a relative RPATH ($ORIGIN/../lib), so the prefix can move.
file(RELATIVE_PATH MOT_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(MOT_INSTALL_RPATH "$ORIGIN/${MOT_BIN_TO_LIB}")

# share/mot: the plotting script and the replay viewer (template + bundle). The build tree gets the same
# layout in <build>/share/mot, so that a built and an installed `mot` find them the same way.
set(MOT_BUILD_SHARE_DIR ${PROJECT_BINARY_DIR}/share/mot)
add_subdirectory(viewer)

if(MOT_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(MOT_BUILD_TESTS OR MOT_BUILD_FUZZERS)
  enable_testing()
endif()
# The Python module `mot` (pybind11). Not under the sanitizers: an ASan-instrumented extension cannot be loaded
# by a non-ASan interpreter.
option(MOT_BUILD_PYTHON "Python bindings" ON)
if(MOT_BUILD_PYTHON AND NOT MOT_SANITIZE)
  add_subdirectory(python)
endif()

if(MOT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MOT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(MOT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MOT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# Installation: `find_package(mot)` gives mot::mot to a downstream project.
include(CMakePackageConfigHelpers)
install(TARGETS mot EXPORT motTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/mot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES examples/plot_run.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mot)
install(EXPORT motTargets NAMESPACE mot:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mot)
configure_package_config_file(cmake/motConfig.cmake.in ${PROJECT_BINARY_DIR}/motConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mot)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/motConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/motConfig.cmake ${PROJECT_BINARY_DIR}/motConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mot)

# libFuzzer harnesses (preset `fuzz`: clang, MOT_BUILD_FUZZERS=ON): tests/fuzz/<name>_fuzzer.cpp -> fuzz_<name>.
# Each harness gets, in the build tree only (nothing is written into the sources):
#   <build>/tests/fuzz/<name>/seeds      the seed inputs: copied or generated at build time from examples/ and the
#                                        robot models (see the per-harness commands below), plus tests/fuzz/seeds/<name>
#   <build>/tests/fuzz/<name>/corpus     the corpus the fuzzer grows (kept between runs)
#   <build>/tests/fuzz/<name>/artifacts  crash-*, leak-*, timeout-* inputs of a failed run
# and a ctest test fuzz.<name>: a bounded run (MOT_FUZZ_SECONDS), which fails when the harness crashes.
set(MOT_MODELS_DIR "${PROJECT_SOURCE_DIR}/../shared/models" CACHE PATH "Robot models used by the tests")
set(MOT_FUZZ_SECONDS 30 CACHE STRING "Length of each harness's bounded run in ctest (-max_total_time)")

# mot_add_fuzzer(name MAX_LEN bytes [DICT file] [LIBS libraries]): the harness, its directories and its bounded run.
function(mot_add_fuzzer name)
  cmake_parse_arguments(F "" "MAX_LEN;DICT" "LIBS" ${ARGN})
  set(target fuzz_${name})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_executable(${target} ${name}_fuzzer.cpp)
  target_link_libraries(${target} PRIVATE mot ${F_LIBS})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  file(MAKE_DIRECTORY ${dir}/seeds ${dir}/corpus ${dir}/artifacts)
  set(options -max_total_time=${MOT_FUZZ_SECONDS} -max_len=${F_MAX_LEN} -timeout=30 -print_final_stats=1
              -artifact_prefix=${dir}/artifacts/)
  if(F_DICT)
    list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/${F_DICT})
  endif()
  add_test(NAME fuzz.${name} COMMAND ${target} ${options} ${dir}/corpus ${dir}/seeds)
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 600 LABELS fuzz
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  set(MOT_FUZZ_DIR ${dir} PARENT_SCOPE)
endfunction()

# The committed seeds of a harness (small, hand-made inputs) join the generated ones.
function(mot_copy_seeds name)
  file(GLOB seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}/*)
  foreach(seed ${seeds})
    get_filename_component(base ${seed} NAME)
    configure_file(${seed} ${CMAKE_CURRENT_BINARY_DIR}/${name}/seeds/${base} COPYONLY)
  endforeach()
endfunction()

# ---- the YAML problem loader ----
# Inputs are loaded from <yaml_root>/mot/examples/, with <yaml_root>/shared the models' parent, so the examples'
# "../../shared/models/..." resolve as they do in the source tree.
mot_add_fuzzer(problem_file MAX_LEN 8192 DICT problem_file.dict LIBS mujoco::mujoco)
set(yaml_root ${MOT_FUZZ_DIR}/root)
file(MAKE_DIRECTORY ${yaml_root}/mot/examples)
get_filename_component(models_parent ${MOT_MODELS_DIR}/.. ABSOLUTE)
file(CREATE_LINK ${models_parent} ${yaml_root}/shared SYMBOLIC)
target_compile_definitions(fuzz_problem_file PRIVATE MOT_FUZZ_YAML_DIR="${yaml_root}/mot/examples")
file(GLOB example_yamls CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.yaml)
foreach(yaml ${example_yamls})
  get_filename_component(base ${yaml} NAME)
  configure_file(${yaml} ${MOT_FUZZ_DIR}/seeds/${base} COPYONLY)
endforeach()
mot_copy_seeds(problem_file)

# ---- the stack-expression parser ----
# Seeds: every `stack: "..."` of examples/*.yaml, one file each.
mot_add_fuzzer(stack_expression MAX_LEN 1024 DICT stack_expression.dict)
foreach(yaml ${example_yamls})
  file(STRINGS ${yaml} lines REGEX "^stack: *\"")
  get_filename_component(base ${yaml} NAME_WE)
  foreach(line ${lines})
    string(REGEX REPLACE "^stack: *\"([^\"]*)\".*" "\\1" expression "${line}")
    file(WRITE ${MOT_FUZZ_DIR}/seeds/${base}.txt "${expression}")
  endforeach()
endforeach()
mot_copy_seeds(stack_expression)

# ---- the URDF + SRDF model loader ----
# Seeds, made from the robot models: "0" + URDF (fixed base), "1" + URDF (floating base), and "0" + URDF +
# separator + SRDF for each model with an SRDF beside it (model_fuzzer.cpp's input format).
mot_add_fuzzer(model MAX_LEN 131072 DICT model.dict)
file(MAKE_DIRECTORY ${MOT_FUZZ_DIR}/work)
target_compile_definitions(fuzz_model PRIVATE MOT_FUZZ_MODEL_DIR="${MOT_FUZZ_DIR}/work")
file(GLOB_RECURSE model_urdfs CONFIGURE_DEPENDS ${MOT_MODELS_DIR}/*.urdf)
foreach(urdf ${model_urdfs})
  get_filename_component(base ${urdf} NAME_WE)
  get_filename_component(folder ${urdf} DIRECTORY)
  file(READ ${urdf} urdf_text)
  file(WRITE ${MOT_FUZZ_DIR}/seeds/${base}.fixed "0${urdf_text}")
  file(WRITE ${MOT_FUZZ_DIR}/seeds/${base}.floating "1${urdf_text}")
  if(EXISTS ${folder}/${base}.srdf)
    file(READ ${folder}/${base}.srdf srdf_text)
    file(WRITE ${MOT_FUZZ_DIR}/seeds/${base}.with_srdf "0${urdf_text}\n<!-- mot-fuzz: srdf -->\n${srdf_text}")
  endif()
endforeach()
mot_copy_seeds(model)

# ---- the QP engine ----
# Seeds: a few byte strings (tests/fuzz/seeds/qp, made by tests/fuzz/make_qp_seeds.py); the generator in
# qp_fuzzer.cpp turns any bytes into problems, so the seeds only start it in a few of its modes.
mot_add_fuzzer(qp MAX_LEN 4096)
mot_copy_seeds(qp)

# The seeds read at configure time (stack expressions, URDF texts) follow their sources.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${example_yamls} ${model_urdfs})

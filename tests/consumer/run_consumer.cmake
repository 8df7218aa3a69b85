# Installs the MoT build tree into a temporary prefix, then configures, builds and runs a downstream project
# that uses find_package(mot).
set(prefix ${MOT_BINARY_DIR}/consumer-test/prefix)
set(build ${MOT_BINARY_DIR}/consumer-test/build)
file(REMOVE_RECURSE ${MOT_BINARY_DIR}/consumer-test)

# The README's C++ example is built and run as written: its first ```cpp block, a whole program.
file(READ ${MOT_SOURCE_DIR}/README.md readme)
string(FIND "${readme}" "```cpp\n" begin)
if(begin LESS 0)
  message(FATAL_ERROR "README.md has no ```cpp block")
endif()
math(EXPR begin "${begin} + 7")
string(SUBSTRING "${readme}" ${begin} -1 readme)
string(FIND "${readme}" "```" end)
string(SUBSTRING "${readme}" 0 ${end} readme_example)
set(readme_example_file ${MOT_BINARY_DIR}/consumer-test/readme_example.cpp)
file(WRITE ${readme_example_file} "${readme_example}")
execute_process(COMMAND ${CMAKE_COMMAND} --install ${MOT_BINARY_DIR} --prefix ${prefix} RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${build} -DCMAKE_PREFIX_PATH=${prefix}
                        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
                        -DREADME_EXAMPLE=${readme_example_file} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer project failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer project failed: ${rc}")
endif()
execute_process(COMMAND ${build}/consumer ${MOT_MODELS_DIR}/panda/panda.urdf RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "consumer printed: ${out}")
if(rc OR NOT out MATCHES "nv=9")
  message(FATAL_ERROR "the consumer program failed (${rc}): ${out}")
endif()
# The README's squat: every cycle Optimal, the knee inside its limit (not a negative margin), the CoM held
# above its reference by the knees' limit.
execute_process(COMMAND ${build}/readme_example ${MOT_MODELS_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "the README's example printed: ${out}")
if(rc OR NOT out MATCHES "^5000 of 5000 cycles Optimal; CoM 0\\.0[0-9]+ m above its reference; LKneeSag [0-9]")
  message(FATAL_ERROR "the README's example failed or did not squat into its knee limit (${rc}): ${out}${err}")
endif()

# The installed `mot` runs from the prefix (install RPATH), finds its data files under <prefix>/share/mot (it
# says where in its usage text), plots a run with the installed script and writes the replay from the
# installed viewer.
execute_process(COMMAND ${prefix}/bin/mot --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "installed mot --help: ${out}${err}")
if(rc OR NOT out MATCHES "data files \\(plot script, replay viewer\\): ${prefix}/share/mot")
  message(FATAL_ERROR "the installed mot does not start, or does not use ${prefix}/share/mot (${rc}): ${out}${err}")
endif()
set(run_dir ${MOT_BINARY_DIR}/consumer-test/run)
execute_process(COMMAND ${prefix}/bin/mot run ${MOT_SOURCE_DIR}/examples/squat.yaml --out ${run_dir} --html
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
foreach(f squat.csv squat_q.png squat_tasks.png squat.html)
  if(NOT EXISTS ${run_dir}/${f})
    message(FATAL_ERROR "the installed mot run did not write ${f} (${rc}): ${out}${err}")
  endif()
endforeach()
message(STATUS "installed mot run wrote the log, the plots and the replay")

# The installed Python module imports from the prefix with Debian's python3 (and finds libmot by its RPATH).
if(MOT_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${MOT_PYTHON_INSTALL_DIR}
                          ${PYTHON} -c "import mot; m = mot.model.loadModel('${MOT_MODELS_DIR}/panda/panda.urdf'); print(mot.__file__, m.nv())"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "installed Python module: ${out}${err}")
  if(rc OR NOT out MATCHES "^${prefix}/${MOT_PYTHON_INSTALL_DIR}/mot.*\\.so 9")
    message(FATAL_ERROR "the installed Python module does not import from ${prefix} (${rc}): ${out}${err}")
  endif()
endif()

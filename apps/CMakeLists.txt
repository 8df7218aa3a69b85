find_package(CLI11 2.1 CONFIG REQUIRED)  # the command line (Debian's libcli11-dev, header-only)
add_executable(mot_app mot/main.cpp mot/info.cpp mot/solve.cpp mot/run.cpp mot/sim.cpp mot/outputs.cpp)
set_target_properties(mot_app PROPERTIES OUTPUT_NAME mot INSTALL_RPATH "${MOT_INSTALL_RPATH}")
target_link_libraries(mot_app PRIVATE mot CLI11::CLI11)
# Where `mot` looks for share/mot (mot/outputs.cpp: shareDir): installed, relative to the binary; built, the
# build tree's copy.
file(RELATIVE_PATH MOT_BIN_TO_SHARE ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/mot)
target_compile_definitions(mot_app PRIVATE MOT_BIN_TO_SHARE="${MOT_BIN_TO_SHARE}" MOT_BUILD_SHARE_DIR="${MOT_BUILD_SHARE_DIR}"
  MOT_VERSION="${PROJECT_VERSION}")
install(TARGETS mot_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

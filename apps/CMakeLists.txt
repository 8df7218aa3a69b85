add_executable(mot_app mot/main.cpp)
set_target_properties(mot_app PROPERTIES OUTPUT_NAME mot INSTALL_RPATH "${MOT_INSTALL_RPATH}")
target_link_libraries(mot_app PRIVATE mot nlohmann_json::nlohmann_json)
# Where `mot` looks for share/mot (mot/main.cpp: shareDir): installed, relative to the binary; built, the
# build tree's copy.
file(RELATIVE_PATH MOT_BIN_TO_SHARE ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/mot)
target_compile_definitions(mot_app PRIVATE MOT_BIN_TO_SHARE="${MOT_BIN_TO_SHARE}" MOT_BUILD_SHARE_DIR="${MOT_BUILD_SHARE_DIR}")
install(TARGETS mot_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

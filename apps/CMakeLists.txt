add_executable(mot_app mot/main.cpp)
set_target_properties(mot_app PROPERTIES OUTPUT_NAME mot)
target_link_libraries(mot_app PRIVATE mot)
install(TARGETS mot_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Each examples/*.cpp is one program of the same name.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(example_${name} PRIVATE mot)
  target_compile_definitions(example_${name} PRIVATE MOT_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models")
endforeach()

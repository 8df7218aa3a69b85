# The replay viewer (mot/io/replay.h, `mot run|sim --html`): template.html and viewer.js, the JavaScript bundle
# of src/ with three.js, made by esbuild from viewer/node_modules (`npm ci` from the committed
# package-lock.json; scripts/deps.sh runs it). Both go to share/mot/viewer in the build tree and the install.
configure_file(template.html ${MOT_BUILD_SHARE_DIR}/viewer/template.html COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/examples/plot_run.py ${MOT_BUILD_SHARE_DIR}/plot_run.py COPYONLY)

set(MOT_ESBUILD ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/esbuild)
set(MOT_VIEWER_JS ${MOT_BUILD_SHARE_DIR}/viewer/viewer.js)
if(EXISTS ${MOT_ESBUILD})
  set(MOT_VIEWER_BUILT ON PARENT_SCOPE)
  file(GLOB MOT_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
  add_custom_command(OUTPUT ${MOT_VIEWER_JS}
    COMMAND ${MOT_ESBUILD} ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js --bundle --minify --format=iife --target=es2020
            --log-level=warning --outfile=${MOT_VIEWER_JS}
    DEPENDS ${MOT_VIEWER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Bundling the replay viewer (esbuild)")
  add_custom_target(mot_viewer ALL DEPENDS ${MOT_VIEWER_JS})
  install(FILES ${MOT_VIEWER_JS} DESTINATION ${CMAKE_INSTALL_DATADIR}/mot/viewer)
else()
  set(MOT_VIEWER_BUILT OFF PARENT_SCOPE)
  message(WARNING "mot replay viewer: ${MOT_ESBUILD} not found, so `mot ... --html` will say the viewer is "
                  "missing and the browser test fails: run scripts/deps.sh (npm ci in viewer/), then reconfigure")
endif()
install(FILES template.html DESTINATION ${CMAKE_INSTALL_DATADIR}/mot/viewer)

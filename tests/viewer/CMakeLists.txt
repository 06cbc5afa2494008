# The viewer and `springbok view | render | plot`, tested through the built
# springbok: Node scripts (node:test) drive the served page in headless
# Chromium and inspect its screenshots, videos and plots. viewer/install.sh
# installs what they need (Chromium, ffmpeg, matplotlib, h5py, npm packages).

# resolved now when node is here, else from PATH when the tests run
find_program(SPRINGBOK_NODE node)
if(NOT SPRINGBOK_NODE)
  set(SPRINGBOK_NODE node)
endif()

function(springbok_viewer_test name script)
  add_test(NAME ${name}
    COMMAND ${SPRINGBOK_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
      --springbok $<TARGET_FILE:springbok>
      --viewer ${PROJECT_SOURCE_DIR}/viewer
      --scenes ${PROJECT_SOURCE_DIR}/scenes
      --work ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(${name} PROPERTIES LABELS viewer TIMEOUT 300 ${ARGN})
endfunction()

springbok_viewer_test(viewer_exterior_faces exterior_test.mjs)
springbok_viewer_test(viewer_plot plot_test.mjs)
# each runs its own Chromium on the software rasteriser: one at a time
springbok_viewer_test(viewer_page page_test.mjs RESOURCE_LOCK chromium)
springbok_viewer_test(viewer_render render_test.mjs RESOURCE_LOCK chromium)

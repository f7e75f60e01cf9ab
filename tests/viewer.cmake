# viewer_page: the replay page (viewer.html) of `hriprox replay` in headless Chromium, checked
# against frames.csv (tools/viewer/viewer_test.mjs). Needs node, Debian's chromium and the npm
# packages of tools/viewer (./tools/dev installs all three); without them the test fails and
# says what is missing. Screenshots go to out/viewer/.
if(TARGET hriprox)
  find_program(HRIPROX_NODE node)
  find_program(HRIPROX_CHROMIUM chromium)
  add_test(NAME viewer_page
    COMMAND ${CMAKE_COMMAND}
      -DNODE=${HRIPROX_NODE}
      -DCHROMIUM=${HRIPROX_CHROMIUM}
      -DVIEWER_DIR=${PROJECT_SOURCE_DIR}/tools/viewer
      -DHRIPROX=$<TARGET_FILE:hriprox>
      -DSCENARIOS=${PROJECT_SOURCE_DIR}/models/scenarios
      -DOUT=${PROJECT_SOURCE_DIR}/out/viewer
      -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_viewer_test.cmake)
  set_tests_properties(viewer_page PROPERTIES TIMEOUT 120 LABELS viewer)
endif()

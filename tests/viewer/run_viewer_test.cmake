# Runs tools/viewer/viewer_test.mjs once its prerequisites are there; a missing one is a
# failure with the fix, not a skip (the page is a required part of every replay).
set(_fix "run ./tools/dev test (it installs Debian's chromium, node and npm if missing, and runs npm ci in tools/viewer)")
if(NOT NODE OR NOT EXISTS "${NODE}")
  message(FATAL_ERROR "viewer_page: node not found at configure time; ${_fix}, then reconfigure")
endif()
if(NOT CHROMIUM OR NOT EXISTS "${CHROMIUM}")
  message(FATAL_ERROR "viewer_page: chromium not found at configure time; ${_fix}, then reconfigure")
endif()
if(NOT EXISTS "${VIEWER_DIR}/node_modules/puppeteer-core/package.json")
  message(FATAL_ERROR "viewer_page: ${VIEWER_DIR}/node_modules/puppeteer-core is missing; ${_fix}")
endif()
execute_process(
  COMMAND "${NODE}" "${VIEWER_DIR}/viewer_test.mjs" --hriprox "${HRIPROX}" --scenarios "${SCENARIOS}"
          --out "${OUT}" --chromium "${CHROMIUM}"
  RESULT_VARIABLE _status)
if(NOT _status EQUAL 0)
  message(FATAL_ERROR "viewer_page: the page test failed (${_status}); screenshots in ${OUT}")
endif()

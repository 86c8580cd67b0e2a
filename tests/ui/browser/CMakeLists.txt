# The rlbridge ui page in a real browser: headless Debian Chromium driven by playwright-core (pinned
# in package-lock.json, installed by `npm ci` into this build folder when the tests run).
set(RLBRIDGE_CHROMIUM /usr/bin/chromium CACHE FILEPATH "Chromium the browser tests of rlbridge ui drive")
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh)

add_test(NAME ui_browser_npm_ci COMMAND ${runner} install ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(ui_browser_npm_ci PROPERTIES LABELS "browser" FIXTURES_SETUP ui_browser_modules TIMEOUT 300)

# Each takes about 10 s; skipped (77) only without node/npm/Chromium outside CI.
foreach(script ui_browser_test ui_sessions_browser_test ui_fast_run_browser_test)
  string(REPLACE "_test" "" name ${script})
  add_test(NAME ${name}
           COMMAND ${runner} run ${script}.mjs ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                   $<TARGET_FILE:rlbridge> ${RLBRIDGE_CHROMIUM})
  set_tests_properties(${name} PROPERTIES LABELS "browser" SKIP_RETURN_CODE 77 TIMEOUT 300
                                          FIXTURES_REQUIRED ui_browser_modules)
endforeach()

# The HTML report in a real browser: a small campaign, every analysis, eglider report, then
# headless Chromium through scripts/browser-check.sh. Skips (77) only when chromium is missing
# and cannot be installed.
add_test(NAME browser:report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_report_test.sh $<TARGET_FILE:eglider>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report)
set_tests_properties(browser:report PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 900)

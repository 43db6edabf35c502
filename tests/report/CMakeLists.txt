# HTML reports (issue 23) in a real browser: Debian's headless Chromium through chromedriver
# and python3-selenium (tools/setup installs them). `ctest -L report`. The fixture makes a
# 10 s run with a video, a 4-run batch with `--report` and the same batch as two merged shards.
add_test(NAME report_browser COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
  $<TARGET_FILE:dlmsim> ${CMAKE_SOURCE_DIR})
set_tests_properties(report_browser PROPERTIES LABELS "report;slow" TIMEOUT 600 COST 60)

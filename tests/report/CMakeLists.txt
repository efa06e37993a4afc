# Tests of pmloci::report: the staged directory, the file writers and the main job as a library
# function (options in, result and files out).
add_executable(pmloci_report_tests staged_directory_test.cpp analysis_test.cpp)
target_link_libraries(pmloci_report_tests PRIVATE
  pmloci::report GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_report_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}"
  PMLOCI_CLI_PATH="unused: the library is called directly")
gtest_discover_tests(pmloci_report_tests TEST_PREFIX "report." PROPERTIES LABELS "report")

# The report as a reader sees it: `pmloci analyze`, then index.html in headless Chromium
# (tests/report/browser_check.py: console errors, images and links, Greek letters, a rendered
# 3-D view). Skipped ("SKIPPED: ...") where no Chromium is installed.
if(PMLOCI_BUILD_CLI)
  find_program(PMLOCI_CHROMIUM chromium PATHS /usr/bin)
  if(NOT PMLOCI_CHROMIUM)
    set(PMLOCI_CHROMIUM /usr/bin/chromium)
  endif()
  add_test(NAME report.browser_shows_the_report
           COMMAND ${CMAKE_COMMAND}
                   -DPMLOCI=$<TARGET_FILE:pmloci> -DPYTHON=/usr/bin/python3
                   -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/browser_check.py
                   -DCHROMIUM=${PMLOCI_CHROMIUM}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/browser
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.cmake)
  set_tests_properties(report.browser_shows_the_report PROPERTIES
    LABELS "report;browser;slow" SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 300)
endif()

# Writes a report with `pmloci analyze` into WORK/out and checks it in headless Chromium.
# Prints "SKIPPED: ..." (the test's SKIP_REGULAR_EXPRESSION) when CHROMIUM is not installed.
if(NOT EXISTS "${CHROMIUM}")
  message("SKIPPED: no browser at ${CHROMIUM} (install Debian's chromium to run this test)")
  return()
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${PMLOCI}" analyze --out "${WORK}/out" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pmloci analyze failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "${PYTHON}" "${CHECK}" "${CHROMIUM}" "${WORK}/out/index.html"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 AND NOT rc EQUAL 77)
  message(FATAL_ERROR "the report fails in the browser (exit ${rc})")
endif()

# pytest suite of the Python package, run by ctest with Debian's interpreter on the build tree's
# package (PYTHONPATH=<build>/python). Oracles: the CLI's JSON outputs (pmloci ik, jacobian,
# classify, derive, stiffness, workspace), scalar calls against vectorised ones, exact arithmetic.
set(pmloci_pytest_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PMLOCI_CLI=$<TARGET_FILE:pmloci>"
  "PMLOCI_TEST_DATA=${PMLOCI_DATA_DIR}"
  "PMLOCI_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(TARGET pmloci_bench)
  list(APPEND pmloci_pytest_env "PMLOCI_BENCH=$<TARGET_FILE:pmloci_bench>")
endif()
add_test(NAME python.pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES LABELS "python" ENVIRONMENT "${pmloci_pytest_env}" TIMEOUT 600)

# Tests of the pmloci command-line tool: run the executable, check exit codes, messages and
# outputs; the library (pmloci::geometry) is the oracle for the numbers.
add_executable(pmloci_cli_tests cli_test.cpp)
target_link_libraries(pmloci_cli_tests PRIVATE
  pmloci::geometry pmloci::loci nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_cli_tests PRIVATE
  PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>"
  PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_cli_tests pmloci)
gtest_discover_tests(pmloci_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli")

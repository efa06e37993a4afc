# Tests of the pmloci command-line tool: run the executable, check exit codes, messages and
# outputs; the library (pmloci::geometry) is the oracle for the numbers.
add_executable(pmloci_cli_tests cli_test.cpp units_cli_test.cpp)
target_link_libraries(pmloci_cli_tests PRIVATE
  pmloci::geometry pmloci::loci nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_cli_tests PRIVATE
  PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>"
  PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_cli_tests pmloci)
gtest_discover_tests(pmloci_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli")

# Tests of `pmloci export`: files read back with CGAL (pmloci::geometry_exact), checked against
# the implicit functions of pmloci::loci.
add_executable(pmloci_export_cli_tests export_cli_test.cpp)
target_link_libraries(pmloci_export_cli_tests PRIVATE
  pmloci::mesh pmloci::loci CGAL::CGAL nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_export_cli_tests PRIVATE
  PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>"
  PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_export_cli_tests pmloci)
gtest_discover_tests(pmloci_export_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli")

# pmloci analyze with its figures and report; links the report library for its link checker.
add_executable(pmloci_analyze_cli_tests analyze_cli_test.cpp)
target_link_libraries(pmloci_analyze_cli_tests PRIVATE
  pmloci::report nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_analyze_cli_tests PRIVATE
  PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>"
  PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_analyze_cli_tests pmloci)
gtest_discover_tests(pmloci_analyze_cli_tests TEST_PREFIX "cli." TEST_FILTER "-*.Kills*"
  PROPERTIES LABELS "cli")
# Kills at random moments (about 45 s: eight full runs of the report).
add_test(NAME cli.AnalyzeCli.KillsLeaveThePreviousOrTheCompleteNewContent
         COMMAND pmloci_analyze_cli_tests --gtest_filter=AnalyzeCli.Kills*)
set_tests_properties(cli.AnalyzeCli.KillsLeaveThePreviousOrTheCompleteNewContent PROPERTIES
  LABELS "cli;slow" TIMEOUT 600)
add_executable(pmloci_workspace_cli_tests workspace_cli_test.cpp)
target_link_libraries(pmloci_workspace_cli_tests PRIVATE pmloci::loci nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_workspace_cli_tests PRIVATE PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>" PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_workspace_cli_tests pmloci)
gtest_discover_tests(pmloci_workspace_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli")
# pmloci sections: section points, conic type map, singularity-free region against pmloci::loci.
add_executable(pmloci_sections_cli_tests sections_cli_test.cpp)
target_link_libraries(pmloci_sections_cli_tests PRIVATE pmloci::loci nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_sections_cli_tests PRIVATE PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>" PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_sections_cli_tests pmloci)
gtest_discover_tests(pmloci_sections_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli")
# pmloci stiffness: matrices, maps and model files against pmloci::stiffness.
add_executable(pmloci_stiffness_cli_tests stiffness_cli_test.cpp)
target_link_libraries(pmloci_stiffness_cli_tests PRIVATE pmloci::stiffness nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_stiffness_cli_tests PRIVATE PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>" PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_stiffness_cli_tests pmloci)
gtest_discover_tests(pmloci_stiffness_cli_tests TEST_PREFIX "stiffness.cli." PROPERTIES LABELS "cli;stiffness")

# The MPI sweep driver against the single-process sweep (built when MPI is found).
if(TARGET pmloci_mpi)
  add_test(NAME cli.mpi_sweep_matches_single_process
           COMMAND ${CMAKE_COMMAND}
                   -DPMLOCI=$<TARGET_FILE:pmloci> -DPMLOCI_MPI=$<TARGET_FILE:pmloci_mpi>
                   -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DMECH=${PMLOCI_DATA_DIR}/mechanisms/optimum_1_constant_orientation_table_3_2.json
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep_test.cmake)
  set_tests_properties(cli.mpi_sweep_matches_single_process PROPERTIES LABELS "cli;mpi" TIMEOUT 600)
endif()
# pmloci plot: both figures and the actuation cases against pmloci::loci and pmloci::plotting.
add_executable(pmloci_plot_cli_tests plot_cli_test.cpp)
target_link_libraries(pmloci_plot_cli_tests PRIVATE pmloci::plotting nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_plot_cli_tests PRIVATE PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>" PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_plot_cli_tests pmloci)
gtest_discover_tests(pmloci_plot_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli")

# Outputs as a newcomer reads them (tests/cli/frictions_test.cmake): reproducible tracked figures,
# units of printed volumes, the sweep's optimum on the edge of its grid, a 6-leg file.
foreach(check plot_reproducible units_labels sweep_edge six_legs)
  add_test(NAME cli.frictions.${check}
           COMMAND ${CMAKE_COMMAND} -DPMLOCI=$<TARGET_FILE:pmloci> -DDATA=${PMLOCI_DATA_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/frictions_${check} -DCHECK=${check}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/frictions_test.cmake)
  set_tests_properties(cli.frictions.${check} PROPERTIES LABELS "cli" TIMEOUT 300)
endforeach()
# Reliability: option values, output targets, signals, full and read-only file systems, memory.
add_executable(pmloci_reliability_cli_tests reliability_cli_test.cpp)
target_include_directories(pmloci_reliability_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pmloci_reliability_cli_tests PRIVATE GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_reliability_cli_tests PRIVATE PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>" PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
add_dependencies(pmloci_reliability_cli_tests pmloci)
gtest_discover_tests(pmloci_reliability_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli")

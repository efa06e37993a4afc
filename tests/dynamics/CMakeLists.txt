add_executable(pmloci_dynamics_tests
  inertial_model_io_test.cpp
  inverse_dynamics_test.cpp
  regressor_test.cpp
  base_parameters_test.cpp
  simulation_test.cpp
  excitation_test.cpp
  dynamics_summary_test.cpp)
target_link_libraries(pmloci_dynamics_tests PRIVATE pmloci::dynamics GTest::gtest_main pmloci_warnings)
target_include_directories(pmloci_dynamics_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(pmloci_dynamics_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_dynamics_tests TEST_PREFIX "dynamics." PROPERTIES LABELS "dynamics")

if(TARGET pmloci)
  add_executable(pmloci_dynamics_cli_tests dynamics_cli_test.cpp)
  target_link_libraries(pmloci_dynamics_cli_tests PRIVATE
    pmloci::dynamics nlohmann_json::nlohmann_json GTest::gtest_main pmloci_warnings)
  target_include_directories(pmloci_dynamics_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(pmloci_dynamics_cli_tests PRIVATE
    PMLOCI_CLI_PATH="$<TARGET_FILE:pmloci>" PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
  add_dependencies(pmloci_dynamics_cli_tests pmloci)
  gtest_discover_tests(pmloci_dynamics_cli_tests TEST_PREFIX "dynamics." PROPERTIES LABELS "dynamics")
endif()

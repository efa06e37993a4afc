add_executable(pmloci_dynamics_tests
  inertial_model_io_test.cpp
  inverse_dynamics_test.cpp
  regressor_test.cpp
  base_parameters_test.cpp
  simulation_test.cpp
  excitation_test.cpp)
target_link_libraries(pmloci_dynamics_tests PRIVATE pmloci::dynamics GTest::gtest_main pmloci_warnings)
target_include_directories(pmloci_dynamics_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(pmloci_dynamics_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_dynamics_tests TEST_PREFIX "dynamics." PROPERTIES LABELS "dynamics")


add_executable(pmloci_stiffness_tests
  vjm_chain_test.cpp beam_test.cpp orthoglide_test.cpp five_bar_stiffness_test.cpp chain_io_test.cpp five_bar_fast_test.cpp)
target_link_libraries(pmloci_stiffness_tests PRIVATE
  pmloci::stiffness pmloci::loci GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_stiffness_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_stiffness_tests TEST_PREFIX "stiffness." PROPERTIES LABELS "stiffness")

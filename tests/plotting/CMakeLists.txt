add_executable(pmloci_plotting_tests section_figure_test.cpp
  locus_scene_test.cpp figures_test.cpp
  coupled_workspace_figure_test.cpp)
target_link_libraries(pmloci_plotting_tests PRIVATE pmloci::plotting GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_plotting_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_plotting_tests TEST_PREFIX "plotting." PROPERTIES LABELS "plotting")

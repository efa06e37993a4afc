add_executable(pmloci_loci_tests type2_locus_test.cpp parallel_test.cpp locus_table_file_test.cpp shell_workspace_test.cpp dexterity_map_test.cpp constraints_test.cpp constrained_workspace_test.cpp coupled_workspace_test.cpp design_sweep_test.cpp feasible_search_test.cpp det_j_decision_test.cpp
  locus_surfaces_test.cpp)
target_link_libraries(pmloci_loci_tests PRIVATE pmloci::loci PkgConfig::GMPXX GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_loci_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_loci_tests TEST_PREFIX "loci." PROPERTIES LABELS "loci")
# Sections of the Type II loci and singularity-free regions: own executable, linked to the
# symbolic module (when built) to derive the loci of non-family mechanisms as tables.
add_executable(pmloci_sections_tests type2_sections_test.cpp singularity_free_region_test.cpp)
target_link_libraries(pmloci_sections_tests PRIVATE pmloci::loci GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_sections_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
if(PMLOCI_BUILD_SYMBOLIC)
  target_link_libraries(pmloci_sections_tests PRIVATE pmloci::symbolic)
  target_compile_definitions(pmloci_sections_tests PRIVATE PMLOCI_TEST_HAVE_SYMBOLIC=1)
endif()
gtest_discover_tests(pmloci_sections_tests TEST_PREFIX "loci." PROPERTIES LABELS "loci")

add_executable(pmloci_loci_tests type2_locus_test.cpp shell_workspace_test.cpp dexterity_map_test.cpp)
target_link_libraries(pmloci_loci_tests PRIVATE pmloci::loci PkgConfig::GMPXX GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_loci_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_loci_tests TEST_PREFIX "loci." PROPERTIES LABELS "loci")

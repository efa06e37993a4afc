# Tests of pmloci::geometry_exact: exact lines and poses, the Grassmann classification, the
# exact analysis of the mechanism and the certified Type II predicate.
add_executable(pmloci_geometry_exact_tests
  exact_line_test.cpp
  exact_pose_test.cpp
  line_variety_test.cpp
  mechanism_singularity_test.cpp
  type2_predicate_test.cpp
  exact_shell_section_test.cpp)
target_link_libraries(pmloci_geometry_exact_tests PRIVATE
  pmloci::geometry_exact pmloci::loci GTest::gmock GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_geometry_exact_tests PRIVATE
  PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_geometry_exact_tests
  TEST_PREFIX "geometry.exact." PROPERTIES LABELS "geometry")

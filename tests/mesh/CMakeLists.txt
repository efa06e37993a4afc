# Tests of pmloci::mesh: the mesher on surfaces with closed-form oracles, the writers, and the
# CAD meshes of the loci and the workspace read back by an independent welding reader
# (mesh_reader.hpp) over a grid of orientations, tolerances, cases and formats.
add_executable(pmloci_mesh_tests
  surface_mesh_test.cpp
  cad_mesh_test.cpp)
target_link_libraries(pmloci_mesh_tests PRIVATE
  pmloci::mesh pmloci::loci CGAL::CGAL GTest::gmock GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_mesh_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_mesh_tests TEST_PREFIX "mesh." PROPERTIES LABELS "mesh"
                     DISCOVERY_TIMEOUT 60)

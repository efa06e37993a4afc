find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(pmloci_geometry_tests
  geometry/orientation_test.cpp
  geometry/mechanism_io_test.cpp
  geometry/inverse_kinematics_test.cpp
  geometry/jacobians_test.cpp
  geometry/forward_kinematics_test.cpp)
target_link_libraries(pmloci_geometry_tests PRIVATE pmloci::geometry GTest::gmock GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_geometry_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_geometry_tests TEST_PREFIX "geometry." PROPERTIES LABELS "geometry")

add_subdirectory(geometry/exact)
add_subdirectory(loci)
add_subdirectory(mesh)
add_subdirectory(plotting)
add_subdirectory(stiffness)
if(PMLOCI_BUILD_SYMBOLIC)
  add_subdirectory(symbolic)
endif()

if(PMLOCI_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(PMLOCI_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_executable(pmloci_readme_test readme_test.cpp)
target_link_libraries(pmloci_readme_test PRIVATE pmloci::loci GTest::gtest_main)
target_compile_definitions(pmloci_readme_test PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_readme_test TEST_PREFIX "readme." PROPERTIES LABELS "readme")

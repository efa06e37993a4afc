find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(pmloci_geometry_tests
  geometry/orientation_test.cpp
  geometry/mechanism_io_test.cpp
  geometry/json_reader_test.cpp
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
add_subdirectory(dynamics)
if(PMLOCI_BUILD_SYMBOLIC)
  add_subdirectory(symbolic)
  add_subdirectory(report)
endif()

if(PMLOCI_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(PMLOCI_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TARGET pmloci_python)
  add_subdirectory(python)
endif()
option(PMLOCI_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(PMLOCI_BUILD_FUZZERS AND PMLOCI_BUILD_CLI)
  add_subdirectory(fuzz)
endif()

# The README's C++ example is tests/consumer/main.cpp with its output tests/consumer/expected_output.txt:
# built here against the build tree, and as an outside project against an installed copy.
# Oracle of the printed numbers: `pmloci jacobian` (the CLI's JSON) at the same pose, checked when
# expected_output.txt was written; both tests then compare byte for byte.
add_executable(pmloci_readme_example consumer/main.cpp)
target_link_libraries(pmloci_readme_example PRIVATE pmloci::loci)
target_compile_definitions(pmloci_readme_example PRIVATE PMLOCI_EXAMPLE_DATA_DIR="${PMLOCI_DATA_DIR}")
add_test(NAME readme.example_output
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:pmloci_readme_example>
                 -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/consumer/expected_output.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_and_compare.cmake)
set_tests_properties(readme.example_output PROPERTIES LABELS "readme")
add_test(NAME readme.cited_files_exist
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_links_test.cmake)
set_tests_properties(readme.cited_files_exist PROPERTIES LABELS "readme")
# Scratch prefix outside the build tree (the installed tool must not take the build tree's data).
string(MD5 pmloci_build_hash "${PROJECT_BINARY_DIR}")
set(pmloci_install_test_python)
if(TARGET pmloci_python)
  set(pmloci_install_test_python -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_SITE=${PMLOCI_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install.consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=/tmp/pmloci-install-test-${pmloci_build_hash}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 ${pmloci_install_test_python}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install_test.cmake)
set_tests_properties(install.consumer_find_package PROPERTIES LABELS "install" TIMEOUT 600)

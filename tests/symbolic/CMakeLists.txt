add_executable(pmloci_symbolic_tests type2_derivation_test.cpp emit_cpp_test.cpp)
target_link_libraries(pmloci_symbolic_tests PRIVATE pmloci::symbolic GTest::gtest_main pmloci_warnings)
target_compile_definitions(pmloci_symbolic_tests PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
gtest_discover_tests(pmloci_symbolic_tests TEST_PREFIX "symbolic." PROPERTIES LABELS "symbolic")

# The checked-in generated kernels are what the generator writes now.
add_test(NAME symbolic.generated_is_fresh
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:pmloci_derive_loci>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated
          -DREFERENCE=${PROJECT_SOURCE_DIR}/loci/generated
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_fresh.cmake)
set_tests_properties(symbolic.generated_is_fresh PROPERTIES LABELS "symbolic")

add_executable(pmloci_symbolic_tests type2_derivation_test.cpp emit_cpp_test.cpp locus_factors_test.cpp)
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

# `pmloci derive`'s SymPy file parses in SymPy (Debian's python3-sympy) and equals the tables.
if(PMLOCI_BUILD_CLI AND EXISTS /usr/bin/python3)
  add_test(NAME symbolic.derive_sympy_file_equals_table
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sympy_output.py
            $<TARGET_FILE:pmloci> ${PMLOCI_DATA_DIR}/mechanisms/prototype_table_3_1.json
            ${CMAKE_CURRENT_BINARY_DIR}/derive_sympy)
  set_tests_properties(symbolic.derive_sympy_file_equals_table PROPERTIES LABELS "symbolic;slow")
endif()

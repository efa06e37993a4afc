# libFuzzer targets (clang only: configure with CMAKE_CXX_COMPILER=clang++-14 and
# -DPMLOCI_BUILD_FUZZERS=ON; .ci/sanitize does so and runs each target for a fixed number of
# inputs from the seed corpora of data/ and tests/fuzz/seeds/).
foreach(target mechanism stiffness locus_table poses_csv cli_args)
  add_executable(pmloci_fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(pmloci_fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(pmloci_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(pmloci_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(pmloci_fuzz_mechanism PRIVATE pmloci::geometry)
target_link_libraries(pmloci_fuzz_stiffness PRIVATE pmloci::stiffness)
target_link_libraries(pmloci_fuzz_locus_table PRIVATE pmloci::loci)
target_link_libraries(pmloci_fuzz_poses_csv PRIVATE pmloci_cli)
target_link_libraries(pmloci_fuzz_cli_args PRIVATE pmloci_cli)

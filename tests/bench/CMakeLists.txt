# Benchmarks: built with the tests, never run by the test command. Run: build/tests/bench/pmloci_bench
find_package(benchmark REQUIRED)
add_executable(pmloci_bench kinematics_bench.cpp)
target_link_libraries(pmloci_bench PRIVATE pmloci::geometry benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
if(PMLOCI_BUILD_SYMBOLIC)
  add_executable(pmloci_loci_bench loci_bench.cpp)
  target_link_libraries(pmloci_loci_bench PRIVATE pmloci::symbolic pmloci::loci benchmark::benchmark_main pmloci_warnings)
  target_compile_definitions(pmloci_loci_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")
endif()

add_executable(pmloci_exact_bench exact_bench.cpp)
target_link_libraries(pmloci_exact_bench PRIVATE pmloci::geometry_exact benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_exact_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")

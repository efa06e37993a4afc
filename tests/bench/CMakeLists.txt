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
target_link_libraries(pmloci_exact_bench PRIVATE pmloci::geometry_exact pmloci::loci benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_exact_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")

add_executable(pmloci_mesh_bench mesh_bench.cpp)
target_link_libraries(pmloci_mesh_bench PRIVATE pmloci::mesh pmloci::loci benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_mesh_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")

# Type II sections (thesis 4.3.5 grid) and the singularity-free flood fill, one core.
add_executable(pmloci_sections_bench sections_bench.cpp)
target_link_libraries(pmloci_sections_bench PRIVATE pmloci::loci benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_sections_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")

add_executable(pmloci_workspace_bench workspace_bench.cpp)
target_link_libraries(pmloci_workspace_bench PRIVATE pmloci::loci benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_workspace_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")

add_executable(pmloci_stiffness_bench stiffness_bench.cpp)
target_link_libraries(pmloci_stiffness_bench PRIVATE pmloci::stiffness benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_stiffness_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")

add_executable(pmloci_dynamics_bench dynamics_bench.cpp)
target_link_libraries(pmloci_dynamics_bench PRIVATE pmloci::dynamics benchmark::benchmark pmloci_warnings)
target_compile_definitions(pmloci_dynamics_bench PRIVATE PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}")

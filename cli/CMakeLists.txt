# pmloci: the command-line tool, a thin layer over the library modules (STYLE.md section 8).
# The subcommands form the static library pmloci_cli, linked by the tool (main.cpp) and by the
# MPI sweep driver pmloci-mpi (mpi_sweep_main.cpp, built when MPI is found).
add_library(pmloci_cli STATIC
  app.cpp
  common.cpp
  output_files.cpp
  certified_det_j.cpp
  defaults.cpp
  ik_command.cpp
  jacobian_command.cpp
  fk_command.cpp
  analyze_command.cpp
  derive_command.cpp
  classify_command.cpp
  plot_command.cpp
  dexterity_command.cpp
  workspace_command.cpp
  sweep_command.cpp
  export_command.cpp
  sections_command.cpp
  stiffness_command.cpp
  dynamics_command.cpp)
target_include_directories(pmloci_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pmloci_cli PUBLIC
  pmloci::geometry pmloci::geometry_exact pmloci::mesh pmloci::loci pmloci::plotting pmloci::report pmloci::stiffness pmloci::dynamics pmloci::symbolic CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE pmloci_warnings)
# Data files are found at run time (geometry/data_dir.hpp), never through a compiled-in path.
target_compile_definitions(pmloci_cli PUBLIC PMLOCI_VERSION="${PROJECT_VERSION}")

add_executable(pmloci main.cpp)
target_link_libraries(pmloci PRIVATE pmloci_cli pmloci_warnings)

option(PMLOCI_WITH_MPI "Build the MPI sweep driver pmloci-mpi when MPI is found" ON)
if(PMLOCI_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    add_executable(pmloci_mpi mpi_sweep_main.cpp)
    set_target_properties(pmloci_mpi PROPERTIES OUTPUT_NAME pmloci-mpi)
    target_link_libraries(pmloci_mpi PRIVATE pmloci_cli MPI::MPI_CXX pmloci_warnings)
    message(STATUS "pmloci: MPI found (${MPIEXEC_EXECUTABLE}); building pmloci-mpi")
  else()
    message(STATUS "pmloci: MPI not found; pmloci-mpi is not built")
  endif()
endif()

install(TARGETS pmloci RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET pmloci_mpi)
  install(TARGETS pmloci_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

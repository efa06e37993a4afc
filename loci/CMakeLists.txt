# pmloci::loci: workspaces and singularity loci. Depends on pmloci::geometry only; compiles the
# checked-in generated kernels of generated/.
find_package(Threads REQUIRED)
add_library(pmloci_loci STATIC type2_locus.cpp locus_table_file.cpp shell_workspace.cpp dexterity_map.cpp parallel.cpp constraints.cpp feasible_search.cpp det_j_decision.cpp locus_distance.cpp constrained_workspace.cpp coupled_workspace.cpp design_sweep.cpp
  locus_surfaces.cpp
  type2_sections.cpp singularity_free_region.cpp)
add_library(pmloci::loci ALIAS pmloci_loci)
target_include_directories(pmloci_loci PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_link_libraries(pmloci_loci PUBLIC pmloci::geometry Threads::Threads PRIVATE nlohmann_json::nlohmann_json pmloci_warnings)
pmloci_install_module(pmloci_loci loci)

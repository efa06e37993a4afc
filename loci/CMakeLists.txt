# pmloci::loci: workspaces and singularity loci (to come). Depends on pmloci::geometry only.
add_library(pmloci_loci INTERFACE)
add_library(pmloci::loci ALIAS pmloci_loci)
target_link_libraries(pmloci_loci INTERFACE pmloci::geometry)

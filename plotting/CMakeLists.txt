# pmloci::plotting: figures and meshes (to come). Depends on pmloci::loci only.
add_library(pmloci_plotting INTERFACE)
add_library(pmloci::plotting ALIAS pmloci_plotting)
target_link_libraries(pmloci_plotting INTERFACE pmloci::loci)

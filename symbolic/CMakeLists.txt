# pmloci_symbolic: GiNaC derivations and the code emitter (tool side; no library links it).
add_library(pmloci_symbolic INTERFACE)
target_link_libraries(pmloci_symbolic INTERFACE pmloci::geometry PkgConfig::GINAC)

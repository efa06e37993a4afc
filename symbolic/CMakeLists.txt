# pmloci_symbolic: exact expansion of the loci (GMP), GiNaC factorisation and printing, and the
# one code emitter. Tool side: the CLI and the generators link it; no library does.
add_library(pmloci_symbolic STATIC
  polynomial.cpp
  type2_derivation.cpp
  ginac_bridge.cpp
  emit_cpp.cpp
  locus_table.cpp)
add_library(pmloci::symbolic ALIAS pmloci_symbolic)
target_link_libraries(pmloci_symbolic
  PUBLIC pmloci::geometry pmloci::loci PkgConfig::GINAC PkgConfig::GMPXX nlohmann_json::nlohmann_json
  PRIVATE pmloci_warnings)

add_executable(pmloci_derive_loci derive_loci.cpp)
target_link_libraries(pmloci_derive_loci PRIVATE pmloci_symbolic pmloci_warnings)

# Regenerate the checked-in kernels in the source tree.
add_custom_target(pmloci_regen
  COMMAND pmloci_derive_loci --out ${PROJECT_SOURCE_DIR}/loci/generated
  COMMENT "Regenerating loci/generated/*.gen.hpp")
pmloci_install_module(pmloci_symbolic symbolic)

# pmloci: the command-line tool, a thin layer over pmloci::geometry (STYLE.md section 8).
add_executable(pmloci
  main.cpp
  common.cpp
  ik_command.cpp
  jacobian_command.cpp
  fk_command.cpp
  analyze_command.cpp
  derive_command.cpp
  classify_command.cpp
  plot_command.cpp
  dexterity_command.cpp)
target_include_directories(pmloci PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pmloci PRIVATE
  pmloci::geometry pmloci::geometry_exact pmloci::loci pmloci::plotting pmloci::symbolic CLI11::CLI11 nlohmann_json::nlohmann_json pmloci_warnings)
target_compile_definitions(pmloci PRIVATE
  PMLOCI_DATA_DIR="${PMLOCI_DATA_DIR}"
  PMLOCI_VERSION="${PROJECT_VERSION}")

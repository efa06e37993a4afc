# pmloci::report: the main job (pmloci analyze) as a library function: poses, workspace, Type II
# loci, figures, exact classification, CAD meshes and the HTML report written into a directory
# replaced in one step. Depends on pmloci::loci, pmloci::plotting, pmloci::geometry_exact and
# pmloci::symbolic (the exact derivation of the loci of mechanisms outside the equilateral family).
add_library(pmloci_report STATIC
  analysis.cpp
  derived_loci.cpp
  file_output.cpp
  html_report.cpp
  output_conventions.cpp
  staged_directory.cpp
  type2_loci.cpp
  view3d.cpp)
add_library(pmloci::report ALIAS pmloci_report)
target_include_directories(pmloci_report PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_link_libraries(pmloci_report
  PUBLIC pmloci::geometry pmloci::geometry_exact pmloci::mesh pmloci::loci pmloci::plotting
         nlohmann_json::nlohmann_json
  PRIVATE pmloci::symbolic pmloci_warnings)
target_compile_definitions(pmloci_report PRIVATE PMLOCI_VERSION="${PROJECT_VERSION}")
# three.js of the interactive 3-D view: Debian's libjs-three, copied into each report at run time.
find_path(PMLOCI_THREE_DIR three.min.js PATHS /usr/share/javascript/three
  DOC "Directory of three.js (Debian package libjs-three)")
if(NOT PMLOCI_THREE_DIR)
  message(STATUS "pmloci: three.js not found (libjs-three); reports have no interactive 3-D view")
  set(PMLOCI_THREE_DIR /usr/share/javascript/three)
endif()
target_compile_definitions(pmloci_report PRIVATE
  PMLOCI_THREE_DIR="${PMLOCI_THREE_DIR}"
  PMLOCI_THREE_COPYRIGHT="/usr/share/doc/libjs-three/copyright")

pmloci_install_module(pmloci_report report)

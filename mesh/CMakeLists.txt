# pmloci::mesh: CAD meshes of implicit surfaces (implicit surfaces -> meshes -> checks ->
# writers): CGAL Mesh_3 (mesh3.cpp) and Polygon_mesh_processing (self_intersections.cpp) in
# separate units so that none needs more than about 2 GB to compile; the rest is CGAL-free. Its
# public headers are CGAL-free.
add_library(pmloci_mesh STATIC
  mesh3.cpp
  self_intersections.cpp
  surface_mesh.cpp
  mesh_io.cpp
  cad_mesh.cpp)
add_library(pmloci::mesh ALIAS pmloci_mesh)
target_include_directories(pmloci_mesh PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_compile_definitions(pmloci_mesh PRIVATE PMLOCI_VERSION="${PROJECT_VERSION}")
target_link_libraries(pmloci_mesh
  PUBLIC pmloci::geometry pmloci::loci
  PRIVATE pmloci::geometry_exact CGAL::CGAL nlohmann_json::nlohmann_json pmloci_warnings)

pmloci_install_module(pmloci_mesh mesh)

add_library(pmloci_geometry STATIC
  units.cpp
  orientation.cpp
  mechanism.cpp
  mechanism_io.cpp
  json_reader.cpp
  inverse_kinematics.cpp
  jacobians.cpp
  forward_kinematics.cpp
  polynomial_roots.cpp)
add_library(pmloci::geometry ALIAS pmloci_geometry)
target_include_directories(pmloci_geometry PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_link_libraries(pmloci_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json pmloci_warnings)
add_subdirectory(exact)

# Run-time data location (data_dir.hpp): the build tree falls back on the source tree's data/.
target_sources(pmloci_geometry PRIVATE data_dir.cpp)
set_source_files_properties(data_dir.cpp PROPERTIES COMPILE_DEFINITIONS
  "PMLOCI_SOURCE_DATA_DIR=\"${PMLOCI_DATA_DIR}\";PMLOCI_SOURCE_GENERATED_DIR=\"${PROJECT_SOURCE_DIR}/loci/generated\";PMLOCI_BUILD_TREE=\"${PROJECT_BINARY_DIR}\"")
target_link_libraries(pmloci_geometry PRIVATE ${CMAKE_DL_LIBS})
pmloci_install_module(pmloci_geometry geometry)

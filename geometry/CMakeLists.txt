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

# pmloci::stiffness: virtual joint method (VJM) stiffness models (Pashkevich, Chablat, Wenger 2008):
# generic VJM chains, element compliances, the Orthoglide examples, the five-bar manipulator and
# its stiffness maps, and the JSON leg/manipulator files. Depends on pmloci::geometry and Eigen.
find_package(Threads REQUIRED)
add_library(pmloci_stiffness STATIC
  vjm_chain.cpp beam.cpp orthoglide.cpp five_bar_stiffness.cpp chain_io.cpp)
add_library(pmloci::stiffness ALIAS pmloci_stiffness)
target_include_directories(pmloci_stiffness PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_link_libraries(pmloci_stiffness
  PUBLIC pmloci::geometry Eigen3::Eigen Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json pmloci_warnings)
pmloci_install_module(pmloci_stiffness stiffness)

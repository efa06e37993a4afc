# pmloci::dynamics: inverse dynamics (virtual work and Lagrange), the linear form tau = Y pi,
# base parameters, identification and the DCCL closed loop (thesis, chapter 5). Depends on
# geometry only.
add_library(pmloci_dynamics STATIC
  inertial_model.cpp
  inertial_model_io.cpp
  motion.cpp
  inverse_dynamics.cpp
  lagrange_dynamics.cpp
  regressor.cpp
  base_parameters.cpp
  trajectory.cpp
  simulation.cpp
  identification.cpp
  excitation.cpp
  dynamics_summary.cpp)
add_library(pmloci::dynamics ALIAS pmloci_dynamics)
target_include_directories(pmloci_dynamics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_link_libraries(pmloci_dynamics
  PUBLIC pmloci::geometry Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json pmloci_warnings)
pmloci_install_module(pmloci_dynamics dynamics)

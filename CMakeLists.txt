cmake_minimum_required(VERSION 3.25)  # Debian 12
project(pmloci VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries are linked into the Python extension module (python/) and may be linked
# into a consumer's shared library.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(PMLOCI_BUILD_TESTS "Build tests" ${PROJECT_IS_TOP_LEVEL})
option(PMLOCI_BUILD_BENCHMARKS "Build benchmarks (tests/bench)" ${PROJECT_IS_TOP_LEVEL})
option(PMLOCI_BUILD_SYMBOLIC "GiNaC generators" ON)
option(PMLOCI_BUILD_CLI "Build the pmloci command-line tool" ON)
option(PMLOCI_BUILD_PYTHON "Build the Python package (python/) when Python and pybind11 are found" ON)

# Dependencies: Debian -dev packages only (see README, dependency table).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET GLOBAL gmpxx)
if(PMLOCI_BUILD_SYMBOLIC)
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET GLOBAL ginac>=1.8)
endif()
if(PMLOCI_BUILD_CLI)
  find_package(CLI11 2.1 REQUIRED)
endif()
# Python: Debian's interpreter (the one with numpy and pybind11), unless told otherwise.
if(PMLOCI_BUILD_PYTHON AND PMLOCI_BUILD_CLI AND PMLOCI_BUILD_SYMBOLIC)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    message(STATUS "pmloci: Python ${Python3_VERSION} (${Python3_EXECUTABLE}) and pybind11 ${pybind11_VERSION} found; building the Python package")
  else()
    message(STATUS "pmloci: Python development files or pybind11 not found; the Python package is not built")
  endif()
endif()

# Warnings as a PRIVATE interface target, never global flags.
add_library(pmloci_warnings INTERFACE)
target_compile_options(pmloci_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)

set(PMLOCI_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

# Install rules: pmloci_install_module() (cmake/PmlociInstall.cmake) at the end of each module.
include(cmake/PmlociInstall.cmake)

add_subdirectory(geometry)
add_subdirectory(loci)
add_subdirectory(mesh)
add_subdirectory(stiffness)
add_subdirectory(dynamics)
add_subdirectory(plotting)
if(PMLOCI_BUILD_SYMBOLIC)
  add_subdirectory(symbolic)
  add_subdirectory(report)
endif()
if(PMLOCI_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(PMLOCI_BUILD_PYTHON AND Python3_FOUND AND pybind11_FOUND AND TARGET pmloci_cli)
  add_subdirectory(python)
endif()

add_library(pmloci_all INTERFACE)
target_link_libraries(pmloci_all INTERFACE pmloci::geometry pmloci::loci pmloci::mesh pmloci::plotting)
add_library(pmloci::pmloci ALIAS pmloci_all)
set_target_properties(pmloci_all PROPERTIES EXPORT_NAME pmloci)
install(TARGETS pmloci_all EXPORT pmlociTargets)
pmloci_install_package()

if(PMLOCI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

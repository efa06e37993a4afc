# Install and export of the pmloci library modules.
#
# Adding a module to the installed package is one line at the end of its CMakeLists.txt:
#
#   pmloci_install_module(pmloci_<name> <name>)
#
# It exports the target as pmloci::<name> (the same name as the in-tree alias), installs it into
# the export set read by pmlociConfig.cmake, and installs every header under the module's source
# directory (subdirectories such as detail/ and generated/ included) as
# <prefix>/include/pmloci/<module dir>/..., so that a consumer's "#include "<module>/x.hpp""
# compiles with the targets' include directory <prefix>/include/pmloci. A module whose public
# headers need a new third-party package also adds its find_dependency() to
# cmake/pmlociConfig.cmake.in.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PMLOCI_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/pmloci")
set(PMLOCI_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/pmloci")

function(pmloci_install_module target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT pmlociTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(RELATIVE_PATH dir "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
  install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pmloci/${dir}"
          FILES_MATCHING PATTERN "*.hpp")
  set_property(GLOBAL APPEND PROPERTY PMLOCI_INSTALLED_MODULES ${name})
endfunction()

# Called once from the top-level CMakeLists.txt after every module: the export file, the package
# configuration and version files, and the data files.
function(pmloci_install_package)
  # The warning flags are a PRIVATE (link-only) dependency of every module; the static libraries
  # name it in their link interface, so it is exported too (it carries no usage requirement).
  install(TARGETS pmloci_warnings EXPORT pmlociTargets)
  install(EXPORT pmlociTargets NAMESPACE pmloci:: DESTINATION ${PMLOCI_INSTALL_CMAKEDIR})
  get_property(PMLOCI_MODULES GLOBAL PROPERTY PMLOCI_INSTALLED_MODULES)
  set(PMLOCI_DATA_INSTALL_DIR "${PMLOCI_INSTALL_DATADIR}")
  configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/pmlociConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/pmlociConfig.cmake"
    INSTALL_DESTINATION ${PMLOCI_INSTALL_CMAKEDIR}
    PATH_VARS PMLOCI_DATA_INSTALL_DIR)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/pmlociConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/pmlociConfig.cmake" "${PROJECT_BINARY_DIR}/pmlociConfigVersion.cmake"
          DESTINATION ${PMLOCI_INSTALL_CMAKEDIR})
  # Data: mechanism and stiffness files, and the generated locus kernels with their LaTeX/CAS text
  # (copied into the report by `pmloci analyze`).
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/mechanisms" "${PROJECT_SOURCE_DIR}/data/stiffness"
          DESTINATION ${PMLOCI_INSTALL_DATADIR})
  install(FILES "${PROJECT_SOURCE_DIR}/data/README.md" DESTINATION ${PMLOCI_INSTALL_DATADIR})
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/loci/generated/" DESTINATION ${PMLOCI_INSTALL_DATADIR}/generated)
endfunction()

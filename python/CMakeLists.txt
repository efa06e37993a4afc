# The Python package pmloci: the extension module pmloci._pmloci (pybind11, numpy arrays) and the
# pure-Python layer pmloci/__init__.py. Built into <build>/python/pmloci; use it from the build
# tree with PYTHONPATH=<build>/python. Installed into the prefix's site-packages
# (PMLOCI_PYTHON_INSTALL_DIR, relative to the prefix).
pybind11_add_module(pmloci_python MODULE
  src/module.cpp src/convert.cpp src/bind_geometry.cpp src/bind_loci.cpp src/bind_exact.cpp src/bind_symbolic.cpp
  src/bind_stiffness.cpp)
# pmloci_cli: its unit conversions of the Jacobian blocks (cli/common.hpp), so that the numbers
# are those of `pmloci jacobian` in the same units.
target_link_libraries(pmloci_python PRIVATE pmloci_cli pmloci::geometry
  pmloci::geometry_exact pmloci::loci pmloci::symbolic pmloci::stiffness pmloci_warnings)
set_target_properties(pmloci_python PROPERTIES OUTPUT_NAME _pmloci
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python/pmloci")

# The pure-Python files, copied next to the extension (re-copied when they change).
file(GLOB pmloci_python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/pmloci/*.py")
foreach(f IN LISTS pmloci_python_sources)
  get_filename_component(name "${f}" NAME)
  configure_file("${f}" "${PROJECT_BINARY_DIR}/python/pmloci/${name}" COPYONLY)
endforeach()

if(NOT PMLOCI_PYTHON_INSTALL_DIR)
  # The interpreter's platlib relative to its data prefix: lib/python3.11/dist-packages on Debian
  # (on sys.path for the prefix /usr/local), lib/python3.X/site-packages elsewhere.
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c
    "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
    OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(PMLOCI_PYTHON_INSTALL_DIR "${site}" CACHE STRING "Python package directory, relative to the prefix")
endif()
install(TARGETS pmloci_python LIBRARY DESTINATION "${PMLOCI_PYTHON_INSTALL_DIR}/pmloci")
install(FILES ${pmloci_python_sources} DESTINATION "${PMLOCI_PYTHON_INSTALL_DIR}/pmloci")

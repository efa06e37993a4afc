# ctest script: install pmloci into a temporary prefix, move the prefix (the package must be
# relocatable), build this directory as an outside project with find_package(pmloci REQUIRED),
# run it and compare its output with expected_output.txt; check that the installed pmloci finds
# the installed data by itself (not the source tree's) and that no installed CMake file names the
# build or source tree.
# Variables: BUILD_DIR (pmloci's build tree), SOURCE_DIR (pmloci's source tree), WORK (a scratch
# directory outside the build tree), optionally LAUNCHER (compiler launcher for the consumer),
# PYTHON and PYTHON_SITE (the interpreter and the package directory relative to the prefix, when
# the Python package is built: it is imported from the moved prefix by a fresh interpreter).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(staged "${WORK}/staged")
set(prefix "${WORK}/moved prefix")  # a space in the path on purpose

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
endfunction()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${staged}")
file(RENAME "${staged}" "${prefix}")

foreach(f include/pmloci/geometry/jacobians.hpp include/pmloci/geometry/actuated_line_basis.hpp
          include/pmloci/geometry/exact/exact_line.hpp include/pmloci/loci/generated/type2_family.gen.hpp
          include/pmloci/stiffness/vjm_chain.hpp include/pmloci/plotting/gnuplot.hpp
          include/pmloci/dynamics/inverse_dynamics.hpp
          lib/cmake/pmloci/pmlociConfig.cmake lib/cmake/pmloci/pmlociConfigVersion.cmake
          share/pmloci/mechanisms/figure_b207_r300.json share/pmloci/stiffness/five_bar_prototype.json
          share/pmloci/generated/type2_family.gen.tex bin/pmloci)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# Relocatable: no installed CMake file names the build tree, the source tree or the staging prefix.
file(GLOB cmake_files "${prefix}/lib/cmake/pmloci/*.cmake")
foreach(f IN LISTS cmake_files)
  file(READ "${f}" text)
  foreach(tree "${BUILD_DIR}" "${SOURCE_DIR}" "${staged}")
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names ${tree}")
    endif()
  endforeach()
endforeach()

# The installed tool finds <prefix>/share/pmloci relative to itself.
unset(ENV{PMLOCI_DATA_DIR})
run("${prefix}/bin/pmloci" --version)
if(NOT run_out MATCHES "data: ${prefix}/share/pmloci")
  message(FATAL_ERROR "installed pmloci --version: expected data: ${prefix}/share/pmloci, got ${run_out}")
endif()
# ... and uses it for its defaults (the stiffness model file of `pmloci stiffness`).
run("${prefix}/bin/pmloci" stiffness "${prefix}/share/pmloci/mechanisms/prototype_table_3_1.json"
    --pose 0,0,300,0,0,0)

set(launcher)
if(LAUNCHER)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
run("${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}" -B "${WORK}/consumer" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${prefix}" ${launcher})
run("${CMAKE_COMMAND}" --build "${WORK}/consumer")
execute_process(COMMAND "${CMAKE_COMMAND}" -DEXE=${WORK}/consumer/consumer
                        -DEXPECTED=${CMAKE_CURRENT_LIST_DIR}/expected_output.txt
                        -P "${CMAKE_CURRENT_LIST_DIR}/run_and_compare.cmake" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed consumer's output differs")
endif()

if(PYTHON)
  set(ENV{PYTHONPATH} "${prefix}/${PYTHON_SITE}")
  file(WRITE "${WORK}/check_python.py" [=[
import numpy
import pmloci
m = pmloci.load_mechanism(pmloci.data_path("mechanisms/figure_b207_r300.json"))
print(pmloci.__file__)
print(pmloci.data_dir())
print("det J =", pmloci.jacobians(m, numpy.array([20.0, -10, 300, 10, 30, 30]))["det_J"][0], "(deg/mm)^3")
]=])
  run("${PYTHON}" "${WORK}/check_python.py")
  if(NOT run_out MATCHES "^${prefix}/${PYTHON_SITE}/pmloci/__init__.py\n${prefix}/share/pmloci\n")
    message(FATAL_ERROR "the installed Python package: expected it under ${prefix}/${PYTHON_SITE} with data ${prefix}/share/pmloci, got:\n${run_out}")
  endif()
  message(STATUS "installed Python package: ${run_out}")
endif()
file(REMOVE_RECURSE "${WORK}")

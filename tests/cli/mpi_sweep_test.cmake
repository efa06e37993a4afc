# ctest script: the MPI sweep driver gives the same output file as `pmloci sweep`.
# Oracle: `pmloci sweep` in one process (itself bit-identical for any thread count) on the same
# grid; the files are compared byte for byte, for two ranks and for a range that leaves a rank
# with fewer points than the other.
# Variables: PMLOCI, PMLOCI_MPI, MPIEXEC, MECH, WORK.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(common_args sweep "${MECH}" --alpha1 20:45:3 --r 400:504:2 --resolution 19,13)
# The README's command, `mpirun --allow-run-as-root -np 2 pmloci-mpi sweep ...`, as it is: it
# runs as root (CI, the README's set-up) and as a user; no environment variable helps it here.
unset(ENV{OMPI_ALLOW_RUN_AS_ROOT})
unset(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM})
set(mpirun "${MPIEXEC}" --allow-run-as-root -np 2)

function(run_and_compare tag)
  execute_process(COMMAND "${PMLOCI}" ${common_args} ${ARGN} --threads 1 --out "${WORK}/${tag}_single.json"
                  RESULT_VARIABLE rc_single OUTPUT_VARIABLE out_single ERROR_VARIABLE err_single)
  if(NOT rc_single EQUAL 0)
    message(FATAL_ERROR "pmloci sweep failed (${rc_single}): ${out_single} ${err_single}")
  endif()
  execute_process(COMMAND ${mpirun} "${PMLOCI_MPI}" ${common_args} ${ARGN} --threads 1
                          --out "${WORK}/${tag}_mpi.json"
                  RESULT_VARIABLE rc_mpi OUTPUT_VARIABLE out_mpi ERROR_VARIABLE err_mpi)
  if(NOT rc_mpi EQUAL 0)
    message(FATAL_ERROR "mpirun -np 2 pmloci-mpi sweep failed (${rc_mpi}): ${out_mpi} ${err_mpi}")
  endif()
  file(READ "${WORK}/${tag}_single.json" single)
  file(READ "${WORK}/${tag}_mpi.json" mpi)
  string(LENGTH "${single}" n)
  if(n LESS 200)
    message(FATAL_ERROR "suspiciously short sweep output: ${single}")
  endif()
  if(NOT single STREQUAL mpi)
    message(FATAL_ERROR "${tag}: the MPI output differs from the single-process output")
  endif()
  message(STATUS "${tag}: ${n} bytes identical; ${out_mpi}")
endfunction()

run_and_compare(full)
run_and_compare(range --range 1:4)

# Bad input is reported once per rank with exit code 2 and no file.
execute_process(COMMAND ${mpirun} "${PMLOCI_MPI}" ${common_args} --volume v3
                        --out "${WORK}/bad.json"
                RESULT_VARIABLE rc_bad ERROR_VARIABLE err_bad OUTPUT_QUIET)
if(rc_bad EQUAL 0 OR NOT err_bad MATCHES "--volume")
  message(FATAL_ERROR "bad --volume: expected a non-zero exit naming --volume, got ${rc_bad}: ${err_bad}")
endif()
if(EXISTS "${WORK}/bad.json")
  message(FATAL_ERROR "bad input left an output file")
endif()

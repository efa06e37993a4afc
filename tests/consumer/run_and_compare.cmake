# Runs EXE (with optional ARGS, ;-separated) and compares its standard output with EXPECTED
# byte for byte. Used for the README example, in the build tree and as an installed consumer.
execute_process(COMMAND "${EXE}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} exited with ${rc}: ${out} ${err}")
endif()
file(READ "${EXPECTED}" expected)
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "${EXE}: output differs from ${EXPECTED}\n--- got:\n${out}--- expected:\n${expected}")
endif()
message(STATUS "output of ${EXE} matches ${EXPECTED}")

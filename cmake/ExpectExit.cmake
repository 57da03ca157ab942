# cmake -DCMD=prog -DARGS=a|b|c -DEXPECT_CODE=n [-DEXPECT_OUTPUT=regex] [-DEXPECT_STDERR=regex]
#       [-DEXPECT_STDOUT=regex] [-DEXPECT_LAST_LINE=regex] -P cmake/ExpectExit.cmake
# Runs prog with the |-separated arguments; fails unless it exits with EXPECT_CODE and its
# output matches (EXPECT_OUTPUT: stdout and stderr together). (CTest's WILL_FAIL accepts any
# non-zero code; this checks the exact one.) Always fails on signs of a crash; for the bad
# input (2) and internal error (1) codes, stderr must also carry an "error" line.
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${CMD} ${args} RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL EXPECT_CODE)
  message(FATAL_ERROR "expected exit code ${EXPECT_CODE}, got ${code}\nstdout: ${out}\nstderr: ${err}")
endif()
if(err MATCHES "terminate called|Segmentation fault|Aborted|core dumped")
  message(FATAL_ERROR "crashed\nstdout: ${out}\nstderr: ${err}")
endif()
if((EXPECT_CODE EQUAL 1 OR EXPECT_CODE EQUAL 2) AND NOT err MATCHES "error")
  message(FATAL_ERROR "exit code ${code} but no error line on stderr: ${err}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}': ${err}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}': ${out}")
endif()
if(DEFINED EXPECT_LAST_LINE)
  string(STRIP "${out}" stripped)
  string(REGEX MATCH "[^\n]*$" last "${stripped}")
  if(NOT last MATCHES "${EXPECT_LAST_LINE}")
    message(FATAL_ERROR "last line '${last}' does not match '${EXPECT_LAST_LINE}'")
  endif()
endif()
message(STATUS "exit code ${code} as expected\n${out}${err}")

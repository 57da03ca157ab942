# cmake -DCMD=prog -DARGS=a|b|c -DEXPECT_CODE=n [-DEXPECT_STDERR=regex] -P expect_exit.cmake
# Runs prog with the |-separated arguments; fails unless it exits with EXPECT_CODE and, when
# given, its stderr matches EXPECT_STDERR. (CTest's WILL_FAIL accepts any non-zero code.)
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${CMD} ${args} RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL EXPECT_CODE)
  message(FATAL_ERROR "expected exit code ${EXPECT_CODE}, got ${code}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}': ${err}")
endif()
message(STATUS "exit code ${code} as expected: ${err}")

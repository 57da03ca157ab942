# cmake -DLGT=lgt -DMANIFEST=m.json -DWORK=dir -P rerun_identical.cmake
# Runs a suite twice with the same seeds (-j 2, then -j 1) and checks that the two
# summary.json files are byte-for-byte identical (timing lives in timing.json), and that the
# density sweep wrote its table and plot.
foreach(j 2 1)
  execute_process(COMMAND ${LGT} suite ${MANIFEST} -j ${j} -o ${WORK}/j${j}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "lgt suite -j ${j} exited ${code}\n${out}${err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/j2/summary.json
                        ${WORK}/j1/summary.json RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "summary.json differs between two runs of the same suite")
endif()
foreach(f summary.md timing.json density.png)
  if(NOT EXISTS ${WORK}/j1/${f})
    message(FATAL_ERROR "${f} was not written")
  endif()
endforeach()
file(READ ${WORK}/j1/summary.md md)
if(NOT md MATCHES "## Metric versus density")
  message(FATAL_ERROR "summary.md has no density tables")
endif()
message(STATUS "two runs gave identical summary.json")

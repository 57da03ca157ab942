# cmake -DLGT=lgt -DSUITE=dir -DGOLDEN=dir -P suite_report.cmake
# Issue 14.3: lgt suite wrote report.html into its folder; lgt report rewrites it with a
# comparison against the golden suite. The page holds the overall and per-scenario tables,
# the chart (which exists), the comparison, and a link to every run's own report.
if(NOT EXISTS ${SUITE}/report.html)
  message(FATAL_ERROR "lgt suite wrote no report.html into ${SUITE}")
endif()
execute_process(COMMAND ${LGT} report ${SUITE} --baseline ${GOLDEN}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "lgt report exited ${code}\n${out}${err}")
endif()
file(READ ${SUITE}/report.html html)
foreach(needle "<h1>suite ci</h1>" "Forecast metrics" "By scenario" "roundabout"
               "report/by_scenario.png" "no regression" "runs/ci_small-cv-s1-x1/report.html")
  string(FIND "${html}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "report.html lacks '${needle}'")
  endif()
endforeach()
if(NOT EXISTS ${SUITE}/report/by_scenario.png)
  message(FATAL_ERROR "report/by_scenario.png was not written")
endif()
execute_process(COMMAND ${LGT} report ${SUITE}/runs/ci_small-cv-s1-x1 --baseline ${GOLDEN}
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "not a suite folder")
  message(FATAL_ERROR "--baseline on a run folder: exit ${code}, ${err}")
endif()
message(STATUS "suite report ok")

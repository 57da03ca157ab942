# cmake -DLGT=lgt -DSCENARIO=x.sumocfg -DPREDICTOR=p -DWORK=dir -P determinism.cmake
# Runs the same scenario, seed and predictor twice and fails unless the two metrics.json
# are identical apart from the clock (manifest timing_s, wall_s, started_utc) and the two
# graded.csv files are byte-identical.
foreach(run a b)
  file(REMOVE_RECURSE ${WORK}/${run})
  execute_process(COMMAND ${LGT} run ${SCENARIO} -p ${PREDICTOR} --end 40 --seed 7 -q
                          -o ${WORK}/${run}
                  RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "run ${run} exited with ${code}: ${err}")
  endif()
  file(READ ${WORK}/${run}/metrics.json json)
  foreach(key timing_s wall_s started_utc)
    string(JSON json REMOVE "${json}" manifest ${key})
  endforeach()
  set(metrics_${run} "${json}")
  file(SHA256 ${WORK}/${run}/graded.csv graded_${run})
endforeach()
if(NOT metrics_a STREQUAL metrics_b)
  message(FATAL_ERROR "metrics.json differ between two identical ${PREDICTOR} runs:\n"
                      "${metrics_a}\n---\n${metrics_b}")
endif()
if(NOT graded_a STREQUAL graded_b)
  message(FATAL_ERROR "graded.csv differs between two identical ${PREDICTOR} runs")
endif()
string(JSON count GET "${metrics_a}" overall count)
if(count LESS 100)
  message(FATAL_ERROR "only ${count} forecasts graded: the comparison proves little")
endif()
message(STATUS "identical: ${PREDICTOR}, ${count} graded forecasts")

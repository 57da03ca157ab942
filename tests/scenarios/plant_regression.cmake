# cmake -DLGT=lgt -DGOLDEN=dir -DWORK=dir -P plant_regression.cmake
# Copies the golden suite summary with one metric worsened (overall lane minFDE6 -> 1000 m,
# far beyond any tolerance) and checks that `lgt compare` exits 3 (regression) and names
# minFDE6 in its last line.
file(READ ${GOLDEN}/summary.json doc)
string(JSON fde GET "${doc}" overall lane min_fde6)
string(JSON doc SET "${doc}" overall lane min_fde6 "1000")
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/summary.json "${doc}")
execute_process(COMMAND ${LGT} compare ${GOLDEN} ${WORK} RESULT_VARIABLE code OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT code EQUAL 3)
  message(FATAL_ERROR "expected exit code 3 (regression), got ${code}\n${out}${err}")
endif()
string(STRIP "${out}" out)
string(REGEX MATCH "[^\n]*$" last "${out}")
if(NOT last MATCHES "^REGRESSION in minFDE6 .*overall/lane minFDE6")
  message(FATAL_ERROR "last line does not name the metric: '${last}'")
endif()
message(STATUS "planted regression (minFDE6 ${fde} -> 1000) found: ${last}")

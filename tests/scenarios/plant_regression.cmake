# cmake -DLGT=lgt -DGOLDEN=dir -DWORK=dir -P plant_regression.cmake
# Copies the golden suite summary with one metric worsened (overall lane minFDE6 -> 1000 m,
# far beyond any tolerance) and checks that `lgt compare` exits 3 (regression) and names
# minFDE6 in its last line. Then the same for a plausibility share of the predictor's modes
# (overall lane acc@0.1s -> 0.99), and a change of the truth's share, which is a note only.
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

# compare_planted(DOC EXPECTED_CODE LAST_LINE_REGEX): writes DOC as NEW and compares.
function(compare_planted doc want_code want_last)
  file(WRITE ${WORK}/summary.json "${doc}")
  execute_process(COMMAND ${LGT} compare ${GOLDEN} ${WORK} RESULT_VARIABLE code
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL want_code)
    message(FATAL_ERROR "expected exit code ${want_code}, got ${code}\n${out}${err}")
  endif()
  string(STRIP "${out}" out)
  string(REGEX MATCH "[^\n]*$" last "${out}")
  if(NOT last MATCHES "${want_last}")
    message(FATAL_ERROR "last line '${last}' does not match '${want_last}'")
  endif()
  set(compare_out "${out}" PARENT_SCOPE)
  message(STATUS "planted: ${last}")
endfunction()

file(READ ${GOLDEN}/summary.json golden)
string(JSON doc SET "${golden}" overall lane plausibility modes accel_share_10hz "0.99")
compare_planted("${doc}" 3 "^REGRESSION in acc@0.1s .*overall \\[all modes\\]/lane acc@0.1s")
string(JSON doc SET "${golden}" overall lane plausibility truth accel_share_10hz "0.99")
compare_planted("${doc}" 0 "^no regression")
if(NOT compare_out MATCHES "note: overall/lane: the truth's acc@0.1s changed")
  message(FATAL_ERROR "no note on the truth's change:\n${compare_out}")
endif()

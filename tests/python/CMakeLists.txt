# The Python package (python/) under Debian's python3-pytest, against the built module.
if(NOT TARGET lgt_python OR NOT TARGET lgt)
  return()
endif()
add_test(NAME python_lgt
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LGT_BINARY=$<TARGET_FILE:lgt>;LGT_SOURCE_DIR=${PROJECT_SOURCE_DIR};SUMO_HOME=${SUMO_HOME_DIR}")
if(LGT_SANITIZE)
  # An instrumented extension module needs the sanitizer runtime in the interpreter, which
  # has none: preload clang's shared one (Python's own allocations are not ours: no leak
  # check). The test keeps LD_PRELOAD away from the lgt processes it starts, which carry
  # the runtime themselves.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND python_env "LD_PRELOAD=${asan_runtime}" "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1")
endif()
set_tests_properties(python_lgt PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT "${python_env}")

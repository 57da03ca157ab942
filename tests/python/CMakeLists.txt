# The Python package (python/) under Debian's python3-pytest, against the built module.
if(NOT TARGET lgt_python OR NOT TARGET lgt)
  return()
endif()
add_test(NAME python_lgt
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_lgt PROPERTIES TIMEOUT 300 LABELS python
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LGT_BINARY=$<TARGET_FILE:lgt>;LGT_SOURCE_DIR=${PROJECT_SOURCE_DIR};SUMO_HOME=${SUMO_HOME_DIR}")

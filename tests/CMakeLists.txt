# Tests mirror the sources: tests/<folder>/ holds the tests of <folder>/.
foreach(dir core maps sim predictor render scenarios cli scripts python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

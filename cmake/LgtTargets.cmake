# lgt_library(<name> [PUBLIC deps...] [PRIVATE deps...])
# One library per top-level folder: <name>/include (public) + <name>/src/*.cpp,
# target lgt_<name> with alias lgt::<name>.
function(lgt_library name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(srcs)
    add_library(lgt_${name} STATIC ${srcs})
    target_include_directories(lgt_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(lgt_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    set_target_properties(lgt_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(lgt_${name} INTERFACE)
    target_include_directories(lgt_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(lgt_${name} INTERFACE ${ARG_PUBLIC})
  endif()
  add_library(lgt::${name} ALIAS lgt_${name})
endfunction()

# lgt_test(<name> [NO_CLI] SOURCES ... LIBS ...): a GoogleTest executable registered with
# CTest. Without NO_CLI it gets LGT_BINARY (the lgt executable's path) and so depends on lgt;
# NO_CLI tests build without the cli (and everything it links).
function(lgt_test name)
  cmake_parse_arguments(ARG "NO_CLI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/omp_passive.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} lgt::core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LGT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LGT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(NOT ARG_NO_CLI)
    target_compile_definitions(${name} PRIVATE LGT_BINARY="$<TARGET_FILE:lgt>")
  endif()
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}" LABELS "${ARG_LABELS}")
endfunction()

# lgt_cli_test(NAME CODE PATTERN CMD...): the one way a test runs a program: passes when CMD
# exits with exactly CODE and its stdout + stderr match the regex PATTERN
# (cmake/ExpectExit.cmake: also no sign of a crash, and an error line for codes 1 and 2).
# SUMO_HOME is set, TIMEOUT 300 (set_tests_properties afterwards to change either).
function(lgt_cli_test name code pattern cmd)
  list(JOIN ARGN "|" args)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCMD=${cmd} "-DARGS=${args}" -DEXPECT_CODE=${code}
            "-DEXPECT_OUTPUT=${pattern}" -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}" TIMEOUT 300)
endfunction()

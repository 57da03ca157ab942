# The Python package `lgt` (pybind11 from Debian's pybind11-dev): build/python/lgt holds
# the compiled _lgt module and __init__.py, so PYTHONPATH=build/python makes `import lgt`
# work. It loads LibTorch only when asked for a network (liblgt_torch.so, torch_backend.h).
# Debian's own Python (its numpy, pytest and torch), not whatever python3 comes first on
# PATH (a pyenv shim, say).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found (Debian's pybind11-dev): no Python package")
  return()
endif()
pybind11_add_module(lgt_python src/lgt_module.cpp)
set_target_properties(lgt_python PROPERTIES OUTPUT_NAME _lgt
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/lgt)
target_link_libraries(lgt_python PRIVATE lgt::sim lgt::predictor lgt::maps)
add_custom_command(TARGET lgt_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/lgt/__init__.py
          ${CMAKE_BINARY_DIR}/python/lgt/__init__.py)
set(LGT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)

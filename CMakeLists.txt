cmake_minimum_required(VERSION 3.20)
project(lgt VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LgtTargets)

option(LGT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LGT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
# CI builds with LGT_WERROR=ON (scripts/build.sh reads it from the environment): a new
# warning fails the build there, not only in a log nobody reads.
option(LGT_WERROR "Treat compiler warnings as errors" OFF)
if(LGT_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizer build (scripts/sanitize.sh): ASan + UBSan over everything lgt compiles.
# LGT_FUZZ (scripts/fuzz.sh, clang) adds libFuzzer's coverage and the fuzz/ targets.
option(LGT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LGT_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies LGT_SANITIZE)" OFF)
if(LGT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LGT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(LGT_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(LGT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version is baked into the binary for the run manifest; the git revision too, but
# refreshed at every build (cli/CMakeLists.txt), not only when CMake configures.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUMO REQUIRED)
find_package(Threads REQUIRED)
find_package(Torch REQUIRED)
find_package(PNG REQUIRED)
# libdeflate compresses the PNG image data (about twice zlib's speed at level 1); libpng
# writes the file around it. Debian ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

# liblgt_torch.so (predictor/) goes to build/lib; every program built here finds it there
# through its run path (installed ones beside the executable: torch_backend.h).
set(CMAKE_BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(sim)
add_subdirectory(predictor)
add_subdirectory(render)
add_subdirectory(scenarios)
add_subdirectory(cli)
add_subdirectory(python)
if(LGT_FUZZ)
  add_subdirectory(fuzz)
endif()

# cmake --install: the executable (cli/) and its resources below <prefix>/share/lgt, where
# lgt::core::resource_dir() finds them wherever the prefix is moved.
install(DIRECTORY scenarios/ DESTINATION share/lgt/scenarios
        PATTERN "include" EXCLUDE PATTERN "src" EXCLUDE
        PATTERN "CMakeLists.txt" EXCLUDE PATTERN "README.md" EXCLUDE)
install(FILES predictor/models/lgt_default.pt DESTINATION share/lgt/predictor/models)

if(LGT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LGT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

cmake_minimum_required(VERSION 3.25)
# C is enabled only because FindHDF5 probes the HDF5 C library with a C test program.
project(shellfrag VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Physics of breaking shells: scans, DEM simulations, fragment statistics")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(SHELLFRAG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHELLFRAG_WERROR "Treat compiler warnings as errors" OFF)
option(SHELLFRAG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHELLFRAG_BUILD_BENCH "Build the Google Benchmark programs" ON)
# libFuzzer harnesses of the input readers (fuzz/): Clang only, every library built with
# -fsanitize=fuzzer-no-link plus ASan and UBSan; scripts/fuzz.sh configures and runs them.
option(SHELLFRAG_FUZZ "Build the libFuzzer harnesses (needs Clang)" OFF)
# The Python module (python/, pybind11): its static libraries then need position-independent
# code. Off in the sanitizer and fuzzing builds (a sanitized extension needs a preloaded runtime).
option(SHELLFRAG_BUILD_PYTHON "Build the Python module shellfrag (pybind11)" ON)
if(SHELLFRAG_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(shellfrag_warnings INTERFACE)
target_compile_options(shellfrag_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SHELLFRAG_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict inside libstdc++ for `"literal" + std::string&&` at -O2
# (GCC bug 105329, a false positive fixed in GCC 13); it fires on correct code only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(shellfrag_warnings INTERFACE -Wno-restrict)
endif()
if(SHELLFRAG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHELLFRAG_FUZZ needs Clang (libFuzzer): configure with CXX=clang++-14 CC=clang-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHELLFRAG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Built-in sanitizer options for every executable (empty when not sanitizing).
add_library(shellfrag_executable_defaults INTERFACE)
if(SHELLFRAG_SANITIZE)
  target_sources(shellfrag_executable_defaults INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp)
endif()

include(ShellfragVersion)

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(compare)
add_subdirectory(sim)
add_subdirectory(imaging)
add_subdirectory(sweep)
add_subdirectory(match)
add_subdirectory(report)
add_subdirectory(app)
if(SHELLFRAG_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(SHELLFRAG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHELLFRAG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SHELLFRAG_FUZZ)
  add_subdirectory(fuzz)
endif()

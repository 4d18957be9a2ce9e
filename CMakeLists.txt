cmake_minimum_required(VERSION 3.25)
project(colourconv VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Colour science and frame-buffer library with the colourconv tool")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COLOURCONV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COLOURCONV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(COLOURCONV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COLOURCONV_WERROR "Treat warnings as errors" OFF)
option(COLOURCONV_SANITIZE_THREADS "Build with ThreadSanitizer (the concurrency tests)" OFF)
option(COLOURCONV_BUILD_CLI "Build the colourconv command" ON)
option(COLOURCONV_FUZZ "Build the fuzz targets as libFuzzer programs (clang; with COLOURCONV_SANITIZE)" OFF)
option(COLOURCONV_OIIO_MODULE
       "Build the OpenImageIO module (TIFF, JPEG, OpenEXR, ... files); without it those files are refused with a message"
       ON)

# Warnings and floating point: -ffp-contract=off forbids the compiler from
# fusing a*b+c into an FMA, so that scalar and SIMD paths round identically
# and can be compared bit for bit.
add_library(colourconv_options INTERFACE)
target_compile_options(colourconv_options INTERFACE
  -Wall -Wextra -Wpedantic -ffp-contract=off
  $<$<BOOL:${COLOURCONV_WERROR}>:-Werror>)
if(COLOURCONV_SANITIZE)
  target_compile_options(colourconv_options INTERFACE
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(colourconv_options INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
if(COLOURCONV_SANITIZE_THREADS)
  target_compile_options(colourconv_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(colourconv_options INTERFACE -fsanitize=thread)
endif()
if(COLOURCONV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COLOURCONV_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in everything the targets run; the targets
  # themselves link its main (tests/fuzz).
  target_compile_options(colourconv_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_subdirectory(colour)
add_subdirectory(framebuffer)
if(COLOURCONV_BUILD_CLI)
  add_subdirectory(cli)
endif()

if(COLOURCONV_BUILD_TESTS OR COLOURCONV_FUZZ OR COLOURCONV_SANITIZE_THREADS)
  enable_testing()
endif()
if(COLOURCONV_BUILD_TESTS OR COLOURCONV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(COLOURCONV_BUILD_TESTS OR COLOURCONV_SANITIZE_THREADS)
  add_subdirectory(tests/concurrency)
endif()
if(COLOURCONV_BUILD_TESTS)
  if(NOT COLOURCONV_BUILD_CLI)
    message(FATAL_ERROR "The tests run the colourconv command: COLOURCONV_BUILD_CLI=ON, or "
                        "COLOURCONV_BUILD_TESTS=OFF")
  endif()
  add_subdirectory(tests)
endif()

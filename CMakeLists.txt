cmake_minimum_required(VERSION 3.25)
project(handtrack LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HT_BUILD_BENCHMARKS "Build Google Benchmark targets (when the library is found)" ON)
# The objective's loops are written for the vector units (AVX2 where the machine has it).
# AVX-512 stays off: with Eigen it gains little here and GCC 12 floods the build with
# false -Warray-bounds/-Wuninitialized reports from its intrinsics. Off for a binary that
# must run on other x86-64 machines.
option(HT_NATIVE "Compile for this machine's instruction set (-march=native)" ON)
option(HT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HT_FUZZ "Build the libFuzzer targets (tests/fuzz); needs clang++" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
# OpenCV for drawing only (contact sheets, figures); PNGs go through libpng (datasets/png_io.h).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)  # the animations (eval/gif_writer.h)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_compile_options(-Wall -Wextra)
if(HT_NATIVE)
  add_compile_options(-march=native -mno-avx512f)
  # Whether this machine has AVX-512 (F, DQ, VL): the objective's pair loops use it
  # (tracker/CMakeLists.txt), nothing else does.
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS -march=native)
  check_cxx_source_compiles([[
#if !defined(__AVX512F__) || !defined(__AVX512DQ__) || !defined(__AVX512VL__)
#error no AVX-512
#endif
int main() { return 0; }]] HT_HAVE_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports a false -Wrestrict inside std::string (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()

# Sanitizers: every target, so that the tests, the handtrack binary and the libraries are
# all instrumented. An error stops the program (-fno-sanitize-recover).
set(HT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                       -fno-sanitize-recover=undefined)
if(HT_SANITIZE)
  add_compile_options(${HT_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
if(HT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HT_FUZZ=ON needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ ...")
  endif()
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link ${HT_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything includes from the repository root: #include "tracker/..."
set(HT_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(tracker)
add_subdirectory(datasets)
add_subdirectory(eval)

if(HT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(HT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(HT_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()

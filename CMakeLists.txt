cmake_minimum_required(VERSION 3.22)
project(satinflow VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SATINFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SATINFLOW_TESTS "Build the tests" ON)
option(SATINFLOW_BENCH "Build the benchmarks" ON)
# The libFuzzer harnesses of fuzz/ (scripts/fuzz.sh): clang only; everything
# is built with the sanitizers and with libFuzzer's coverage instrumentation.
option(SATINFLOW_FUZZ "Build the libFuzzer harnesses (clang; implies SATINFLOW_SANITIZE)" OFF)

# (-Wno-psabi: GCC notes where a vector type is passed differently without
# AVX or AVX-512; lane types never cross between files built differently.)
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-psabi)
# No fused multiply-adds: every build computes the same bits whatever the
# instruction set, so the outputs are byte-identical across builds.
add_compile_options(-ffp-contract=off)
# Math functions need not set errno (nothing reads it after them), so square
# roots run inline and on vectors; no result changes.
add_compile_options(-fno-math-errno)
# Instruction set. auto: x86-64-v3 (AVX2, FMA, BMI2; two to four doubles a
# vector instruction) when the machine that builds has it, the compiler's
# default otherwise; default: the compiler's default; anything else is
# passed to -march (the binaries then need such a processor).
set(SATINFLOW_ARCH "auto" CACHE STRING "Instruction set: auto, default or an -march value")
# Sets OUT to LEVEL (x86-64-v3 or -v4) when cmake/cpu_has_<level>.cpp, built
# and run here, says this machine runs it.
function(satinflow_cpu_runs LEVEL OUT)
  string(REPLACE "-" "_" name ${LEVEL})
  try_run(SATINFLOW_${name}_RUN SATINFLOW_${name}_COMPILE ${CMAKE_BINARY_DIR}/cpu_check_${name}
          ${CMAKE_SOURCE_DIR}/cmake/cpu_has_${name}.cpp)
  if(SATINFLOW_${name}_COMPILE AND SATINFLOW_${name}_RUN EQUAL 0)
    set(${OUT} ${LEVEL} PARENT_SCOPE)
  endif()
endfunction()
set(SATINFLOW_MARCH "")
if(SATINFLOW_ARCH STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT CMAKE_CROSSCOMPILING)
    satinflow_cpu_runs(x86-64-v3 SATINFLOW_MARCH)
  endif()
elseif(NOT SATINFLOW_ARCH STREQUAL "default")
  set(SATINFLOW_MARCH ${SATINFLOW_ARCH})
endif()
# The lane-by-lane kernels of curve fitting and nearest points (the contour
# fit and the skeleton's vectorization) gain from AVX-512's eight doubles a
# register and its 32 registers: with auto, they alone are built for
# x86-64-v4 when the machine that builds has it (the rest gains nothing).
set(SATINFLOW_KERNEL_MARCH "")
if(SATINFLOW_ARCH STREQUAL "auto" AND SATINFLOW_MARCH STREQUAL "x86-64-v3")
  satinflow_cpu_runs(x86-64-v4 SATINFLOW_KERNEL_MARCH)
endif()
if(SATINFLOW_MARCH)
  add_compile_options(-march=${SATINFLOW_MARCH})
  message(STATUS "satinflow: -march=${SATINFLOW_MARCH}")
else()
  message(STATUS "satinflow: the compiler's default instruction set")
endif()
if(SATINFLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SATINFLOW_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(SATINFLOW_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SATINFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(TEXT REQUIRED IMPORTED_TARGET freetype2 harfbuzz fontconfig)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
# cpp-httplib: Debian builds it as a library; its pkg-config file carries the
# definitions (TLS, compression) the library was built with, which change its
# classes' layout, so they must be the same here.
find_path(HTTPLIB_INCLUDE httplib.h REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

file(GLOB_RECURSE SATINFLOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(satinflow STATIC ${SATINFLOW_SOURCES})
target_include_directories(satinflow
  PUBLIC ${CMAKE_SOURCE_DIR}/include
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(satinflow PUBLIC PNG::PNG Threads::Threads nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Cairo, FreeType, HarfBuzz, Fontconfig and librsvg are loaded on first use
# (src/util/shared_library.hpp): their headers here, their libraries not
# linked. (Cairo's and the text libraries' headers for the library's users
# too: src/preview/surface_png.hpp includes cairo.h.)
target_include_directories(satinflow SYSTEM PUBLIC ${CAIRO_INCLUDE_DIRS} ${TEXT_INCLUDE_DIRS})
target_include_directories(satinflow SYSTEM PRIVATE ${RSVG_INCLUDE_DIRS})
target_compile_options(satinflow PRIVATE ${RSVG_CFLAGS_OTHER} ${CAIRO_CFLAGS_OTHER} ${TEXT_CFLAGS_OTHER})
target_compile_definitions(satinflow PUBLIC SATINFLOW_VERSION="${PROJECT_VERSION}")
if(SATINFLOW_KERNEL_MARCH)
  set_source_files_properties(
    ${CMAKE_SOURCE_DIR}/src/geometry/bezier_fit.cpp ${CMAKE_SOURCE_DIR}/src/geometry/bezier_nearest.cpp
    ${CMAKE_SOURCE_DIR}/src/geometry/curve_fit.cpp ${CMAKE_SOURCE_DIR}/src/contour/fit.cpp
    PROPERTIES COMPILE_OPTIONS -march=${SATINFLOW_KERNEL_MARCH})
  message(STATUS "satinflow: curve-fit kernels with -march=${SATINFLOW_KERNEL_MARCH}")
endif()

# The server of `satinflow serve`, with server/assets compiled in.
file(GLOB SATINFLOW_SERVER_ASSETS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/server/assets/*)
set(SATINFLOW_SERVER_ASSETS_CPP ${CMAKE_BINARY_DIR}/generated/server_assets.cpp)
add_custom_command(OUTPUT ${SATINFLOW_SERVER_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DASSET_DIR=${CMAKE_SOURCE_DIR}/server/assets -DOUTPUT=${SATINFLOW_SERVER_ASSETS_CPP}
          -P ${CMAKE_SOURCE_DIR}/server/embed_assets.cmake
  DEPENDS ${SATINFLOW_SERVER_ASSETS} ${CMAKE_SOURCE_DIR}/server/embed_assets.cmake
  COMMENT "Embedding server/assets")
file(GLOB SATINFLOW_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/server/*.cpp)
add_library(satinflow_server STATIC ${SATINFLOW_SERVER_SOURCES} ${SATINFLOW_SERVER_ASSETS_CPP})
target_include_directories(satinflow_server
  PUBLIC ${CMAKE_SOURCE_DIR}/server
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(satinflow_server PUBLIC satinflow PkgConfig::HTTPLIB)

file(GLOB SATINFLOW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cli/*.cpp)
add_executable(satinflow_cli ${SATINFLOW_CLI_SOURCES})
set_target_properties(satinflow_cli PROPERTIES OUTPUT_NAME satinflow)
target_include_directories(satinflow_cli PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/server)
target_link_libraries(satinflow_cli PRIVATE satinflow CLI11::CLI11)

# `satinflow serve` starts this program, next to satinflow (cli/main.cpp): the
# HTTP library and what it loads stay out of every other command's start.
add_executable(satinflow_serve ${CMAKE_SOURCE_DIR}/cli/server_main/main.cpp ${CMAKE_SOURCE_DIR}/cli/serve.cpp)
set_target_properties(satinflow_serve PROPERTIES OUTPUT_NAME satinflow-serve)
target_include_directories(satinflow_serve PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/cli)
target_link_libraries(satinflow_serve PRIVATE satinflow satinflow_server CLI11::CLI11)
add_dependencies(satinflow_cli satinflow_serve)

if(SATINFLOW_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Freetype REQUIRED)
  file(GLOB SATINFLOW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(satinflow_tests ${SATINFLOW_TEST_SOURCES})
  target_include_directories(satinflow_tests PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  # (The tests call Cairo and FreeType themselves.)
  target_link_libraries(satinflow_tests PRIVATE satinflow satinflow_server GTest::gtest GTest::gtest_main Freetype::Freetype
                        PkgConfig::CAIRO)
  target_compile_definitions(satinflow_tests PRIVATE
    SATINFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SATINFLOW_CLI="$<TARGET_FILE:satinflow_cli>")
  include(GoogleTest)
  gtest_discover_tests(satinflow_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

if(SATINFLOW_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SATINFLOW_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

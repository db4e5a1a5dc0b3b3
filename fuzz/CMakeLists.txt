# libFuzzer harnesses, one per input surface (docs/fuzzing.md). Built only
# with SATINFLOW_FUZZ=ON: the library is then compiled with the sanitizers
# and libFuzzer's coverage instrumentation, and each harness links libFuzzer.

# A font for the lettering harness (Debian's fonts-liberation).
set(SATINFLOW_FUZZ_FONT /usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf
    CACHE FILEPATH "TrueType font the fuzz_text harness renders with and damages")

# What the harnesses share: the checks of a design from the pipeline on, with
# the test suite's machine-file readers to read every file back.
add_library(satinflow_fuzz_support STATIC fuzz_support.cpp ${CMAKE_SOURCE_DIR}/tests/machine_decoders.cpp)
target_include_directories(satinflow_fuzz_support
  PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satinflow_fuzz_support PUBLIC satinflow)

foreach(harness fuzz_image fuzz_svg fuzz_design_json fuzz_text fuzz_server)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE satinflow_fuzz_support)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_server PRIVATE satinflow_server)
target_compile_definitions(fuzz_text PRIVATE SATINFLOW_FUZZ_FONT="${SATINFLOW_FUZZ_FONT}")
target_compile_definitions(fuzz_server PRIVATE SATINFLOW_FUZZ_FONT="${SATINFLOW_FUZZ_FONT}")

# Every harness, for `cmake --build DIR --target fuzz`.
add_custom_target(fuzz DEPENDS fuzz_image fuzz_svg fuzz_design_json fuzz_text fuzz_server)

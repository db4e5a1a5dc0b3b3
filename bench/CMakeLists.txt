# Benchmarks (added by the top-level CMakeLists.txt when Google Benchmark is found).
#   satinflow_bench        Google Benchmark, one benchmark per skeleton stage and input
#   satinflow_stage_times  JSON lines of stage medians and peak memory per input image
#   satinflow_design_times the design step next to the skeleton, and digitize against the thesis
#   satinflow_bench_design Google Benchmark, growth of the intersection work with the boundary curves

add_executable(satinflow_bench bench_stages.cpp)
target_include_directories(satinflow_bench PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satinflow_bench PRIVATE satinflow benchmark::benchmark)
target_compile_definitions(satinflow_bench PRIVATE SATINFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(satinflow_stage_times stage_times.cpp)
target_include_directories(satinflow_stage_times PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satinflow_stage_times PRIVATE satinflow PNG::PNG)
target_compile_definitions(satinflow_stage_times PRIVATE SATINFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(satinflow_design_times design_times.cpp)
target_include_directories(satinflow_design_times PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satinflow_design_times PRIVATE satinflow PNG::PNG)
target_compile_definitions(satinflow_design_times PRIVATE SATINFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(satinflow_bench_design bench_design.cpp)
target_include_directories(satinflow_bench_design PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satinflow_bench_design PRIVATE satinflow benchmark::benchmark)

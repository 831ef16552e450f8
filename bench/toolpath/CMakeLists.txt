# bench_toolpath: toolpath + G-code generation per layer for the example
# solids' layers (exact analytic sections, shared with the G-code tests).
add_executable(bench_toolpath toolpath_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/core/gcode/support/analytic_solids.cpp)
target_include_directories(bench_toolpath PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_toolpath PRIVATE lamina_core_gcode benchmark::benchmark)
target_compile_definitions(bench_toolpath PRIVATE LAMINA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lamina_apply_warnings(bench_toolpath)

# bench_slice: the slicer's speed on the example models (patch index build,
# median time per layer at τ = 0.02 and 0.01, a planar layer, peak memory).
add_executable(bench_slice bench_slice.cpp)
target_include_directories(bench_slice PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_slice PRIVATE lamina_core_slice lamina_core_model benchmark::benchmark)
lamina_apply_warnings(bench_slice)

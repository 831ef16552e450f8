# bench/compare: the comparison of the point-based slicer with a tessellation
# baseline (issue 8). lamina_compare: the baseline's triangle slicer and the
# scoring against the analytic oracle (whose sources, from
# tests/core/slice/support, are compiled in, not copied). bench_compare: the
# runner that writes docs/comparison.md and docs/comparison/*.svg.
set(LAMINA_COMPARE_ORACLE
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/exact_sections.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/section_metrics.cpp)
file(GLOB compare_lib_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp")
add_library(lamina_compare STATIC ${compare_lib_sources} ${LAMINA_COMPARE_ORACLE})
target_include_directories(lamina_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lamina_compare PUBLIC lamina_core_slice lamina_core_mesh lamina_core_model
                      PkgConfig::POLYCLIPPING)
lamina_apply_warnings(lamina_compare)

file(GLOB compare_runner_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/runner/*.cpp")
add_executable(bench_compare ${compare_runner_sources})
target_include_directories(bench_compare PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_compare PRIVATE lamina_compare)
lamina_apply_warnings(bench_compare)

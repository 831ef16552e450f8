# The comparison's tests (issue 8): the tessellation baseline's triangle
# slicer on tessellated solids, and the fast comparison run. They need only
# core targets, so they live under tests/core and compile the sources of
# bench/compare/lib and of the analytic oracle (tests/core/slice/support)
# directly: they build even where bench/ is not built (no Google Benchmark,
# LAMINA_CORE_ONLY).
file(GLOB compare_lib_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/bench/compare/lib/*.cpp")
lamina_add_test_suite(test_core_compare LABEL core
  DEPS lamina_core_slice lamina_core_mesh lamina_core_model lamina_core_nurbs PkgConfig::POLYCLIPPING)
target_sources(test_core_compare PRIVATE ${compare_lib_sources}
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/case_text.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/exact_sections.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/section_metrics.cpp)

# The pure importers (STL reader and mesh repair, trimmed volumes) and, in
# stl_slicing_test, STL meshes of the exact solids sliced against the analytic
# oracle of tests/core/slice/support (compiled in here, not copied).
lamina_add_test_suite(test_core_import LABEL core
  DEPS lamina_core_import lamina_core_mesh lamina_core_model lamina_core_slice lamina_core_nurbs)
target_sources(test_core_import PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/case_text.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/exact_sections.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/section_metrics.cpp)

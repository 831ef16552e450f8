# bench/compare: the comparison of the point-based slicer with a tessellation
# baseline (issue 8). lamina_compare: the baseline's triangle slicer, the
# G-code wall reader and the scoring against the analytic oracle (whose
# sources, from tests/core/slice/support, are compiled in, not copied).
# lamina_compare_cad (only with OpenCASCADE): the shared STEP models, with
# OpenCASCADE's section as the exact answer and its mesher as the baseline.
# bench_compare: the runner that writes docs/comparison.md and
# docs/comparison/*.svg.
set(LAMINA_COMPARE_ORACLE
  ${PROJECT_SOURCE_DIR}/tests/core/slice/support/case_text.cpp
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
target_link_libraries(bench_compare PRIVATE lamina_compare Threads::Threads)
lamina_apply_warnings(bench_compare)

if(TARGET lamina_cad_import)
  find_package(OpenCASCADE REQUIRED)
  file(GLOB compare_cad_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cad/*.cpp")
  # OpenCASCADE's reading and sections, shared with tests/daemon/cad_import.
  add_library(lamina_compare_cad STATIC ${compare_cad_sources}
    ${PROJECT_SOURCE_DIR}/tests/daemon/cad_import/support/occt_reference.cpp)
  target_include_directories(lamina_compare_cad PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(lamina_compare_cad SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(lamina_compare_cad PUBLIC lamina_compare lamina_cad_import
    PRIVATE TKSTEP TKIGES TKXSBase TKBO TKMesh TKShHealing TKTopAlgo TKGeomAlgo TKBRep TKGeomBase TKG3d TKG2d
    TKMath TKernel)
  lamina_apply_warnings(lamina_compare_cad)
  target_link_libraries(bench_compare PRIVATE lamina_compare_cad)
  target_compile_definitions(bench_compare PRIVATE LAMINA_COMPARE_WITH_CAD=1)
endif()

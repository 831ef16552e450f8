# bench_import: STEP/IGES import time and slicing time per layer for every
# shared model in ../shared/models at τ = 0.02 (issue 7). Needs the
# OpenCASCADE importer; without it there is nothing to measure.
if(NOT TARGET lamina_cad_import)
  return()
endif()
add_executable(bench_import bench_import.cpp)
target_include_directories(bench_import PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_import PRIVATE LAMINA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
target_link_libraries(bench_import PRIVATE lamina_cad_import lamina_core_slice benchmark::benchmark)
lamina_apply_warnings(bench_import)

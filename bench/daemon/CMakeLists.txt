# bench/daemon: the time from a job.start request to the first G-code line on
# the wire, for each example model, through a real laminad process and the
# mock printer (in this process, on a pty; its log callback timestamps each
# command as it arrives). Also the time to the first sliced layer.
add_executable(bench_daemon first_line_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/daemon/control/support/socket_client.cpp)
target_include_directories(bench_daemon PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_daemon PRIVATE lamina_drivers_mock lamina_core_model nlohmann_json::nlohmann_json
                      benchmark::benchmark)
target_compile_definitions(bench_daemon PRIVATE LAMINA_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_daemon laminad)
lamina_apply_warnings(bench_daemon)

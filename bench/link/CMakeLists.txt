# bench/link: lines per second through the pty (ping-pong and window) with the
# mock emulating 115200 / 250000 baud and 16 ms USB latency, and planner
# starvation over a stream of short segments (--stream_seconds=S).
add_executable(bench_link link_bench.cpp)
target_include_directories(bench_link PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_link PRIVATE lamina_drivers_link lamina_drivers_transport lamina_drivers_mock
                      benchmark::benchmark)
lamina_apply_warnings(bench_link)

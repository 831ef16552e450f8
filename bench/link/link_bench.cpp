// Printer-link benchmarks through the real pty and the mock printer.
//   BM_LinkThroughput/<window>/<baud>/<latency ms>: streams 40-byte framed
//     lines (window 1 = ping-pong) and reports lines/s and the share of what
//     the emulated baud rate allows (10 bits per byte).
//   BM_PlannerStarvation/<window>/<baud>/<latency ms>: streams short segments
//     (0.5 mm at 50 mm/s = 10 ms of motion each) in real time for
//     --stream_seconds (default 10; 60 for the figure) and reports the
//     mock's planner underruns (the planner ran dry while moves were due).
// The link runs on its own io_context thread; the mock on MockPrinterThread.
// The mock keeps its M155 autoreports 2 s apart in real time whatever its
// speed factor (at --speed 1000 they used to come every 2 ms and, at 115200
// baud, filled the wire so that the 115200 cases never finished).
// LAMINA_LINK_DEBUG=1 logs every line each way on stderr.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <asio/executor_work_guard.hpp>
#include <asio/io_context.hpp>
#include <asio/post.hpp>

#include "drivers/link/framing.hpp"
#include "drivers/link/printer_link.hpp"
#include "drivers/mock/mock_printer.hpp"
#include "drivers/transport/serial_port.hpp"

namespace {

double g_stream_seconds = 10;

struct StreamResult {
    double seconds = 0;
    long long lines = 0;
    lamina::MockStats stats;
    std::string error;
};

// Connects a PrinterLink to a fresh mock and streams `lines`; times the stream only.
StreamResult stream_through_mock(const lamina::MockOptions& mock_options, int window,
                                 const std::vector<std::string>& lines) {
    using namespace lamina;
    MockPrinterThread mock(mock_options);
    mock.start();
    asio::io_context io;
    auto work = asio::make_work_guard(io);
    link::LinkOptions options;
    options.engine.flow.max_lines = window;
    options.engine.ping_pong = window == 1;
    link::LinkCallbacks callbacks;
    if (std::getenv("LAMINA_LINK_DEBUG")) {  // the link's log on stderr, to see why a case stalls
        const auto t0 = std::chrono::steady_clock::now();
        callbacks.log = [t0](const std::string& message) {
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            std::fprintf(stderr, "link %8.1f ms: %s\n", ms, message.c_str());
        };
        callbacks.reply_line = [t0](const std::string& line) {
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            std::fprintf(stderr, "link %8.1f ms: < %s\n", ms, line.c_str());
        };
        callbacks.line_sent = [t0](long long n, bool replay) {
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            std::fprintf(stderr, "link %8.1f ms: > N%lld%s\n", ms, n, replay ? " (replay)" : "");
        };
    }
    auto printer = std::make_unique<link::PrinterLink>(io, options, callbacks);
    std::thread thread([&] { io.run(); });
    link::VectorLineSource source(lines);
    std::promise<StreamResult> done;
    asio::post(io, [&] {
        printer->connect(open_serial_port(io, SerialOptions{mock.pty_path(), mock_options.baud, DtrPolicy::keep}),
                         [&](const std::string& error) {
                             if (!error.empty()) return done.set_value({0, 0, {}, error});
                             const auto start = std::chrono::steady_clock::now();
                             printer->stream(source, [&, start](const std::optional<link::StreamFailure>& f) {
                                 StreamResult r;
                                 r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                                 r.lines = static_cast<long long>(lines.size());
                                 if (f) r.error = f->reason;
                                 done.set_value(r);
                             });
                         });
    });
    StreamResult result = done.get_future().get();
    result.stats = mock.stats();
    asio::post(io, [&] { printer.reset(); });
    work.reset();
    thread.join();
    mock.stop();
    return result;
}

// A body that frames to exactly 40 bytes with a 4-digit line number ("N1234 …*cs").
std::vector<std::string> forty_byte_lines(int count) {
    std::vector<std::string> lines;
    for (int i = 0; i < count; ++i) {
        char body[64];
        std::snprintf(body, sizeof body, "G1 X%07.3f Y%07.3f F60000", (i % 97) * 1.001, (i % 89) * 1.003);
        std::string text = body;
        const std::size_t framed = lamina::link::encode_line(1234, text).size();
        if (framed < 40) text.append(40 - framed, '0');
        lines.push_back(text.substr(0, text.size() - (framed > 40 ? framed - 40 : 0)));
    }
    return lines;
}

void BM_LinkThroughput(benchmark::State& state) {
    const int window = static_cast<int>(state.range(0));
    lamina::MockOptions mock;
    mock.baud = static_cast<unsigned>(state.range(1));
    mock.added_latency_ms = static_cast<double>(state.range(2));
    mock.speed_factor = 1000;  // motion is not the limit here
    const auto lines = forty_byte_lines(600);
    for (auto _ : state) {
        const StreamResult r = stream_through_mock(mock, window, lines);
        if (!r.error.empty()) {
            state.SkipWithError(r.error.c_str());
            return;
        }
        state.SetIterationTime(r.seconds);
        const double lines_per_s = static_cast<double>(r.lines) / r.seconds;
        const double wire_max = static_cast<double>(mock.baud) / 10.0 / 41.0;  // 40 bytes + LF
        state.counters["lines_per_s"] = lines_per_s;
        state.counters["pct_of_wire"] = 100.0 * lines_per_s / wire_max;
    }
}

void BM_PlannerStarvation(benchmark::State& state) {
    const int window = static_cast<int>(state.range(0));
    lamina::MockOptions mock;
    mock.baud = static_cast<unsigned>(state.range(1));
    mock.added_latency_ms = static_cast<double>(state.range(2));
    std::vector<std::string> lines = {"G28", "G1 F3000"};
    const int segments = static_cast<int>(g_stream_seconds * 100);  // 10 ms each
    for (int i = 0; i < segments; ++i) {
        const double x = 10 + (i % 2 == 0 ? 0.5 * (i % 200) : 0.5 * (i % 200) + 0.5);
        char body[64];
        std::snprintf(body, sizeof body, "G1 X%.2f Y%.3f E%.5f", x, 10.0 + 0.001 * (i % 1000), 0.02 * i);
        lines.push_back(body);
    }
    for (auto _ : state) {
        const StreamResult r = stream_through_mock(mock, window, lines);
        if (!r.error.empty()) {
            state.SkipWithError(r.error.c_str());
            return;
        }
        state.SetIterationTime(r.seconds);
        state.counters["underruns"] = static_cast<double>(r.stats.planner_underruns);
        state.counters["stream_s"] = r.seconds;
        state.counters["rx_overflow_bytes"] = static_cast<double>(r.stats.rx_overflow_bytes);
    }
}

void link_args(benchmark::internal::Benchmark* b) {
    for (int window : {1, 3})
        for (int baud : {115200, 250000})
            for (int latency : {0, 16}) b->Args({window, baud, latency});
    b->ArgNames({"window", "baud", "latency_ms"})->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_LinkThroughput)->Apply(link_args);
BENCHMARK(BM_PlannerStarvation)->Apply(link_args);

}  // namespace

int main(int argc, char** argv) {
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--stream_seconds=", 17) == 0) {
            g_stream_seconds = std::atof(argv[i] + 17);
        } else {
            args.push_back(argv[i]);
        }
    }
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

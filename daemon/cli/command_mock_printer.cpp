// `lamina mock-printer`: runs the Marlin mock printer (drivers/mock) on a new
// pty until SIGINT/SIGTERM. The first line of standard output is the pty
// path a host opens (flushed at once, so scripts can read it); the execution
// log goes to --log FILE as JSON lines while it runs. Everything runs on the
// main thread's io_context.
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>

#include <asio/io_context.hpp>
#include <asio/signal_set.hpp>
#include <asio/steady_timer.hpp>

#include "daemon/cli/command.hpp"
#include "daemon/common/arguments.hpp"
#include "drivers/mock/fault_spec.hpp"
#include "drivers/mock/mock_printer.hpp"

namespace lamina::cli {
namespace {

constexpr const char* usage =
    "mock-printer [--baud N] [--faults SPEC] [--log FILE] [--speed FACTOR] [--advanced-ok] "
    "[--rx-buffer BYTES] "
    "[--latency MS]";

void print_help() {
    std::cout
        << "usage: lamina " << usage << "\n\n"
        << "Runs a Marlin 2.1 emulator on a new pseudo-terminal and prints its path (open it like\n"
           "/dev/ttyACM0) as the first line of output; serves until SIGINT or SIGTERM.\n\n"
           "  --baud N          emulated wire rate, 10 bits per byte (default 115200)\n"
           "  --faults SPEC     comma-separated fault plan, e.g. "
           "seed=7,rx_flip=0.02,reset_at=5000\n"
           "  --log FILE        execution log as JSON lines: {\"n\": 17, \"cmd\": \"G1 X10\", "
           "\"t\": 1.234}\n"
           "                    per executed command (n null when unnumbered), {\"fault\": "
           "\"rx_flip\",\n"
           "                    \"at\": 17} per injected fault; t is simulated seconds\n"
           "  --speed FACTOR    run motion, dwell, heating and keepalive timing FACTOR times "
           "faster\n"
           "  --advanced-ok     answer `ok N<line> P<planner free> B<buffer free>` (ADVANCED_OK)\n"
           "  --rx-buffer BYTES receive buffer size (default 128; bytes beyond it are dropped)\n"
           "  --latency MS      extra one-way delay in each direction (USB latency)\n\n"
           "Fault keys (P a probability 0..1, N a line number, K a count):\n"
        << fault_spec_help()
        << "Also logged as faults: rx_overflow (the host overran the receive buffer).\n";
}

MockOptions options_from(const Arguments& arguments) {
    MockOptions options;
    const long long baud = arguments.integer_or("--baud", 115200);
    if (baud <= 0 || baud > 20000000) throw UsageError("--baud: must be between 1 and 20000000");
    options.baud = static_cast<unsigned>(baud);
    options.speed_factor = arguments.number_or("--speed", 1.0);
    if (!(options.speed_factor > 0)) throw UsageError("--speed: must be a positive factor");
    const long long rx = arguments.integer_or("--rx-buffer", 128);
    if (rx < 2 || rx > 1 << 20)
        throw UsageError("--rx-buffer: must be between 2 and 1048576 bytes");
    options.rx_buffer_bytes = static_cast<std::size_t>(rx);
    options.added_latency_ms = arguments.number_or("--latency", 0.0);
    if (options.added_latency_ms < 0) throw UsageError("--latency: must not be negative");
    options.advanced_ok = arguments.has("--advanced-ok");
    options.faults = arguments.get_or("--faults", "");
    try {
        parse_fault_spec(options.faults);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--faults: ") + e.what());
    }
    return options;
}

int run(const std::vector<std::string>& args) {
    Arguments arguments;
    arguments.value("--baud")
        .value("--faults")
        .value("--log")
        .value("--speed")
        .value("--rx-buffer");
    arguments.value("--latency").flag("--advanced-ok").flag("--help");
    arguments.parse(args);
    if (arguments.has("--help")) {
        print_help();
        return 0;
    }
    if (!arguments.positional().empty())
        throw UsageError("unexpected argument '" + arguments.positional()[0] + "'");
    const MockOptions options = options_from(arguments);

    std::ofstream log_file;
    if (auto path = arguments.get("--log")) {
        log_file.open(*path, std::ios::out | std::ios::trunc);
        if (!log_file) throw std::runtime_error("cannot write the log to " + *path);
    }
    asio::io_context io;
    asio::signal_set signals(io, SIGINT, SIGTERM);
    asio::steady_timer vanished(io);
    MockPrinter printer(io, options);
    printer.on_log([&](const MockLogEntry& entry) {
        if (log_file.is_open()) log_file << to_json_line(entry) << '\n' << std::flush;
        if (entry.fault == "vanish") {  // the device is gone: nothing left to serve
            vanished.expires_after(std::chrono::milliseconds(100));
            vanished.async_wait([&](const asio::error_code&) { signals.cancel(); });
        }
    });
    std::cout << printer.pty_path() << std::endl;

    signals.async_wait([&](const asio::error_code& ec, int) {
        if (!ec) printer.stop();
    });
    io.run();  // returns once stopped by a signal or after the vanish fault closed the pty
    std::cerr << "lamina mock-printer: stopped\n";
    return 0;
}

const RegisterCommand registration{
    {"mock-printer", usage, "run a Marlin mock printer on a pty (with faults)", &run}};

}  // namespace
}  // namespace lamina::cli

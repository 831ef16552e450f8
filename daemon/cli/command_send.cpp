// `lamina send FILE.gcode --port PATH [--baud N] [--window W] [--ping-pong]
// [--dtr keep|assert|pulse]`: streams a G-code file to a printer through the
// printer link — the simplest real use of drivers/link, runnable without the
// daemon. Comments and blank lines are stripped; every line is validated
// before the port is opened (a bad line is exit 2 naming file and line). A
// progress line on stderr shows lines acknowledged/total, resends and the
// rate. Exit 0 when the printer acknowledged every line, 1 with the reason
// (and the last acknowledged line) on failure. Main thread runs the
// io_context; SIGINT/SIGTERM send an emergency stop.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <asio/io_context.hpp>
#include <asio/post.hpp>
#include <asio/signal_set.hpp>
#include <asio/steady_timer.hpp>

#include "daemon/cli/command.hpp"
#include "daemon/common/arguments.hpp"
#include "daemon/common/file_io.hpp"
#include "drivers/link/framing.hpp"
#include "drivers/link/printer_link.hpp"
#include "drivers/transport/serial_port.hpp"

namespace lamina::cli {
namespace {

constexpr const char* usage =
    "send FILE.gcode --port PATH [--baud N] [--window W] [--ping-pong] [--dtr keep|assert|pulse]";

std::vector<std::string> read_gcode_lines(const std::string& path) {
    std::vector<std::string> lines;
    std::istringstream in(read_file(path));
    std::string raw;
    long long number = 0;
    while (std::getline(in, raw)) {
        ++number;
        if (auto line = link::prepare_gcode_line(raw, path + " line " + std::to_string(number))) {
            lines.push_back(std::move(*line));
        }
    }
    return lines;
}

struct Progress {
    std::size_t total = 0;
    long long acknowledged = 0;
    long long resends = 0;
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

    void print(bool final_line) const {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const double rate = seconds > 0 ? static_cast<double>(acknowledged) / seconds : 0.0;
        std::fprintf(stderr, "\r%lld/%zu lines acknowledged, %lld resends, %.0f lines/s   %s",
                     acknowledged, total, resends, rate, final_line ? "\n" : "");
        std::fflush(stderr);
    }
};

int run(const std::vector<std::string>& args) {
    Arguments arguments;
    arguments.value("--port").value("--baud").value("--window").value("--dtr").flag("--ping-pong").flag("--help");
    arguments.parse(args);
    if (arguments.has("--help")) {
        std::cout << "usage: lamina " << usage
                  << "\n\nStreams FILE.gcode to the printer on --port (a serial device or a pty).\n"
                     "  --baud N        line rate (default 115200; 250000 works)\n"
                     "  --window W      lines in flight (default 3 = Marlin BUFSIZE - 1)\n"
                     "  --ping-pong     one line in flight at a time\n"
                     "  --dtr POLICY    keep (default), assert, or pulse (reset the board)\n";
        return 0;
    }
    if (arguments.positional().size() != 1) throw UsageError("expected one G-code file");
    const auto port = arguments.get("--port");
    if (!port) throw UsageError("--port PATH is required");
    const long long baud = arguments.integer_or("--baud", 115200);
    const long long window = arguments.integer_or("--window", 3);
    if (baud <= 0) throw UsageError("--baud must be positive");
    if (window < 1 || window > 64) throw UsageError("--window must be between 1 and 64");

    const std::string& path = arguments.positional()[0];
    const std::vector<std::string> lines = read_gcode_lines(path);

    asio::io_context io;
    SerialOptions serial{*port, static_cast<unsigned>(baud),
                         arguments.has("--dtr") ? parse_dtr_policy(*arguments.get("--dtr")) : DtrPolicy::keep};
    std::unique_ptr<Transport> transport = open_serial_port(io, serial);

    link::LinkOptions options;
    options.engine.flow.max_lines = static_cast<int>(window);
    options.engine.ping_pong = arguments.has("--ping-pong");
    Progress progress;
    progress.total = lines.size();
    link::LinkCallbacks callbacks;
    callbacks.acknowledged = [&](long long count, long long) { progress.acknowledged = count; };
    callbacks.resend = [&](long long) { ++progress.resends; };
    callbacks.log = [](const std::string& message) { std::fprintf(stderr, "\nlink: %s\n", message.c_str()); };
    link::PrinterLink printer(io, options, callbacks);
    link::VectorLineSource source(lines);

    int status = 1;
    asio::steady_timer ticker(io);
    std::function<void()> tick = [&] {
        progress.print(false);
        ticker.expires_after(std::chrono::milliseconds(250));
        ticker.async_wait([&](const std::error_code& ec) {
            if (!ec) tick();
        });
    };
    asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const std::error_code& ec, int) {
        if (ec) return;
        std::fprintf(stderr, "\ninterrupted: emergency stop\n");
        printer.emergency_stop();
        asio::post(io, [&] { io.stop(); });
    });
    auto finish = [&](int code) {
        status = code;
        ticker.cancel();
        signals.cancel();
        printer.disconnect();
    };
    printer.connect(std::move(transport), [&](const std::string& error) {
        if (!error.empty()) {
            std::cerr << "lamina send: " << *port << ": " << error << "\n";
            return finish(1);
        }
        std::fprintf(stderr, "connected: %s\n", printer.capabilities().firmware_name().c_str());
        progress.started = std::chrono::steady_clock::now();
        tick();
        printer.stream(source, [&](const std::optional<link::StreamFailure>& failure) {
            progress.print(true);
            if (failure) {
                std::cerr << "lamina send: " << failure->reason << " (last acknowledged: line "
                          << failure->job_lines_acknowledged << " of " << lines.size() << ", N"
                          << failure->last_acknowledged_n << ")\n";
                return finish(1);
            }
            finish(0);
        });
    });
    io.run();
    return status;
}

const RegisterCommand registration{{"send", usage, "stream a G-code file to a printer with progress", &run}};

}  // namespace
}  // namespace lamina::cli

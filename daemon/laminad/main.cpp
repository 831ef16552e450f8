// laminad: the composition root. Reads the configuration (--config, or
// /etc/lamina/lamina.json, or the source tree's config/lamina.json), applies
// the --socket/--port overrides, builds the Daemon on one io_context, tells
// systemd READY=1 and pings its watchdog, and on SIGTERM/SIGINT cancels a
// running job safely before leaving. Runs in the foreground; logs to stderr.
#include <csignal>
#include <iostream>

#include <asio.hpp>

#include "daemon/common/arguments.hpp"
#include "daemon/common/log.hpp"
#include "daemon/common/sd_notify.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/laminad/daemon.hpp"

namespace {

constexpr const char* usage =
    "usage: laminad [--config FILE] [--socket PATH] [--port PATH|auto|mock] [--mock-log FILE] [--log-level L]\n";

lamina::DaemonOptions read_options(const std::vector<std::string>& args) {
    lamina::Arguments a;
    a.value("--config").value("--socket").value("--port").value("--mock-log").value("--log-level").flag("--help");
    a.parse(args);
    if (a.has("--help")) {
        std::cout << usage;
        std::exit(0);
    }
    if (!a.positional().empty()) throw lamina::UsageError("unexpected argument '" + a.positional().front() + "'");
    lamina::DaemonOptions options;
    options.config_path = a.get_or("--config", lamina::default_config_path());
    options.config = options.config_path.empty() ? lamina::parse_daemon_config("{}", "built-in defaults", "")
                                                 : lamina::load_daemon_config(options.config_path);
    // Single keys from the command line, checked like the file's.
    nlohmann::json overrides = nlohmann::json::object();
    if (auto socket = a.get("--socket")) options.config.socket = *socket;
    if (auto port = a.get("--port")) overrides["printer"]["port"] = *port;
    if (auto level = a.get("--log-level")) overrides["log_level"] = *level;
    if (!overrides.empty()) {
        lamina::DaemonConfig checked = lamina::parse_daemon_config(overrides.dump(), "command line", "");
        if (overrides.contains("printer")) options.config.printer.port = checked.printer.port;
        if (overrides.contains("log_level")) options.config.log_level = checked.log_level;
    }
    options.mock_log_path = a.get_or("--mock-log", "");
    return options;
}

void keep_watchdog_fed(asio::steady_timer& timer, std::chrono::microseconds interval) {
    timer.expires_after(interval);
    timer.async_wait([&timer, interval](std::error_code ec) {
        if (ec) return;
        lamina::sd_notify_state("WATCHDOG=1");
        keep_watchdog_fed(timer, interval);
    });
}

}  // namespace

int main(int argc, char** argv) {
    using namespace lamina;
    DaemonOptions options;
    try {
        options = read_options(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const UsageError& e) {
        std::cerr << "laminad: " << e.what() << "\n" << usage;
        return 2;
    } catch (const ConfigError& e) {
        std::cerr << "laminad: configuration error: " << e.what() << "\n";
        return 2;
    }
    set_log_level(*parse_log_level(options.config.log_level));
    std::signal(SIGPIPE, SIG_IGN);

    std::vector<int> activated = activated_socket_fds();
    if (!activated.empty()) options.activated_fd = activated.front();

    asio::io_context io;
    std::unique_ptr<Daemon> daemon;
    try {
        daemon = std::make_unique<Daemon>(io, options);
        daemon->start();
    } catch (const std::exception& e) {
        log_error("laminad", e.what());
        sd_notify_state(std::string("STATUS=failed to start: ") + e.what());
        return 1;
    }
    log_info("laminad", "ready (config " + (options.config_path.empty() ? std::string("built-in") : options.config_path) +
                            ", socket " + options.config.socket + ", printer " + options.config.printer.port + ")");
    sd_notify_state("READY=1\nSTATUS=" + daemon->status_line());

    asio::steady_timer watchdog(io);
    if (auto interval = watchdog_ping_interval()) keep_watchdog_fed(watchdog, *interval);

    asio::signal_set signals(io, SIGTERM, SIGINT);
    bool stopping = false;
    std::function<void()> wait_for_signal = [&] {
        signals.async_wait([&](std::error_code ec, int signal) {
            if (ec) return;
            if (stopping) {
                log_warning("laminad", "second signal: stopping now");
                io.stop();
                return;
            }
            stopping = true;
            log_info("laminad", std::string("received ") + (signal == SIGTERM ? "SIGTERM" : "SIGINT") + ", stopping");
            sd_notify_state("STOPPING=1\nSTATUS=stopping");
            daemon->shutdown([&] {
                watchdog.cancel();
                signals.cancel();
                io.stop();
            });
            wait_for_signal();
        });
    };
    wait_for_signal();
    io.run();
    daemon.reset();
    log_info("laminad", "stopped");
    return 0;
}

// The printer as the daemon sees it: which port (a path, `auto` through USB
// discovery, or `mock`: the built-in mock printer on a pty, in-process), the
// PrinterLink over it, the job stream through a LinkChannel, one-off G-code
// (printer.gcode), emergency stop, and what printer.info reports (link state,
// firmware, temperatures). Link events go out through Events. Event-loop
// thread only.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <asio/io_context.hpp>
#include <nlohmann/json.hpp>

#include "daemon/config/daemon_config.hpp"
#include "daemon/laminad/link_channel.hpp"
#include "drivers/link/printer_link.hpp"
#include "drivers/mock/mock_printer.hpp"

namespace lamina {

class PrinterService {
public:
    struct Events {
        std::function<void()> line_acknowledged;           // a job line
        std::function<void()> room;                        // the link can take a line
        std::function<void(const std::string&)> job_failed;  // the job stream failed (reason)
        std::function<void(nlohmann::json)> link_changed;      // notify.link
        std::function<void(nlohmann::json)> temperatures;      // notify.temperature
        std::function<void(long long n)> resend;
    };
    using Done = std::function<void(const std::string& error)>;  // "" on success
    using GcodeDone = std::function<void(const std::string& error, std::vector<std::string> replies)>;

    PrinterService(asio::io_context& io, PrinterConfig config, Events events);
    ~PrinterService();

    // Opens `port` (or the configured one) and handshakes; `done` when ready or failed.
    void connect(std::optional<std::string> port, std::optional<unsigned> baud, Done done);
    void disconnect();
    bool is_ready() const;
    bool is_connecting() const { return connecting_; }

    // Begins a job stream: the channel then takes the job's lines.
    // Returns an error text when the link cannot stream now.
    std::string begin_job_stream();
    // The job has ended: drain and close the stream.
    void end_job_stream();
    PrinterChannel& channel() { return channel_; }

    void run_gcode(std::vector<std::string> lines, GcodeDone done);
    void emergency_stop();

    nlohmann::json info() const;
    const std::string& port() const { return port_; }
    long long resends() const { return resends_; }
    // The in-process mock printer's execution log (empty without one).
    void write_mock_log(const std::string& path) const;

private:
    std::string resolve_port(const std::string& wanted, std::string& error);
    // How the link (re)opens the port: the current path, or — once that is
    // gone — the port now carrying the same USB board (VID:PID and serial).
    link::TransportOpener opener_for(const std::string& path);
    link::LinkCallbacks link_callbacks();

    asio::io_context& io_;
    PrinterConfig config_;
    Events events_;
    std::unique_ptr<MockPrinter> mock_;
    std::unique_ptr<link::PrinterLink> link_;
    LinkChannel channel_;
    std::string port_;
    unsigned baud_ = 115200;
    bool connecting_ = false;
    bool streaming_ = false;
    long long resends_ = 0;
    nlohmann::json temperatures_ = nlohmann::json::object();
    std::string last_error_;
};

}  // namespace lamina

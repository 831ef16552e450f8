// See printer_service.hpp.
#include "daemon/laminad/printer_service.hpp"

#include <filesystem>
#include <fstream>

#include <asio/post.hpp>

#include "daemon/common/log.hpp"
#include "drivers/link/stream_state.hpp"
#include "drivers/transport/serial_port.hpp"
#include "drivers/usb/port_discovery.hpp"
#include "drivers/usb/port_lookup.hpp"

namespace lamina {

using nlohmann::json;

PrinterService::PrinterService(asio::io_context& io, PrinterConfig config, Events events)
    : io_(io),
      config_(std::move(config)),
      events_(std::move(events)),
      channel_(io, LinkChannel::Listener{[this] {
                                             if (events_.line_acknowledged) events_.line_acknowledged();
                                         },
                                         [this] {
                                             if (events_.room) events_.room();
                                         }}),
      baud_(config_.baud) {}

PrinterService::~PrinterService() {
    channel_.close();
    link_.reset();
    if (mock_) mock_->stop();
}

link::LinkCallbacks PrinterService::link_callbacks() {
    link::LinkCallbacks c;
    c.connection_changed = [this](link::ConnectionState state) {
        log_info("printer", std::string("link ") + link::to_string(state));
        if (events_.link_changed) events_.link_changed(info());
    };
    c.acknowledged = [this](long long job_lines, long long) { channel_.on_link_acknowledged(job_lines); };
    c.resend = [this](long long n) {
        ++resends_;
        if (events_.resend) events_.resend(n);
    };
    c.temperatures = [this](const link::Temperatures& t) {
        json readings = json::object();
        for (const auto& r : t.readings)
            readings[r.sensor] = {{"actual", r.actual}, {"target", r.target ? json(*r.target) : json(nullptr)}};
        temperatures_ = readings;
        if (events_.temperatures) events_.temperatures(json{{"temperatures", readings}});
    };
    c.failed = [this](const link::StreamFailure& failure) {
        last_error_ = failure.reason;
        log_error("printer", "job stream failed: " + failure.reason);
        if (events_.job_failed) {
            std::string reason = failure.reason;
            asio::post(io_, [this, reason] { events_.job_failed(reason); });
        }
    };
    c.reconnect_scheduled = [](int attempt, std::chrono::milliseconds delay, const std::string& why) {
        const std::string text = "reconnect attempt " + std::to_string(attempt) + " in " +
                                 std::to_string(delay.count()) + " ms (" + why + ")";
        if (attempt == 1) log_warning("printer", text);
        else log_debug("printer", text);
    };
    c.reconnected = [this] {
        log_info("printer", "reconnected: " + link_->describe());
        if (events_.link_changed) events_.link_changed(info());
    };
    c.log = [](const std::string& message) { log_debug("link", message); };
    // With the debug log on, every line each way from the first one (the
    // handshake too, where an unfamiliar firmware shows itself) is logged as
    // "wire"; LinkChannel::open switches it on for a log level raised later.
    if (log_level() == LogLevel::debug) c.traffic = [](const std::string& line) { log_debug("wire", line); };
    return c;
}

std::string PrinterService::resolve_port(const std::string& wanted, std::string& error) {
    if (wanted == "mock") {
        if (!mock_) {
            MockOptions options;
            options.baud = baud_;
            options.speed_factor = config_.mock.speed_factor;
            options.faults = config_.mock.faults;
            mock_ = std::make_unique<MockPrinter>(io_, options);
            log_info("printer", "built-in mock printer on " + mock_->pty_path());
        }
        return mock_->pty_path();
    }
    if (wanted != "auto") return wanted;
    DiscoveryReport report = discover_ports();
    std::vector<std::string> candidates;
    for (const auto& p : report.ports)
        if (p.board != nullptr) candidates.push_back(p.port.path + " (" + p.board->name + ")");
    if (candidates.size() == 1) {
        std::string path = candidates.front().substr(0, candidates.front().find(' '));
        log_info("printer", "auto: using " + candidates.front());
        return path;
    }
    if (candidates.empty())
        error = "auto: no printer board found" +
                (report.fallback_reason.empty() ? std::string() : " (" + report.fallback_reason + ")") +
                "; give printer.port or `printer.connect` a port";
    else {
        error = "auto: several printer boards found, choose one:";
        for (const auto& c : candidates) error += " " + c;
    }
    return "";
}

void PrinterService::connect(std::optional<std::string> port, std::optional<unsigned> baud, Done done) {
    if (connecting_) return done("a connection is already being made");
    if (streaming_) return done("cannot connect: a job is streaming");
    if (baud) baud_ = *baud;
    std::string error;
    std::string path = resolve_port(port.value_or(config_.port), error);
    if (path.empty()) return done(error);
    // Opened here first, so a wrong port leaves the current link as it was.
    link::TransportOpener opener = opener_for(path);
    auto first = std::make_shared<std::unique_ptr<Transport>>();
    try {
        *first = opener();
    } catch (const std::exception& e) {
        return done(e.what());
    }
    port_ = path;
    if (link_) link_->disconnect();
    link::LinkOptions options;
    options.engine.flow.max_lines = config_.window;
    // The built-in mock lives in this process: once gone, it is not coming back.
    options.reconnect.enabled = config_.reconnect && !(mock_ && path == mock_->pty_path());
    link_ = std::make_unique<link::PrinterLink>(io_, options, link_callbacks());
    connecting_ = true;
    auto reopen = [first, opener]() -> std::unique_ptr<Transport> {
        if (*first) return std::move(*first);
        return opener();
    };
    link_->connect(reopen, [this, done](const std::string& failure) {
        connecting_ = false;
        if (failure.empty()) log_info("printer", "connected: " + link_->describe());
        else log_error("printer", "cannot connect to " + port_ + ": " + failure);
        done(failure);
    });
}

namespace {
std::string canonical_or_same(const std::string& path) {
    std::error_code ignored;
    std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ignored);
    return resolved.empty() ? path : resolved.string();
}

// The USB identity of the board on `path`, if it has a serial number.
std::optional<UsbIdentity> identity_of(const std::string& path) {
    try {
        const std::string wanted = canonical_or_same(path);
        for (const DiscoveredPort& port : discover_ports().ports)
            if (canonical_or_same(port.port.path) == wanted) return usb_identity(port);
    } catch (const std::exception& e) {
        log_debug("printer", std::string("no USB identity for ") + path + ": " + e.what());
    }
    return std::nullopt;
}
}  // namespace

link::TransportOpener PrinterService::opener_for(const std::string& path) {
    std::optional<UsbIdentity> identity = identity_of(path);
    auto current = std::make_shared<std::string>(path);
    return [this, identity, current]() -> std::unique_ptr<Transport> {
        try {
            return open_serial_port(io_, SerialOptions{*current, baud_, DtrPolicy::keep});
        } catch (const std::exception&) {
            if (!identity) throw;
            std::optional<std::string> moved = find_port_by_identity(discover_ports().ports, *identity);
            if (!moved || canonical_or_same(*moved) == canonical_or_same(*current)) throw;
            auto transport = open_serial_port(io_, SerialOptions{*moved, baud_, DtrPolicy::keep});
            log_info("printer", "the board moved from " + *current + " to " + *moved);
            *current = *moved;
            port_ = *moved;
            return transport;
        }
    };
}

void PrinterService::disconnect() {
    channel_.close();
    streaming_ = false;
    if (link_) link_->disconnect();
}

bool PrinterService::is_ready() const {
    return link_ && link_->connection_state() == link::ConnectionState::ready;
}

std::string PrinterService::begin_job_stream() {
    if (!is_ready()) return "the printer is not connected";
    if (streaming_ || link_->stream_state() != link::StreamState::idle) return "the printer link is busy";
    channel_.open(*link_);
    streaming_ = true;
    link_->stream(channel_, [this](const std::optional<link::StreamFailure>& failure) {
        streaming_ = false;
        channel_.close();
        if (failure) log_warning("printer", "job stream ended: " + failure->reason);
    });
    return "";
}

void PrinterService::end_job_stream() {
    if (streaming_) channel_.finish();
}

void PrinterService::run_gcode(std::vector<std::string> lines, GcodeDone done) {
    if (!is_ready()) return done("the printer is not connected", {});
    if (streaming_) return done("the printer is busy with a job", {});
    link_->send_script(std::move(lines), [done](const link::ScriptResult& result) {
        done(result.failure ? result.failure->reason : "", result.replies);
    });
}

void PrinterService::emergency_stop() {
    if (link_) link_->emergency_stop();
}

json PrinterService::info() const {
    std::string state = "disconnected";
    if (link_) {
        switch (link_->connection_state()) {
            case link::ConnectionState::closed: state = "disconnected"; break;
            case link::ConnectionState::opening:
            case link::ConnectionState::handshake: state = "connecting"; break;
            case link::ConnectionState::faulted: state = "error"; break;
            case link::ConnectionState::ready:
                state = link_->stream_state() == link::StreamState::paused ? "paused"
                        : streaming_                                      ? "printing"
                                                                          : "ready";
                break;
        }
    }
    json firmware = json::object(), capabilities = json::object();
    if (link_) {
        for (const auto& [k, v] : link_->capabilities().firmware) firmware[k] = v;
        for (const auto& [k, v] : link_->capabilities().capabilities) capabilities[k] = v;
    }
    return {{"state", state},
            {"port", port_.empty() ? config_.port : port_},
            {"configured_port", config_.port},
            {"baud", baud_},
            {"firmware_name", link_ ? link_->capabilities().firmware_name() : ""},
            {"firmware", firmware},
            {"capabilities", capabilities},
            {"temperatures", temperatures_},
            {"resends", resends_},
            {"last_error", last_error_},
            {"mock", mock_ != nullptr}};
}

void PrinterService::write_mock_log(const std::string& path) const {
    if (!mock_ || path.empty()) return;
    std::ofstream out(path, std::ios::trunc);
    mock_->write_log_jsonl(out);
}

}  // namespace lamina

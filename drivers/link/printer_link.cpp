// PrinterLink (see printer_link.hpp): wires a Transport, the LineReader and
// the DeliveryEngine together on the io_context thread, and runs the
// connection state machine (connect, handshake, reset, fault).
#include "drivers/link/printer_link.hpp"

#include <asio/dispatch.hpp>
#include <asio/post.hpp>

namespace lamina::link {

namespace {
TimePoint now() { return std::chrono::steady_clock::now(); }
}  // namespace

PrinterLink::PrinterLink(asio::io_context& io, LinkOptions options, LinkCallbacks callbacks)
    : io_(io), options_(std::move(options)), callbacks_(std::move(callbacks)),
      engine_(options_.engine, engine_events()),
      reader_([this](std::string_view line) { on_line(line); },
              [this](std::string_view prefix) {
                  log("reply longer than " + std::to_string(kMaxReplyLineBytes) +
                      " bytes skipped: " + std::string(prefix) + "…");
              }),
      tick_timer_(io), start_timer_(io), reconnect_timer_(io), backoff_(options_.reconnect) {}

PrinterLink::~PrinterLink() {
    *alive_ = false;
    tick_timer_.cancel();
    start_timer_.cancel();
    reconnect_timer_.cancel();
    if (transport_) transport_->close();
}

EngineEvents PrinterLink::engine_events() {
    EngineEvents e;
    e.write = [this](std::string bytes) {
        if (callbacks_.traffic) trace_written(bytes);
        if (transport_ && transport_->is_open()) transport_->write(std::move(bytes));
    };
    e.write_urgent = [this](std::string bytes) {
        if (callbacks_.traffic) trace_written(bytes);
        if (transport_ && transport_->is_open()) transport_->write_urgent(std::move(bytes));
    };
    e.line_sent = [this](long long n, bool replay) {
        if (callbacks_.line_sent) callbacks_.line_sent(n, replay);
    };
    e.acknowledged = [this](long long n, long long count) {
        if (activity_ == Activity::job && callbacks_.acknowledged) callbacks_.acknowledged(count, n);
    };
    e.resend = [this](long long n) {
        if (callbacks_.resend) callbacks_.resend(n);
    };
    e.temperatures = [this](const Temperatures& t) {
        if (callbacks_.temperatures) callbacks_.temperatures(t);
    };
    e.state_changed = [this](StreamState state) { on_stream_state(state); };
    e.failed = [this](const StreamFailure& failure) { on_stream_failed(failure); };
    e.printer_reset = [this] {
        log("printer reset (start)");
        if (connection_ != ConnectionState::ready && connection_ != ConnectionState::handshake) return;
        change_connection(ConnectionEvent::printer_reset);
        if (++handshake_attempts_ > options_.handshake_attempts) {
            finish_connect("printer keeps resetting");
            change_connection(ConnectionEvent::fault);
            return;
        }
        start_timer_.expires_after(options_.after_start_settle);
        start_timer_.async_wait([this, alive = alive_](const std::error_code& ec) {
            if (!ec && *alive) begin_handshake();
        });
    };
    e.log = [this](const std::string& message) { log(message); };
    return e;
}

void PrinterLink::trace(const std::string& arrow, std::string_view line, const std::string& note) {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now() - created_at_).count();
    callbacks_.traffic(std::to_string(ms) + " ms " + arrow + " " + std::string(line) + note);
}

void PrinterLink::trace_written(std::string_view bytes) {
    const std::string in_flight = " (" + std::to_string(engine_.lines_in_flight()) + " in flight)";
    while (!bytes.empty()) {
        const std::size_t end = bytes.find('\n');
        trace("->", bytes.substr(0, end), in_flight);
        if (end == std::string_view::npos) break;
        bytes.remove_prefix(end + 1);
    }
}

void PrinterLink::log(const std::string& message) {
    if (callbacks_.log) callbacks_.log(message);
}

std::string PrinterLink::describe() const {
    return (transport_ ? transport_->describe() : std::string("no port")) + " (" + to_string(connection_) + ")";
}

void PrinterLink::change_connection(ConnectionEvent event) {
    const auto next = next_state(connection_, event);
    if (!next) {
        log(std::string("connection: ignored ") + to_string(event) + " while " + to_string(connection_));
        return;
    }
    if (*next == connection_) return;
    connection_ = *next;
    if (callbacks_.connection_changed) callbacks_.connection_changed(connection_);
}

// ---- connecting -----------------------------------------------------------

void PrinterLink::connect(TransportOpener opener, ConnectDone done) {
    opener_ = std::move(opener);
    std::unique_ptr<Transport> transport;
    try {
        transport = opener_();
    } catch (const std::exception& error) {
        change_connection(ConnectionEvent::open_requested);
        change_connection(ConnectionEvent::fault);
        done(error.what());
        return;
    }
    connect(std::move(transport), std::move(done));
}

void PrinterLink::connect(std::unique_ptr<Transport> transport, ConnectDone done) {
    user_closed_ = false;
    change_connection(ConnectionEvent::open_requested);
    transport_ = std::move(transport);
    connect_done_ = std::move(done);
    handshake_attempts_ = 0;
    reader_.clear();
    engine_.reset_link();
    transport_->start([this](std::string_view bytes) { on_bytes(bytes); },
                      [this](const std::string& reason) { on_transport_closed(reason); });
    change_connection(ConnectionEvent::transport_open);
    waiting_for_start_ = true;
    start_timer_.expires_after(options_.start_wait);
    start_timer_.async_wait([this, alive = alive_](const std::error_code& ec) {
        if (ec || !*alive || !waiting_for_start_) return;
        waiting_for_start_ = false;
        log("no 'start' from the printer; handshaking anyway");
        begin_handshake();
    });
}

void PrinterLink::begin_handshake() {
    if (connection_ != ConnectionState::handshake) return;
    if (engine_.state() == StreamState::failed) engine_.clear_failure();
    if (engine_.state() != StreamState::idle || activity_ != Activity::none) {
        // A stream is still winding down; try again shortly.
        asio::post(io_, [this, alive = alive_] {
            if (*alive) begin_handshake();
        });
        return;
    }
    capabilities_ = {};
    handshake_step_ = 0;
    run_script({"M115"}, Activity::handshake,
               [this](const std::optional<StreamFailure>& failure) { handshake_step(failure); });
}

void PrinterLink::handshake_step(const std::optional<StreamFailure>& failure) {
    if (failure) {
        if (failure->reason == "printer reset") return;  // the reset handler starts over
        finish_connect("handshake failed: " + failure->reason);
        return;
    }
    if (handshake_step_ == 0 && options_.enable_autoreport && capabilities_.autoreport_temperatures()) {
        handshake_step_ = 1;
        run_script({"M155 S" + std::to_string(options_.autoreport_interval_s)}, Activity::handshake,
                   [this](const std::optional<StreamFailure>& f) { handshake_step(f); });
        return;
    }
    // Marlin (and Prusa's fork of it) always writes `ok` after `Resend:`;
    // knowing it beats detecting it from timing.
    const std::string firmware = capabilities_.firmware_name();
    if (options_.engine.ok_after_resend == OkAfterResend::detect &&
        (firmware.rfind("Marlin", 0) == 0 || firmware.find("Prusa") != std::string::npos)) {
        engine_.set_ok_after_resend(OkAfterResend::yes);
    }
    change_connection(ConnectionEvent::handshake_done);
    log("ready: " + (capabilities_.firmware_name().empty() ? std::string("firmware did not answer M115")
                                                           : capabilities_.firmware_name()));
    finish_connect("");
}

void PrinterLink::finish_connect(const std::string& error) {
    if (!error.empty()) change_connection(ConnectionEvent::fault);
    if (!connect_done_) {
        if (!error.empty()) log(error);
        return;
    }
    ConnectDone done = std::move(connect_done_);
    connect_done_ = nullptr;
    done(error);
}

// ---- bytes and lines ------------------------------------------------------

void PrinterLink::on_bytes(std::string_view bytes) {
    reader_.feed(bytes);
    reschedule();
}

void PrinterLink::on_line(std::string_view line) {
    if (callbacks_.traffic) trace("<-", line, "");
    if (callbacks_.reply_line) callbacks_.reply_line(std::string(line));
    if (activity_ == Activity::script) script_replies_.emplace_back(line);
    const Reply reply = parse_reply(line);
    capabilities_.absorb(reply);
    if (waiting_for_start_) {
        if (std::holds_alternative<StartReply>(reply)) {
            waiting_for_start_ = false;
            start_timer_.expires_after(options_.after_start_settle);
            start_timer_.async_wait([this, alive = alive_](const std::error_code& ec) {
                if (!ec && *alive) begin_handshake();
            });
        }
        return;  // boot messages
    }
    if (std::holds_alternative<FatalReply>(reply) && engine_.state() == StreamState::idle) {
        log("printer halted: " + std::string(line));
        change_connection(ConnectionEvent::fault);
    }
    engine_.on_line(line, now());
}

void PrinterLink::on_transport_closed(const std::string& reason) {
    log("port closed: " + reason);
    engine_.fail("device vanished: " + reason);
    change_connection(ConnectionEvent::fault);
    finish_connect(reason);
    reschedule();
    if (opener_ && options_.reconnect.enabled && !user_closed_) schedule_reconnect("port vanished: " + reason);
}

// ---- reconnecting ---------------------------------------------------------

void PrinterLink::schedule_reconnect(const std::string& why) {
    if (reconnect_pending_ || user_closed_) return;
    reconnect_pending_ = true;
    const auto delay = backoff_.next_delay();
    log("reconnect attempt " + std::to_string(backoff_.attempts()) + " in " + std::to_string(delay.count()) +
        " ms (" + why + ")");
    if (callbacks_.reconnect_scheduled) callbacks_.reconnect_scheduled(backoff_.attempts(), delay, why);
    reconnect_timer_.expires_after(delay);
    reconnect_timer_.async_wait([this, alive = alive_](const std::error_code& ec) {
        if (!ec && *alive) attempt_reconnect();
    });
}

void PrinterLink::attempt_reconnect() {
    reconnect_pending_ = false;
    if (user_closed_ || connection_ != ConnectionState::faulted) return;
    std::unique_ptr<Transport> transport;
    try {
        transport = opener_();
    } catch (const std::exception& error) {
        schedule_reconnect(error.what());
        return;
    }
    connect(std::move(transport), [this](const std::string& error) {
        if (!error.empty()) {  // the handshake failed (a vanish then schedules on its own)
            schedule_reconnect("handshake failed: " + error);
            return;
        }
        backoff_.reset();
        log("reconnected");
        if (callbacks_.reconnected) callbacks_.reconnected();
    });
}

// ---- streams --------------------------------------------------------------

void PrinterLink::on_stream_state(StreamState state) {
    if (callbacks_.stream_changed) callbacks_.stream_changed(state);
    if (state != StreamState::idle && state != StreamState::failed) return;
    std::optional<StreamFailure> failure;
    if (state == StreamState::failed) failure = pending_failure_;
    pending_failure_.reset();
    // Finish outside the engine's own call stack: the continuation may start
    // the next stream.
    asio::post(io_, [this, alive = alive_, failure] {
        if (!*alive) return;
        if (engine_.state() == StreamState::failed) engine_.clear_failure();
        finish_activity(failure);
    });
}

void PrinterLink::on_stream_failed(const StreamFailure& failure) {
    pending_failure_ = failure;
    log("stream failed: " + failure.reason + " (last acknowledged line N" +
        std::to_string(failure.last_acknowledged_n) + ")");
    if (callbacks_.failed && activity_ == Activity::job) callbacks_.failed(failure);
    if (failure.reason.rfind("printer halted", 0) == 0 || failure.reason == "emergency stop" ||
        failure.reason.rfind("printer unresponsive", 0) == 0) {
        change_connection(ConnectionEvent::fault);
    }
}

void PrinterLink::finish_activity(const std::optional<StreamFailure>& failure) {
    if (activity_ == Activity::none) return;
    activity_ = Activity::none;
    StreamDone done = std::move(activity_done_);
    activity_done_ = nullptr;
    if (done) done(failure);
}

void PrinterLink::run_script(std::vector<std::string> lines, Activity activity, StreamDone done) {
    activity_ = activity;
    activity_done_ = std::move(done);
    script_replies_.clear();
    script_source_ = std::make_unique<VectorLineSource>(std::move(lines));
    engine_.start(*script_source_, now(), activity == Activity::handshake && handshake_step_ == 0);
    reschedule();
}

void PrinterLink::stream(LineSource& source, StreamDone done) {
    if (connection_ != ConnectionState::ready || engine_.state() != StreamState::idle ||
        activity_ != Activity::none) {
        const std::string reason = std::string("link not ready for a job (connection ") + to_string(connection_) +
                                   ", stream " + to_string(engine_.state()) + ")";
        asio::post(io_, [done, reason] { done(StreamFailure{reason, -1, 0}); });
        return;
    }
    activity_ = Activity::job;
    activity_done_ = std::move(done);
    engine_.start(source, now(), true);
    reschedule();
}

void PrinterLink::send_script(std::vector<std::string> lines, ScriptDone done) {
    if (connection_ != ConnectionState::ready || engine_.state() != StreamState::idle ||
        activity_ != Activity::none) {
        const std::string reason = std::string("link busy or not ready (connection ") + to_string(connection_) +
                                   ", stream " + to_string(engine_.state()) + ")";
        asio::post(io_, [done, reason] { done(ScriptResult{StreamFailure{reason, -1, 0}, {}}); });
        return;
    }
    run_script(std::move(lines), Activity::script, [this, done](const std::optional<StreamFailure>& failure) {
        done(ScriptResult{failure, std::move(script_replies_)});
        script_replies_.clear();
    });
}

void PrinterLink::lines_available() {
    asio::dispatch(io_, [this, alive = alive_] {
        if (!*alive) return;
        engine_.pump(now());
        reschedule();
    });
}

void PrinterLink::pause() { engine_.pause(); }

void PrinterLink::resume() {
    engine_.resume(now());
    reschedule();
}

void PrinterLink::emergency_stop() {
    asio::dispatch(io_, [this, alive = alive_] {
        if (!*alive) return;
        engine_.emergency_stop();
        change_connection(ConnectionEvent::fault);
        reschedule();
    });
}

void PrinterLink::disconnect() {
    user_closed_ = true;
    reconnect_timer_.cancel();
    reconnect_pending_ = false;
    engine_.fail("disconnected");
    start_timer_.cancel();
    tick_timer_.cancel();
    if (transport_) transport_->close();
    change_connection(ConnectionEvent::close_requested);
}

// ---- time -----------------------------------------------------------------

void PrinterLink::reschedule() {
    const auto wake = engine_.next_wakeup();
    if (!wake) {
        tick_timer_.cancel();
        return;
    }
    tick_timer_.expires_at(*wake);
    tick_timer_.async_wait([this, alive = alive_](const std::error_code& ec) {
        if (ec || !*alive) return;
        engine_.on_tick(now());
        reschedule();
    });
}

}  // namespace lamina::link

// PrinterLink: one printer connection, driving a Transport with the pure
// DeliveryEngine on the io_context's thread. It opens (connect: optional wait
// for the reset banner `start`, then the handshake N0 M110 N0, M115 and, when
// the printer reports Cap:AUTOREPORT_TEMP:1, M155), streams a job from a
// LineSource, runs one-off scripts (printer.gcode) returning the replies,
// pauses within one line, and stops in an emergency ahead of everything.
// Status goes out through LinkCallbacks. Every method runs on the io_context
// thread, except lines_available() and emergency_stop(), which any thread may
// call. Connection states: connection_state.hpp; stream states: stream_state.hpp.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <asio/io_context.hpp>
#include <asio/steady_timer.hpp>

#include "drivers/link/capabilities.hpp"
#include "drivers/link/connection_state.hpp"
#include "drivers/link/delivery_engine.hpp"
#include "drivers/link/line_reader.hpp"
#include "drivers/link/line_sources.hpp"
#include "drivers/link/reconnect_backoff.hpp"
#include "drivers/transport/transport.hpp"

namespace lamina::link {

struct LinkOptions {
    EngineOptions engine;
    // After opening: boards that reset on open print `start` when they are
    // up. Wait this long for it, then handshake anyway (M110 is the probe).
    Duration start_wait = std::chrono::seconds(3);
    // Extra settling time after `start` before the first line (boot messages).
    Duration after_start_settle = std::chrono::milliseconds(50);
    bool enable_autoreport = true;
    int autoreport_interval_s = 2;  // M155 S2
    int handshake_attempts = 3;     // resets during the handshake before giving up
    // After the port vanished (USB unplug): reopen it through the opener
    // given to connect(), with exponential back-off. A job is never resumed.
    ReconnectOptions reconnect;
};

struct LinkCallbacks {
    std::function<void(ConnectionState)> connection_changed;
    std::function<void(StreamState)> stream_changed;
    std::function<void(long long n, bool replay)> line_sent;
    // Job lines acknowledged so far (and the N of the last one).
    std::function<void(long long job_lines_acknowledged, long long n)> acknowledged;
    std::function<void(long long n)> resend;
    std::function<void(const Temperatures&)> temperatures;
    std::function<void(const StreamFailure&)> failed;
    std::function<void(const std::string& line)> reply_line;  // every line the printer sent
    std::function<void(const std::string& message)> log;
    // Link traffic, one call per line each way, with the milliseconds since
    // the link was made: "1234 ms -> N12 G1 X1*34 (2 in flight)" for a line
    // written (with how many were in flight before it), "1240 ms <- ok" for a
    // line read. Unset (the default), tracing costs one test per line.
    std::function<void(const std::string& line)> traffic;
    // Reconnecting: attempt number, the wait before it, and why (the port
    // vanished, or why the previous attempt failed); then success.
    std::function<void(int attempt, std::chrono::milliseconds delay, const std::string& why)> reconnect_scheduled;
    std::function<void()> reconnected;
};

// Opens the printer's port (the same path, or the port that now carries the
// same USB serial number); throws (TransportError) when it is not there.
using TransportOpener = std::function<std::unique_ptr<Transport>()>;

struct ScriptResult {
    std::optional<StreamFailure> failure;  // nullopt: every line acknowledged
    std::vector<std::string> replies;      // every line the printer sent meanwhile
};

class PrinterLink {
public:
    using ConnectDone = std::function<void(const std::string& error)>;  // "" on success
    using StreamDone = std::function<void(const std::optional<StreamFailure>& failure)>;
    using ScriptDone = std::function<void(const ScriptResult& result)>;

    PrinterLink(asio::io_context& io, LinkOptions options, LinkCallbacks callbacks = {});
    ~PrinterLink();
    PrinterLink(const PrinterLink&) = delete;
    PrinterLink& operator=(const PrinterLink&) = delete;

    // Takes the open transport, handshakes, calls `done` once ready or failed.
    void connect(std::unique_ptr<Transport> transport, ConnectDone done);
    // Opens through `opener` and connects; keeps the opener to reconnect with
    // back-off if the port vanishes later (LinkOptions::reconnect).
    void connect(TransportOpener opener, ConnectDone done);
    // Streams a job (renumbered from N1). `source` must outlive the stream.
    // Refused (done called with a failure) unless the link is ready and idle.
    void stream(LineSource& source, StreamDone done);
    // Lines were added to the current source: send what credit allows. Any thread.
    void lines_available();
    void pause();
    void resume();
    // M112 on the wire at once, ahead of anything queued; any thread.
    void emergency_stop();
    // One-off commands (already validated bodies) between or instead of jobs.
    void send_script(std::vector<std::string> lines, ScriptDone done);
    void disconnect();
    // Replaces LinkCallbacks::traffic (a debug log switched on later).
    void set_traffic_trace(std::function<void(const std::string& line)> trace) {
        callbacks_.traffic = std::move(trace);
    }

    ConnectionState connection_state() const { return connection_; }
    StreamState stream_state() const { return engine_.state(); }
    const PrinterCapabilities& capabilities() const { return capabilities_; }
    const DeliveryEngine& engine() const { return engine_; }
    std::string describe() const;

private:
    enum class Activity { none, handshake, job, script };

    EngineEvents engine_events();
    void change_connection(ConnectionEvent event);
    void on_bytes(std::string_view bytes);
    void on_line(std::string_view line);
    void on_transport_closed(const std::string& reason);
    void on_stream_state(StreamState state);
    void on_stream_failed(const StreamFailure& failure);
    void finish_activity(const std::optional<StreamFailure>& failure);
    void begin_handshake();
    void handshake_step(const std::optional<StreamFailure>& failure);
    void finish_connect(const std::string& error);
    void schedule_reconnect(const std::string& why);
    void attempt_reconnect();
    void run_script(std::vector<std::string> lines, Activity activity, StreamDone done);
    void reschedule();
    void log(const std::string& message);
    void trace_written(std::string_view bytes);
    void trace(const std::string& arrow, std::string_view line, const std::string& note);

    asio::io_context& io_;
    LinkOptions options_;
    LinkCallbacks callbacks_;
    DeliveryEngine engine_;
    LineReader reader_;
    asio::steady_timer tick_timer_;
    asio::steady_timer start_timer_;
    asio::steady_timer reconnect_timer_;
    TransportOpener opener_;
    ReconnectBackoff backoff_;
    bool reconnect_pending_ = false;
    bool user_closed_ = false;
    std::unique_ptr<Transport> transport_;
    ConnectionState connection_ = ConnectionState::closed;
    PrinterCapabilities capabilities_;

    Activity activity_ = Activity::none;
    StreamDone activity_done_;
    std::unique_ptr<VectorLineSource> script_source_;
    std::vector<std::string> script_replies_;
    std::optional<StreamFailure> pending_failure_;
    ConnectDone connect_done_;
    int handshake_step_ = 0;
    int handshake_attempts_ = 0;
    bool waiting_for_start_ = false;
    std::chrono::steady_clock::time_point created_at_ = std::chrono::steady_clock::now();
    // Cleared on destruction so callbacks posted earlier do nothing.
    std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace lamina::link

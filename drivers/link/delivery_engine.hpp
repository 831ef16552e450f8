// The delivery engine: the whole host side of the line protocol as pure code
// (PROTOCOL.md "Delivery", "Flow control", "Timeouts"). It numbers and frames
// lines pulled from a LineSource, keeps the history, answers resend requests
// exactly (coalescing repeats of the same N, with or without an `ok` after the
// resend, cutting off resend loops), keeps the flow window, watches each
// command's deadline and probes with numbered M105s, detects resets and fatal
// replies, and puts an emergency stop ahead of everything. It does no I/O:
// bytes go out through `write`/`write_urgent` callbacks, replies come in as
// lines, and time is a parameter of every call, so tests drive it with a fake
// clock. PrinterLink runs it on the io_context thread.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/link/command_deadline.hpp"
#include "drivers/link/flow_window.hpp"
#include "drivers/link/reply.hpp"
#include "drivers/link/send_history.hpp"
#include "drivers/link/stream_state.hpp"

namespace lamina::link {

using TimePoint = std::chrono::steady_clock::time_point;

// Where the lines come from. next() returns nullopt when no line is ready yet;
// exhausted() says whether more will ever come.
class LineSource {
public:
    virtual ~LineSource() = default;
    virtual std::optional<std::string> next() = 0;
    virtual bool exhausted() const = 0;
};

// Does the firmware send `ok` after `Resend:`? Marlin does, some do not.
enum class OkAfterResend { detect, yes, no };

struct EngineOptions {
    FlowLimits flow;
    bool ping_pong = false;            // one line in flight, whatever flow.max_lines says
    DeadlineOptions deadlines;
    int max_failed_probes = 3;         // then "printer unresponsive"
    // The same N this many times: "resend loop at line N". At 1 % corrupted bytes a
    // 40-byte line and its reply fail about a third of the time, so ten in a row
    // come once in ~30,000 lines; thirty never do, and a real loop still stops at once.
    int resend_loop_limit = 30;
    OkAfterResend ok_after_resend = OkAfterResend::detect;
    // While detecting: how long to hold the replay for the `ok` after a
    // resend. Marlin writes it right after the `Resend:` line, so one `ok` as
    // the very next line settles "yes" however late it comes; three resends
    // whose hold ran out with no line at all settle "no". PrinterLink settles
    // "yes" at once for Marlin and Prusa firmware (M115).
    Duration ok_after_resend_wait = std::chrono::milliseconds(100);
    // Lines in flight and no acknowledgement for this long (a lost `ok`, a
    // lost resend request): one numbered M105 probe, harmless if the printer
    // is merely busy. Such quiet probes are not counted as failed probes;
    // the per-command deadline still decides when the printer is unresponsive.
    Duration quiet_probe_after = std::chrono::milliseconds(1000);
    // The quiet time when the credit count is in doubt (a resend request was
    // ignored or coalesced away, a reply was garbled, an ok came for nothing):
    // then silence most likely means a lost request, not a busy printer. It
    // is at least this, at least four times the smoothed acknowledgement
    // latency (a loaded host answers late), and at most quiet_probe_after.
    Duration doubtful_quiet_probe_after = std::chrono::milliseconds(150);
    std::size_t history_lines = 0;     // 0: SendHistory::capacity_for_window
};

// Why a stream stopped, and where: the last line the printer acknowledged.
struct StreamFailure {
    std::string reason;                  // "printer reset", "resend loop at line 17", …
    long long last_acknowledged_n = -1;  // wire number (N) of the last acknowledged line
    long long job_lines_acknowledged = 0;
};

struct EngineEvents {
    std::function<void(std::string bytes)> write;         // in order
    std::function<void(std::string bytes)> write_urgent;  // ahead of anything queued
    std::function<void(long long n, bool replay)> line_sent;
    // A line of the stream's source was acknowledged (count so far).
    std::function<void(long long n, long long job_lines_acknowledged)> acknowledged;
    std::function<void(long long n)> resend;              // one per replay (not per request)
    std::function<void(const Temperatures&)> temperatures;
    std::function<void(StreamState)> state_changed;
    std::function<void(const StreamFailure&)> failed;
    std::function<void()> printer_reset;                  // `start` seen
    std::function<void(const Reply&, std::string_view line)> reply;  // every reply line
    std::function<void(const std::string& message)> log;
};

class DeliveryEngine {
public:
    DeliveryEngine(EngineOptions options, EngineEvents events);

    // Begins streaming `source` (which must outlive the stream). With
    // `renumber`, the stream starts with `N0 M110 N0` so its lines are 1, 2, …
    // Precondition: state() is idle (call clear_failure() after a failure).
    void start(LineSource& source, TimePoint now, bool renumber = true);
    // New lines may be available from the source: send what credit allows.
    void pump(TimePoint now);
    // One line from the printer.
    void on_line(std::string_view line, TimePoint now);
    // Check deadlines; call at next_wakeup() (or any time).
    void on_tick(TimePoint now);
    // The earliest time on_tick has something to do, if any.
    std::optional<TimePoint> next_wakeup() const;

    void pause();
    void resume(TimePoint now);
    // Raw `M112\n`, a numbered M112, heaters off — all ahead of anything
    // queued; the stream fails with "emergency stop".
    void emergency_stop();
    // The stream fails with `reason` (device gone, user abort …).
    void fail(const std::string& reason);
    void clear_failure();
    // The firmware's dialect became known (from M115): no detection needed.
    void set_ok_after_resend(OkAfterResend dialect) { ok_after_resend_ = dialect; }
    // Forget everything in flight (after a reconnect); keeps the line counter.
    void reset_link();

    StreamState state() const { return state_; }
    long long lines_in_flight() const { return window_.lines_in_flight(); }
    long long job_lines_acknowledged() const { return job_acknowledged_; }
    long long last_acknowledged_n() const { return last_acknowledged_n_; }
    long long resends() const { return replays_; }
    long long next_line_number() const { return next_n_; }
    const FlowWindow& window() const { return window_; }

private:
    enum Tag { control = 0, job = 1, probe = 2, barrier = 3 };

    void transition(StreamEvent event);
    bool active() const;
    void send_new(const std::string& text, Tag tag, TimePoint now);
    void send_framed(long long n, const std::string& framed, bool replay, TimePoint now);
    void send_probe(TimePoint now, bool counted, const char* why = "");
    void send_barrier(TimePoint now);
    void on_garbled(std::string_view line, TimePoint now);
    void acknowledge_oldest(TimePoint now);
    void acknowledge_through(long long n, TimePoint now);
    void acknowledged(long long n, TimePoint now);
    void count_job_lines_below(long long n);
    void restart_deadline(TimePoint now);
    bool plausible_request(long long n, long long requested);
    bool replayable(long long n) const;
    void finish_if_drained(TimePoint now);

    void handle_ok(const OkReply& ok, TimePoint now);
    void handle_resend(long long n, TimePoint now, std::optional<long long> error_last_line = std::nullopt);
    bool in_plausible_range(long long n) const;
    long long lowest_plausible_request() const;
    void become_doubtful(TimePoint now);
    Duration quiet_time() const;
    void measure_latency(TimePoint sent_at, TimePoint now);
    void handle_temperatures(const Temperatures& temperatures, TimePoint now);
    bool take_resend_ok(TimePoint now);
    std::optional<long long> newest_in_flight_m105() const;
    bool probe_in_flight() const;
    int probes_in_flight() const;
    std::string body_of(long long n) const;

    EngineOptions options_;
    EngineEvents events_;
    StreamState state_ = StreamState::idle;
    LineSource* source_ = nullptr;
    std::optional<std::string> pending_;  // pulled from the source, waiting for credit
    Tag pending_tag_ = job;

    long long next_n_ = 0;
    long long highest_sent_ = -1;
    long long last_acknowledged_n_ = -1;
    long long job_acknowledged_ = 0;
    long long replays_ = 0;
    SendHistory history_;
    FlowWindow window_;

    // Resend state: the replay cursor (next line to resend), the N replayed
    // last, how many more requests for it are explained by lines sent before
    // the replay (coalesced), how often the same N was replayed in a row.
    std::optional<long long> replay_cursor_;
    std::optional<long long> replayed_n_;
    int coalesce_budget_ = 0;
    bool last_reply_was_resend_ = false;
    // The communication error just before a resend request: Marlin reports
    // "Line Number is not Last Line Number+1" for lines that were behind the
    // bad one (stale requests) and "checksum mismatch" for a corrupted line.
    bool last_error_was_line_number_ = false;
    int same_n_replays_ = 0;
    OkAfterResend ok_after_resend_;
    // Marlin answers a bad line with `Error:…`, `Resend: N`, `ok`, always in
    // one piece: an `ok` right after an error or resend line is the resend's,
    // not a line's. Decided by the order of the lines, never by time.
    enum class AfterError { none, error_line, resend_line };
    AfterError expecting_resend_ok_ = AfterError::none;
    int resends_without_ok_ = 0;  // while detecting the dialect
    // Replies carry no checksum: a request outside the plausible range is
    // believed only when the same number comes three times in a row.
    std::optional<long long> implausible_request_;
    int implausible_repeats_ = 0;
    // The "Last Line" of an error line just received: if the resend line
    // after it is garbled, Last Line + 1 is what it asked for.
    std::optional<long long> error_last_line_;
    std::optional<TimePoint> resend_ok_wait_until_;
    // Renumbering: until N0 M110 N0 is proven accepted, a request for the old
    // counter's next number means the M110 was lost, and no job line is sent
    // (so that request cannot also be one for a line of the new numbering).
    std::optional<long long> renumbered_from_;
    bool garbled_since_renumber_ = false;
    // Job lines are counted once, however often they are replayed.
    long long counted_through_ = -1;
    // Something made the credit count doubtful (a resend, a probe, a stray
    // or garbled reply): the stream ends only after the printer proves it has
    // accepted every line, by answering an M114 sent after the last of them
    // (its `X:… Y:… Z:…` report cannot be a late answer to anything else).
    bool credit_uncertain_ = false;
    std::optional<long long> barrier_n_;
    bool barrier_proven_ = false;

    // Deadlines and probes.
    std::optional<TimePoint> deadline_;
    std::optional<TimePoint> quiet_probe_at_;
    int quiet_probes_ = 0;  // since the last acknowledgement
    // Since the last acknowledgement something left the credit count in
    // doubt: the quiet probe comes after doubtful_quiet_probe_after.
    bool in_doubt_ = false;
    // Smoothed time from sending a line to its ok (1/8 of each new sample).
    std::optional<Duration> ack_latency_;
    int failed_probes_ = 0;
};

}  // namespace lamina::link

// The delivery engine (see delivery_engine.hpp). Sending (pump, probes,
// emergency stop) comes first, then the replies (ok, resend, temperatures,
// the rest), then time (deadlines, probes).
#include "drivers/link/delivery_engine.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "drivers/link/framing.hpp"

namespace lamina::link {

namespace {
constexpr int kQuietProbes = 3;
constexpr int kBelievedAfterRepeats = 3;  // the same implausible request this often in a row

FlowLimits effective_limits(const EngineOptions& options) {
    FlowLimits limits = options.flow;
    if (options.ping_pong) limits.max_lines = 1;
    return limits;
}

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

DeliveryEngine::DeliveryEngine(EngineOptions options, EngineEvents events)
    : options_(std::move(options)), events_(std::move(events)),
      history_(options_.history_lines > 0
                   ? std::max(options_.history_lines,
                              SendHistory::capacity_for_window(effective_limits(options_).max_lines))
                   : SendHistory::capacity_for_window(effective_limits(options_).max_lines)),
      window_(effective_limits(options_)), ok_after_resend_(options_.ok_after_resend) {}

// ---- stream control -------------------------------------------------------

void DeliveryEngine::transition(StreamEvent event) {
    const auto next = next_state(state_, event);
    if (!next) {
        throw std::logic_error(std::string("stream: ") + to_string(event) + " is not allowed when " +
                               to_string(state_));
    }
    if (*next == state_) return;
    state_ = *next;
    if (events_.state_changed) events_.state_changed(state_);
}

bool DeliveryEngine::active() const {
    return state_ == StreamState::streaming || state_ == StreamState::paused ||
           state_ == StreamState::draining;
}

void DeliveryEngine::start(LineSource& source, TimePoint now, bool renumber) {
    if (state_ != StreamState::idle) {
        throw std::logic_error(std::string("stream: cannot start while ") + to_string(state_));
    }
    source_ = &source;
    job_acknowledged_ = 0;
    credit_uncertain_ = false;
    barrier_n_.reset();
    barrier_proven_ = false;
    renumbered_from_.reset();
    garbled_since_renumber_ = false;
    pending_.reset();
    if (renumber) {
        renumbered_from_ = next_n_;
        counted_through_ = -1;
        next_n_ = 0;
        highest_sent_ = -1;
        last_acknowledged_n_ = -1;
        pending_ = "M110 N0";
        pending_tag_ = control;
    }
    transition(StreamEvent::start);
    pump(now);
}

void DeliveryEngine::pause() {
    if (state_ == StreamState::streaming || state_ == StreamState::draining) transition(StreamEvent::pause);
}

void DeliveryEngine::resume(TimePoint now) {
    if (state_ != StreamState::paused) return;
    transition(StreamEvent::resume);
    pump(now);
}

void DeliveryEngine::fail(const std::string& reason) {
    if (!active()) {
        if (events_.log) events_.log("no stream to fail: " + reason);
        return;
    }
    pending_.reset();
    reset_link();
    // The failure is reported before the state changes, so whoever watches
    // the state sees why.
    if (events_.failed) events_.failed({reason, last_acknowledged_n_, job_acknowledged_});
    transition(StreamEvent::fail);
}

void DeliveryEngine::clear_failure() { transition(StreamEvent::clear); }

void DeliveryEngine::reset_link() {
    window_.clear();
    replay_cursor_.reset();
    replayed_n_.reset();
    coalesce_budget_ = 0;
    same_n_replays_ = 0;
    expecting_resend_ok_ = AfterError::none;
    resend_ok_wait_until_.reset();
    deadline_.reset();
    quiet_probe_at_.reset();
    failed_probes_ = 0;
    implausible_request_.reset();
    implausible_repeats_ = 0;
    error_last_line_.reset();
    in_doubt_ = false;
    ack_latency_.reset();
}

// ---- sending --------------------------------------------------------------

void DeliveryEngine::pump(TimePoint now) {
    while (active() && !resend_ok_wait_until_) {
        if (replay_cursor_) {
            if (*replay_cursor_ > highest_sent_ || !history_.contains(*replay_cursor_)) {
                replay_cursor_.reset();
                continue;
            }
            const std::string& framed = history_.line(*replay_cursor_);
            if (!window_.may_send(framed.size() + 1)) break;
            const long long n = (*replay_cursor_)++;
            send_framed(n, framed, true, now);
            continue;
        }
        if (state_ != StreamState::streaming) break;
        // The renumbering goes alone until the printer has accepted it.
        if (renumbered_from_ && highest_sent_ >= 0) break;
        if (!pending_) {
            pending_ = source_->next();
            pending_tag_ = job;
            if (!pending_) {
                if (source_->exhausted()) transition(StreamEvent::source_exhausted);
                break;
            }
        }
        std::string framed;
        try {
            framed = encode_line(next_n_, *pending_);
        } catch (const InputError& error) {
            fail(std::string("invalid line: ") + error.what());
            return;
        }
        if (!window_.may_send(framed.size() + 1)) break;
        pending_.reset();
        const long long n = next_n_++;
        history_.record(n, framed, pending_tag_);
        highest_sent_ = n;
        send_framed(n, framed, false, now);
    }
    finish_if_drained(now);
}

void DeliveryEngine::send_framed(long long n, const std::string& framed, bool replay, TimePoint now) {
    if (n == 0 && renumbered_from_) garbled_since_renumber_ = false;  // its next ok will tell
    events_.write(framed + "\n");
    window_.on_sent(n, framed.size() + 1, now);
    if (window_.lines_in_flight() == 1) restart_deadline(now);
    if (events_.line_sent) events_.line_sent(n, replay);
}

void DeliveryEngine::send_probe(TimePoint now, bool counted, const char* why) {
    credit_uncertain_ = true;
    const long long n = next_n_++;
    const std::string framed = encode_line(n, "M105");
    history_.record(n, framed, probe);
    highest_sent_ = n;
    if (events_.log) {
        events_.log("probe N" + std::to_string(n) +
                    (counted ? " (deadline missed, probe " + std::to_string(failed_probes_) + ")"
                             : std::string(" (") + why + ")"));
    }
    send_framed(n, framed, false, now);
    if (counted) deadline_ = now + options_.deadlines.ordinary;
}

void DeliveryEngine::send_barrier(TimePoint now) {
    const long long n = next_n_++;
    const std::string framed = encode_line(n, "M114");
    history_.record(n, framed, barrier);
    highest_sent_ = n;
    if (!barrier_n_) barrier_n_ = n;
    if (events_.log) events_.log("barrier N" + std::to_string(n) + " (M114: every line accepted?)");
    send_framed(n, framed, false, now);
}

void DeliveryEngine::emergency_stop() {
    std::string bytes = "M112\n";
    for (const char* command : {"M112", "M104 S0", "M140 S0"}) {
        const long long n = next_n_++;
        std::string framed = encode_line(n, command);
        bytes += framed + "\n";
        history_.record(n, std::move(framed), control);
        highest_sent_ = n;
    }
    events_.write_urgent(std::move(bytes));
    fail("emergency stop");
}

void DeliveryEngine::finish_if_drained(TimePoint now) {
    if (state_ == StreamState::draining && window_.lines_in_flight() == 0 && !replay_cursor_ &&
        !resend_ok_wait_until_) {
        if (credit_uncertain_ && !barrier_proven_) {
            // Some ok may have been credited to the wrong line (a stale probe
            // answer, a garbled error's ok): the printer must prove it. A
            // barrier that left the window unanswered is replaced.
            send_barrier(now);
            return;
        }
        deadline_.reset();
        quiet_probe_at_.reset();
        transition(StreamEvent::all_acknowledged);
    }
}

// ---- acknowledgements -----------------------------------------------------

void DeliveryEngine::acknowledged(long long n, TimePoint now) {
    last_acknowledged_n_ = n;
    failed_probes_ = 0;
    in_doubt_ = false;
    if (replayed_n_ && n >= *replayed_n_) {  // the replay got through: stale requests are over
        replayed_n_.reset();
        coalesce_budget_ = 0;
        same_n_replays_ = 0;
    }
    if (renumbered_from_ && n >= 0) {
        // The M110's own ok proves it only if no garbled line (perhaps its
        // error and resend request) came before it; else a probe decides.
        if (n > 0 || !garbled_since_renumber_) {
            renumbered_from_.reset();
        } else if (!probe_in_flight() && !(replay_cursor_ && *replay_cursor_ <= highest_sent_)) {
            send_probe(now, false, "is the renumbering through?");
        }
    }
    if (n > counted_through_ && history_.contains(n) && history_.tag(n) == job) {
        counted_through_ = n;
        ++job_acknowledged_;
        if (events_.acknowledged) events_.acknowledged(n, job_acknowledged_);
    }
}

// A resend request for n says every line below n got through, also those an
// earlier request took out of flight that were not sent again yet (the
// printer had them from the first time): job lines among them not counted
// yet are counted now, or the job would wait for them forever.
void DeliveryEngine::count_job_lines_below(long long n) {
    if (history_.size() == 0) return;
    for (long long k = std::max(counted_through_ + 1, history_.oldest()); k < n; ++k) {
        if (!history_.contains(k) || history_.tag(k) != job) continue;
        counted_through_ = k;
        ++job_acknowledged_;
        if (events_.acknowledged) events_.acknowledged(k, job_acknowledged_);
    }
}

void DeliveryEngine::acknowledge_oldest(TimePoint now) {
    if (!window_.in_flight().empty()) measure_latency(window_.in_flight().front().sent_at, now);
    const auto n = window_.acknowledge_oldest();
    if (!n) {
        credit_uncertain_ = true;
        become_doubtful(now);
        if (events_.log) events_.log("extra ok ignored (nothing in flight)");
        return;
    }
    acknowledged(*n, now);
    restart_deadline(now);
}

void DeliveryEngine::acknowledge_through(long long n, TimePoint now) {
    while (!window_.in_flight().empty() && window_.in_flight().front().n <= n) {
        const auto acked = window_.acknowledge_oldest();
        acknowledged(*acked, now);
    }
    restart_deadline(now);
}

void DeliveryEngine::restart_deadline(TimePoint now) {
    if (window_.lines_in_flight() == 0) {
        deadline_.reset();
        quiet_probe_at_.reset();
        return;
    }
    quiet_probe_at_ = now + quiet_time();
    quiet_probes_ = 0;
    deadline_ = now + deadline_for(body_of(window_.in_flight().front().n), options_.deadlines).budget;
}

// Something made the credit count doubtful: if the printer stays quiet, it
// is probed after the short quiet time, not the long one.
void DeliveryEngine::become_doubtful(TimePoint now) {
    in_doubt_ = true;
    if (window_.lines_in_flight() == 0) return;
    const TimePoint at = now + quiet_time();
    if (!quiet_probe_at_ || at < *quiet_probe_at_) quiet_probe_at_ = at;
}

Duration DeliveryEngine::quiet_time() const {
    if (!in_doubt_) return options_.quiet_probe_after;
    Duration quiet = options_.doubtful_quiet_probe_after;
    if (ack_latency_) quiet = std::max(quiet, 4 * *ack_latency_);
    return std::min(quiet, options_.quiet_probe_after);
}

void DeliveryEngine::measure_latency(TimePoint sent_at, TimePoint now) {
    const Duration sample = now - sent_at;
    ack_latency_ = ack_latency_ ? *ack_latency_ + (sample - *ack_latency_) / 8 : sample;
}

std::string DeliveryEngine::body_of(long long n) const {
    if (!history_.contains(n)) return {};
    const std::string& framed = history_.line(n);
    const std::size_t space = framed.find(' ');
    const std::size_t star = framed.rfind('*');
    if (space == std::string::npos || star == std::string::npos || star < space) return {};
    return framed.substr(space + 1, star - space - 1);
}

// The newest M105 in flight. An `ok T:` answers one of them; if an earlier
// probe's answer was lost, crediting the newest is the only choice that
// cannot leave a probe in flight forever (at worst one line is credited
// early, which the next deadline repairs).
std::optional<long long> DeliveryEngine::newest_in_flight_m105() const {
    std::optional<long long> newest;
    for (const InFlightLine& line : window_.in_flight()) {
        if (command_word(body_of(line.n)) == "M105") newest = line.n;
    }
    return newest;
}

bool DeliveryEngine::probe_in_flight() const { return probes_in_flight() > 0; }

int DeliveryEngine::probes_in_flight() const {
    int count = 0;
    for (const InFlightLine& line : window_.in_flight()) {
        if (history_.contains(line.n) && history_.tag(line.n) == probe) ++count;
    }
    return count;
}

// ---- replies --------------------------------------------------------------

void DeliveryEngine::on_line(std::string_view line, TimePoint now) {
    const Reply reply = parse_reply(line);
    if (events_.reply) events_.reply(reply, line);
    bool resend = std::holds_alternative<ResendReply>(reply);
    const AfterError after = expecting_resend_ok_;
    const std::optional<long long> error_last_line = error_last_line_;
    error_last_line_.reset();
    std::visit(Overloaded{
                   [&](const OkReply& ok) { handle_ok(ok, now); },
                   [&](const ResendReply& r) {
                       handle_resend(r.line, now, after == AfterError::error_line ? error_last_line : std::nullopt);
                   },
                   [&](const CommErrorReply& error) {
                       last_error_was_line_number_ =
                           error.message.find("Line Number is not") != std::string::npos;
                       error_last_line_ = error.last_line;
                       if (active()) become_doubtful(now);  // its resend request may be lost
                   },
                   [&](const BusyReply&) {
                       failed_probes_ = 0;
                       if (window_.lines_in_flight() > 0) restart_deadline(now);  // alive and working
                   },
                   [&](const WaitReply&) {
                       if (active() && window_.lines_in_flight() > 0 && !probe_in_flight()) {
                           send_probe(now, false, "wait with lines in flight");
                       }
                   },
                   [&](const StartReply&) {
                       fail("printer reset");
                       reset_link();
                       if (events_.printer_reset) events_.printer_reset();
                   },
                   [&](const TemperatureReply& t) { handle_temperatures(t.temperatures, now); },
                   [&](const PositionReply&) {
                       if (barrier_n_ && active()) barrier_proven_ = true;  // an M114 after every line
                   },
                   [&](const FatalReply& f) { fail("printer halted: " + f.message); },
                   [&](const OtherReply&) {
                       if (after == AfterError::error_line && error_last_line) {
                           // Error, then a garbled line where "Resend:" belongs: the
                           // error's Last Line says what it asked for.
                           resend = true;
                           handle_resend(*error_last_line + 1, now);
                       } else {
                           on_garbled(line, now);
                       }
                   },
                   [&](const auto&) {},
               },
               reply);
    if (!resend && !std::holds_alternative<OkReply>(reply)) last_reply_was_resend_ = false;
    // What the next `ok` means (see take_resend_ok): Marlin's error, resend
    // and ok come as one group; a garbled line after the resend line was
    // most likely its ok.
    if (resend) {
        expecting_resend_ok_ = AfterError::resend_line;
    } else if (std::holds_alternative<CommErrorReply>(reply)) {
        expecting_resend_ok_ = AfterError::error_line;
    } else if (!std::holds_alternative<OtherReply>(reply) || after == AfterError::resend_line) {
        expecting_resend_ok_ = AfterError::none;
    }
    if (resend_ok_wait_until_ && !resend) {
        resend_ok_wait_until_.reset();  // the line after the resend came, ok or not: replay now
    }
    pump(now);
}

void DeliveryEngine::handle_temperatures(const Temperatures& temperatures, TimePoint now) {
    if (events_.temperatures) events_.temperatures(temperatures);
    if (window_.lines_in_flight() == 0) return;
    const CommandDeadline deadline =
        deadline_for(body_of(window_.in_flight().front().n), options_.deadlines);
    if (deadline.temperature_reports_extend || deadline.any_report_extends) {
        failed_probes_ = 0;
        restart_deadline(now);
    }
}

void DeliveryEngine::handle_ok(const OkReply& ok, TimePoint now) {
    if (ok.buffer_free) window_.on_buffer_free(*ok.buffer_free);
    if (ok.temperatures) handle_temperatures(*ok.temperatures, now);
    const auto& in_flight = window_.in_flight();
    if (ok.line && !in_flight.empty() && *ok.line >= in_flight.front().n && *ok.line <= highest_sent_) {
        acknowledge_through(*ok.line, now);  // ADVANCED_OK names the line: lost oks repaired
        return;
    }
    if (ok.temperatures) {
        if (const auto m105 = newest_in_flight_m105()) {  // an M105's answer: all before it got through
            acknowledge_through(*m105, now);
            return;
        }
    }
    if (take_resend_ok(now)) return;
    if (ok.line && !in_flight.empty() && *ok.line < in_flight.front().n) return;  // repeated news
    if (!in_flight.empty() && history_.contains(in_flight.front().n) && history_.tag(in_flight.front().n) == probe) {
        // A probe is answered with `ok T:…`; a bare ok now is a late one for
        // a line already credited.
        credit_uncertain_ = true;
        become_doubtful(now);
        if (events_.log) events_.log("late ok ignored (a probe is next)");
        return;
    }
    acknowledge_oldest(now);
}

// An `ok` right after an error or resend line belongs to the resend (unless
// the firmware is known to send none): true if it was taken as that.
bool DeliveryEngine::take_resend_ok(TimePoint now) {
    if (expecting_resend_ok_ == AfterError::none || ok_after_resend_ == OkAfterResend::no) return false;
    if (ok_after_resend_ == OkAfterResend::detect) {
        if (!resend_ok_wait_until_ && expecting_resend_ok_ == AfterError::resend_line) {
            return false;  // the hold ran out: this is the replayed line's ok
        }
        if (expecting_resend_ok_ == AfterError::resend_line) {
            ok_after_resend_ = OkAfterResend::yes;
            if (events_.log) events_.log("firmware sends ok after resend");
        }
    }
    resends_without_ok_ = 0;
    resend_ok_wait_until_.reset();
    pump(now);
    return true;
}

void DeliveryEngine::handle_resend(long long requested, TimePoint now, std::optional<long long> error_last_line) {
    const bool back_to_back = last_reply_was_resend_ && replayed_n_ == requested;
    const bool after_line_number_error = last_error_was_line_number_;
    credit_uncertain_ = true;
    last_reply_was_resend_ = true;
    last_error_was_line_number_ = true;  // unknown until the next error line
    if (!active()) {
        if (events_.log) events_.log("resend request for " + std::to_string(requested) + " ignored: no stream");
        return;
    }
    long long n = requested;
    // While the renumbering is unproven only the M110 and probes are out:
    // whatever the printer asks for (its old counter if the M110 was lost,
    // even one a trailing line of the last stream left behind, or a garbled
    // number), replaying from the M110 is right and cannot run a job line twice.
    const bool renumbering_unproven = renumbered_from_ && history_.contains(0);
    if (renumbering_unproven) n = 0;
    if (!renumbering_unproven && !plausible_request(n, requested)) {
        // Marlin's Resend is always its Last Line + 1: a request garbled out
        // of the range is read from the error line before it, if that is in.
        if (!error_last_line || !in_plausible_range(*error_last_line + 1)) {
            become_doubtful(now);
            return;
        }
        n = *error_last_line + 1;
        implausible_request_.reset();
        implausible_repeats_ = 0;
        if (events_.log) {
            events_.log("resend request for " + std::to_string(requested) + " read as " + std::to_string(n) +
                        " (the error's Last Line + 1)");
        }
    }
    if (!replayable(n)) {
        const std::string held = history_.size() == 0 ? std::string("nothing")
                                                      : std::to_string(history_.oldest()) + ".." +
                                                            std::to_string(history_.newest());
        fail("resend outside history: printer asked for line " + std::to_string(requested) +
             ", history holds " + held);
        return;
    }
    // The same request again: repeated back to back (Repetier style, one ok
    // for all), or caused by a line that was already on its way behind the
    // bad one (one ok each). A checksum error after the replay is genuine.
    if (replayed_n_ == n && back_to_back) {
        become_doubtful(now);
        return;
    }
    if (replayed_n_ == n && coalesce_budget_ > 0 && after_line_number_error) {
        --coalesce_budget_;
        become_doubtful(now);
        return;
    }
    same_n_replays_ = (replayed_n_ == n) ? same_n_replays_ + 1 : 1;
    if (same_n_replays_ >= options_.resend_loop_limit) {
        fail("resend loop at line " + std::to_string(n));
        return;
    }
    // Everything below n got through; everything from n on is sent again.
    coalesce_budget_ = 0;
    while (!window_.in_flight().empty() && window_.in_flight().front().n < n) {
        acknowledged(*window_.acknowledge_oldest(), now);
    }
    count_job_lines_below(n);
    last_acknowledged_n_ = n - 1;  // lower if an ok was credited wrongly
    coalesce_budget_ = window_.forget_from(n) - 1;  // lines after n already on their way
    coalesce_budget_ = std::max(coalesce_budget_, 0);
    window_.fall_back();
    replayed_n_ = n;
    ++replays_;
    if (events_.resend) events_.resend(n);
    if (n <= highest_sent_) replay_cursor_ = n;
    if (ok_after_resend_ == OkAfterResend::detect) resend_ok_wait_until_ = now + options_.ok_after_resend_wait;
    in_doubt_ = true;  // until the replay is acknowledged
    restart_deadline(now);
}

// Replies carry no checksum, so noise can change a requested number (a
// flipped bit turns a digit into another: "Resend: 1966" reads 5966 or 966).
// Acting on a wrong number inside the range below is harmless — Marlin
// refuses any line but last+1 and asks again for the right one — so a
// request from a little below the last acknowledged line (an ok may have
// been credited wrongly) up to the next unsent line is taken at its word.
// Anything else cannot come from a printer that works: it is noise unless
// the same number comes three times in a row (noise does not repeat itself),
// and only then does it fail the stream as outside the history. An error
// line that seems to agree is no evidence: noise can hit both the same way.
bool DeliveryEngine::in_plausible_range(long long n) const {
    return n >= lowest_plausible_request() && n <= highest_sent_ + 1;
}

long long DeliveryEngine::lowest_plausible_request() const {
    const long long slack = window_.limits().max_lines + kQuietProbes + 2;
    return std::max(1LL, last_acknowledged_n_ + 1 - slack);
}

bool DeliveryEngine::plausible_request(long long n, long long requested) {
    const long long lowest = lowest_plausible_request();
    if (in_plausible_range(n)) {
        implausible_request_.reset();
        implausible_repeats_ = 0;
        return true;
    }
    implausible_repeats_ = implausible_request_ == requested ? implausible_repeats_ + 1 : 1;
    implausible_request_ = requested;
    if (implausible_repeats_ >= kBelievedAfterRepeats) return true;
    if (events_.log) {
        events_.log("implausible resend request for " + std::to_string(requested) + " ignored (expected " +
                    std::to_string(lowest) + ".." + std::to_string(highest_sent_ + 1) + ")");
    }
    return false;
}

// Whether a resend from n can be answered exactly. Line 0 (the M110 that
// renumbered the stream) is replayed only while the renumbering is unproven:
// replayed later it would reset the printer's counter and lines would run twice.
bool DeliveryEngine::replayable(long long n) const {
    if (n == highest_sent_ + 1) return true;
    if (!history_.contains(n)) return false;
    return n != 0 || renumbered_from_.has_value() || history_.tag(0) != control;
}

// A line no classifier recognises while lines are in flight is most likely a
// garbled `ok`, `Resend:` or error: the credit count is in doubt, and a probe
// now (rather than after the quiet time) makes the printer say where it is.
void DeliveryEngine::on_garbled(std::string_view line, TimePoint now) {
    if (!active() || window_.lines_in_flight() == 0) return;
    if (line.starts_with("echo:") || line.starts_with("//")) return;  // chatter, not a reply
    credit_uncertain_ = true;
    become_doubtful(now);
    if (renumbered_from_) garbled_since_renumber_ = true;
    // Only what may have been an `ok…` (one of its first two letters
    // flipped) or a short resend request is worth a probe; a garbled
    // temperature report or error text is not.
    const bool maybe_ok = line.size() >= 2 && (line[0] == 'o' || line[1] == 'k');
    constexpr std::size_t longest_resend_line = 24;
    if (!maybe_ok && line.size() > longest_resend_line) return;
    // The probe may exceed the line window (a lost ok leaves it looking
    // full), never the printer's receive buffer.
    constexpr std::size_t probe_bytes = 16;
    // One more probe if the one in flight may be what was garbled.
    if (probes_in_flight() < 2 && window_.bytes_in_flight() + probe_bytes <= window_.limits().max_bytes) {
        send_probe(now, false, "garbled reply");
    }
}

// ---- time -----------------------------------------------------------------

void DeliveryEngine::on_tick(TimePoint now) {
    if (resend_ok_wait_until_ && now >= *resend_ok_wait_until_) {
        resend_ok_wait_until_.reset();
        expecting_resend_ok_ = AfterError::none;  // nothing came: the next ok is the replay's
        if (ok_after_resend_ == OkAfterResend::detect && ++resends_without_ok_ >= 3) {
            ok_after_resend_ = OkAfterResend::no;
            if (events_.log) events_.log("firmware sends no ok after resend");
        }
    }
    if (!active()) return;
    if (quiet_probe_at_ && now >= *quiet_probe_at_) {
        // Up to kQuietProbes probes, each after twice the previous wait (the
        // answer to a probe can be lost too); then only the deadline probes.
        quiet_probe_at_.reset();
        coalesce_budget_ = 0;  // silence: no stale request is on its way any more
        if (quiet_probes_ < kQuietProbes) {
            ++quiet_probes_;
            send_probe(now, false, "no acknowledgement for a while");
            quiet_probe_at_ = now + quiet_time() * (1 << quiet_probes_);
        }
    }
    if (deadline_ && now >= *deadline_) {
        if (failed_probes_ >= options_.max_failed_probes) {
            fail("printer unresponsive: no answer to " + std::to_string(failed_probes_) + " probes");
            return;
        }
        ++failed_probes_;
        send_probe(now, true);
    }
    pump(now);
}

std::optional<TimePoint> DeliveryEngine::next_wakeup() const {
    std::optional<TimePoint> earliest = resend_ok_wait_until_;
    for (const auto& t : {deadline_, quiet_probe_at_}) {
        if (t && active() && (!earliest || *t < *earliest)) earliest = t;
    }
    return earliest;
}

}  // namespace lamina::link

// MockEngine: pty serving, wire timing, byte faults and the log (see
// mock_engine.hpp). Everything runs on the io_context's thread except log(),
// which takes the log mutex.
#include "drivers/mock/mock_engine.hpp"

#include <poll.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include <asio/write.hpp>

#include "drivers/transport/pty_pair.hpp"

namespace lamina {

namespace {
constexpr double host_poll_s = 0.010;   // how often to look for the host opening the port
constexpr double boot_delay_s = 0.030;  // from open to "start" (real boards take ~1 s)

FirmwareConfig firmware_config(const MockOptions& options, const FaultSpec& faults) {
    FirmwareConfig config;
    config.rx_buffer_bytes = options.rx_buffer_bytes;
    config.command_ring = std::max(1, options.command_ring);
    config.planner_moves = std::max(1, options.planner_moves);
    config.advanced_ok = options.advanced_ok;
    config.report_interval_scale = options.speed_factor;
    config.faults = faults;
    return config;
}

bool is_line_end(char c) {
    return c == '\n' || c == '\r';
}

// A single-bit flip of `c` that creates no CR/LF, NUL or backspace (which
// Marlin would treat as structure rather than as a corrupted character).
char flipped(char c, FaultDice& dice) {
    const unsigned first = dice.pick(8);
    for (unsigned i = 0; i < 8; ++i) {
        const char out = static_cast<char>(c ^ (1 << ((first + i) % 8)));
        if (!is_line_end(out) && out != '\0' && out != '\b') return out;
    }
    return c;
}
}  // namespace

MockEngine::MockEngine(asio::io_context& io, MockOptions options)
    : io_(io),
      options_(std::move(options)),
      faults_(parse_fault_spec(options_.faults)),
      rx_dice_(faults_.seed, "rx"),
      tx_dice_(faults_.seed, "tx"),
      master_(io),
      timer_(io),
      host_timer_(io),
      start_(Clock::now()),
      byte_time_(10.0 / std::max(1u, options_.baud)),
      latency_(std::max(0.0, options_.added_latency_ms) / 1000.0),
      firmware_(firmware_config(options_, faults_),
                FirmwareEvents{[this](const std::string& line) { queue_reply(line); },
                               [this](const MockLogEntry& entry) { append_log(entry); },
                               [this] { vanish(); }}) {
    if (!(options_.speed_factor > 0) || !std::isfinite(options_.speed_factor))
        throw std::invalid_argument("mock printer: speed factor must be positive");
    if (options_.rx_buffer_bytes < 2)
        throw std::invalid_argument("mock printer: rx buffer must be at least 2 bytes");
    PtyPair pair = open_pty_pair();
    slave_path_ = pair.slave_path;
    pair.slave.reset();  // the master now reports a hang-up until the host opens the slave
    master_.assign(pair.master.release());
}

void MockEngine::begin() {
    watch_for_host();
}

double MockEngine::real_now() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

void MockEngine::stop() {
    if (stopped_) return;
    stopped_ = true;
    asio::error_code ignored;
    timer_.cancel();
    host_timer_.cancel();
    master_.cancel(ignored);
    master_.close(ignored);
}

void MockEngine::vanish() {
    // Called from inside the firmware model. Replies due before this moment
    // are written now; the port closes 20 ms later, so a host that reads
    // promptly has them before the hang-up (a pty discards unread input when
    // its master closes) and "the last acknowledged line" is well defined.
    vanishing_ = true;
    std::string due = write_pending_;
    write_pending_.clear();
    while (!replies_.empty() && replies_.front().due <= event_time_) {
        due += replies_.front().bytes;
        replies_.pop_front();
    }
    replies_.clear();
    if (!due.empty()) {
        [[maybe_unused]] ssize_t written = ::write(master_.native_handle(), due.data(), due.size());
    }
    timer_.cancel();
    host_timer_.cancel();
    host_timer_.expires_after(std::chrono::milliseconds(20));
    host_timer_.async_wait([self = shared_from_this()](asio::error_code) { self->stop(); });
}

void MockEngine::watch_for_host() {
    if (stopped_) return;
    pollfd probe{master_.native_handle(), 0, 0};
    if (::poll(&probe, 1, 0) >= 0 && !(probe.revents & POLLHUP)) return host_opened();
    host_timer_.expires_after(
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(host_poll_s)));
    host_timer_.async_wait([self = shared_from_this()](asio::error_code ec) {
        if (!ec) self->watch_for_host();
    });
}

void MockEngine::host_opened() {
    host_connected_ = true;
    boot_at_ = real_now() + boot_delay_s;
    read_more();
    schedule();
}

void MockEngine::host_closed() {
    host_connected_ = false;
    boot_at_ = -1;
    firmware_.power_off();
    wire_in_.clear();
    replies_.clear();
    write_pending_.clear();
    wire_line_.clear();
    wire_faults_.clear();
    wire_line_faulted_ = false;
    watch_for_host();
}

void MockEngine::read_more() {
    if (stopped_ || !host_connected_) return;
    master_.async_read_some(asio::buffer(read_buffer_), [self = shared_from_this()](
                                                            asio::error_code ec, std::size_t n) {
        if (self->stopped_ || ec == asio::error::operation_aborted) return;
        if (ec) return self->host_closed();  // EIO: the host closed the slave
        self->wire_in_.push_back(
            Chunk{self->real_now() + self->latency_, std::string(self->read_buffer_.data(), n)});
        self->tick();
        self->read_more();
    });
}

void MockEngine::tick() {
    if (stopped_ || vanishing_) return;
    const double now = real_now();
    event_time_ = now;
    if (boot_at_ >= 0 && now >= boot_at_) {
        boot_at_ = -1;
        firmware_.power_on(sim(now));
    }
    land_bytes(now);
    if (stopped_ || vanishing_) return;
    event_time_ = now;
    firmware_.run(sim(now));
    if (stopped_ || vanishing_) return;
    flush_replies(now);
    schedule();
    std::lock_guard lock(log_mutex_);
    stats_.planner_underruns = firmware_.planner_underruns();
    stats_.rx_overflow_bytes = firmware_.overflowed_bytes();
}

MockStats MockEngine::stats() const {
    std::lock_guard lock(log_mutex_);
    return stats_;
}

void MockEngine::schedule() {
    if (stopped_ || vanishing_) return;
    constexpr double never = std::numeric_limits<double>::infinity();
    double wake = never;
    if (boot_at_ >= 0) wake = boot_at_;
    if (!wire_in_.empty()) wake = std::min(wake, next_line_end_landing());
    if (!replies_.empty()) wake = std::min(wake, replies_.front().due);
    const double firmware_wake = firmware_.next_wake();
    if (std::isfinite(firmware_wake)) wake = std::min(wake, firmware_wake / options_.speed_factor);
    if (!std::isfinite(wake)) return;
    timer_.expires_at(
        start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wake)));
    timer_.async_wait([self = shared_from_this()](asio::error_code ec) {
        if (!ec) self->tick();
    });
}

// Waking for every byte would cost more than the byte takes at 250000 baud.
// Bytes are landed with their exact times whenever the engine wakes; it only
// has to wake when a line is complete (or after a bounded run of bytes).
double MockEngine::next_line_end_landing() const {
    double t = last_landing_;
    std::size_t scanned = 0;
    for (const Chunk& chunk : wire_in_) {
        for (std::size_t i = chunk.offset; i < chunk.bytes.size(); ++i) {
            t = std::max(t, chunk.arrival) + byte_time_;
            if (is_line_end(chunk.bytes[i]) || ++scanned >= 256) return t;
        }
    }
    return t;
}

void MockEngine::land_bytes(double now) {
    while (!wire_in_.empty() && !stopped_ && !vanishing_) {
        Chunk& chunk = wire_in_.front();
        const double when = std::max(last_landing_, chunk.arrival) + byte_time_;
        if (when > now) return;
        last_landing_ = when;
        const char c = chunk.bytes[chunk.offset++];
        if (chunk.offset == chunk.bytes.size()) wire_in_.pop_front();
        land_byte(c, when);
    }
}

void MockEngine::land_byte(char c, double when) {
    event_time_ = when;
    const double t = sim(when);
    auto deliver = [&](char byte) {
        firmware_.run(t);
        if (!stopped_ && !vanishing_) firmware_.receive(byte, t);
    };
    if (is_line_end(c)) {
        deliver(c);
        if (!wire_faults_.empty()) {
            const long long at = !wire_line_.empty() && wire_line_[0] == 'N'
                                     ? std::strtoll(wire_line_.c_str() + 1, nullptr, 10)
                                     : firmware_.last_line_number() + 1;
            for (const char* name : wire_faults_)
                append_log(MockLogEntry{std::nullopt, "", t, name, at});
        }
        wire_faults_.clear();
        wire_line_.clear();
        wire_line_faulted_ = false;
        return;
    }
    if (wire_line_.size() < 128) wire_line_.push_back(c);
    // Never the first byte: a line whose leading N is lost or changed is an
    // unnumbered command to Marlin, executed unchecked — no host could
    // recover that, so the oracle would be wrong rather than the link.
    if (!wire_line_faulted_ && wire_line_.size() > 1) {
        if (rx_dice_.chance(faults_.rx_drop)) {
            note_wire_fault("rx_drop");
            return;
        }
        if (rx_dice_.chance(faults_.rx_flip)) {
            note_wire_fault("rx_flip");
            return deliver(flipped(c, rx_dice_));
        }
        if (rx_dice_.chance(faults_.rx_insert)) {
            note_wire_fault("rx_insert");
            deliver(c);
            return deliver(static_cast<char>('!' + rx_dice_.pick(94)));
        }
    }
    deliver(c);
}

void MockEngine::note_wire_fault(const char* name) {
    wire_line_faulted_ = true;
    wire_faults_.push_back(name);
}

void MockEngine::queue_reply(const std::string& line) {
    if (stopped_ || vanishing_ || !host_connected_) return;
    std::string bytes = line + "\n";
    bool flipped_any = false;
    for (char& c : bytes) {
        if (is_line_end(c) || !tx_dice_.chance(faults_.tx_flip)) continue;
        c = flipped(c, tx_dice_);
        flipped_any = true;
    }
    if (flipped_any)
        append_log(MockLogEntry{std::nullopt, "", sim(event_time_), "tx_flip",
                                firmware_.last_line_number()});
    const double start = std::max(event_time_ + latency_, reply_clock_);
    reply_clock_ = start + static_cast<double>(bytes.size()) * byte_time_;
    replies_.push_back(Outgoing{reply_clock_, std::move(bytes)});
}

void MockEngine::flush_replies(double now) {
    while (!replies_.empty() && replies_.front().due <= now) {
        write_pending_ += replies_.front().bytes;
        replies_.pop_front();
    }
    if (writing_ || write_pending_.empty() || stopped_ || vanishing_) return;
    write_buffer_.swap(write_pending_);
    write_pending_.clear();
    writing_ = true;
    asio::async_write(master_, asio::buffer(write_buffer_),
                      [self = shared_from_this()](asio::error_code ec, std::size_t) {
                          self->writing_ = false;
                          self->write_buffer_.clear();
                          if (ec || self->stopped_) return;
                          self->flush_replies(self->real_now());
                      });
}

void MockEngine::append_log(const MockLogEntry& entry) {
    {
        std::lock_guard lock(log_mutex_);
        log_.push_back(entry);
        if (entry.is_fault())
            ++stats_.faults_logged;
        else
            ++stats_.commands_executed;
    }
    if (log_callback_) log_callback_(entry);
}

std::vector<MockLogEntry> MockEngine::log() const {
    std::lock_guard lock(log_mutex_);
    return log_;
}

void MockEngine::on_log(std::function<void(const MockLogEntry&)> callback) {
    log_callback_ = std::move(callback);
}

}  // namespace lamina

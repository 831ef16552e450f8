// LinkHarness (see link_harness.hpp). The link's io_context runs on the
// harness's thread; the recording transport wraps the real serial transport.
#include "tests/drivers/integration/support/link_harness.hpp"

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <utility>

#include "drivers/transport/serial_port.hpp"

namespace lamina::testing {

namespace {

// Forwards to the real transport and records what the link writes.
class RecordingTransport : public Transport {
public:
    RecordingTransport(std::unique_ptr<Transport> inner, std::function<void(std::string&, bool)> record)
        : inner_(std::move(inner)), record_(std::move(record)) {}
    void start(BytesHandler on_bytes, ClosedHandler on_closed) override {
        inner_->start(std::move(on_bytes), std::move(on_closed));
    }
    void write(std::string bytes) override {
        record_(bytes, false);
        inner_->write(std::move(bytes));
    }
    void write_urgent(std::string bytes) override {
        record_(bytes, true);
        inner_->write_urgent(std::move(bytes));
    }
    std::size_t pending_bytes() const override { return inner_->pending_bytes(); }
    void close() override { inner_->close(); }
    bool is_open() const override { return inner_->is_open(); }
    std::string describe() const override { return inner_->describe(); }

private:
    std::unique_ptr<Transport> inner_;
    std::function<void(std::string&, bool)> record_;
};

bool starts_with_number(const std::string& bytes, long long n) {
    std::string prefix = "N";
    prefix += std::to_string(n);
    prefix += ' ';
    return bytes.rfind(prefix, 0) == 0;
}

}  // namespace

LinkHarness::LinkHarness(MockOptions mock_options, link::LinkOptions link_options)
    : mock_(std::move(mock_options)), work_(asio::make_work_guard(io_)) {
    mock_.start();
    link::LinkCallbacks callbacks;
    callbacks.reply_line = [this](const std::string& line) {
        std::lock_guard lock(mutex_);
        replies_.push_back({Clock::now(), line, false});
    };
    if (std::getenv("LAMINA_LINK_DEBUG")) {  // the link's own log on stderr, for debugging a test
        const auto t0 = Clock::now();
        callbacks.log = [t0](const std::string& message) {
            const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
            std::fprintf(stderr, "link %8.1f ms: %s\n", ms, message.c_str());
        };
    }
    link_ = std::make_unique<link::PrinterLink>(io_, std::move(link_options), std::move(callbacks));
    thread_ = std::thread([this] { io_.run(); });
}

LinkHarness::~LinkHarness() {
    std::promise<void> done;
    asio::post(io_, [&] {
        link_.reset();
        done.set_value();
    });
    done.get_future().wait();
    work_.reset();
    io_.stop();
    thread_.join();
    mock_.stop();
}

void LinkHarness::on_link_thread(const std::function<void(link::PrinterLink&)>& f) {
    std::promise<void> done;
    asio::post(io_, [&] {
        f(*link_);
        done.set_value();
    });
    done.get_future().wait();
}

std::string LinkHarness::connect(std::chrono::milliseconds timeout) {
    auto result = std::make_shared<std::promise<std::string>>();
    std::future<std::string> future = result->get_future();
    asio::post(io_, [this, result] {
        try {
            auto serial = open_serial_port(io_, SerialOptions{mock_.pty_path(), 115200, DtrPolicy::keep});
            auto recording = std::make_unique<RecordingTransport>(
                std::move(serial), [this](std::string& bytes, bool urgent) {
                    std::lock_guard lock(mutex_);
                    if (job_running_ && !urgent && !fault_.done && starts_with_number(bytes, fault_.corrupt_line_n)) {
                        job_writes_.push_back({Clock::now(), bytes, urgent});
                        writes_.push_back({Clock::now(), bytes, urgent});
                        fault_.done = true;
                        bytes[bytes.size() / 2] ^= 0x01;  // one flipped bit mid-line
                        return;
                    }
                    writes_.push_back({Clock::now(), bytes, urgent});
                    if (job_running_) job_writes_.push_back({Clock::now(), bytes, urgent});
                });
            link_->connect(std::move(recording), [result](const std::string& error) { result->set_value(error); });
        } catch (const std::exception& error) {
            result->set_value(error.what());
        }
    });
    if (future.wait_for(timeout) != std::future_status::ready) return "test timeout while connecting";
    return future.get();
}

void LinkHarness::start_stream(const std::vector<std::string>& lines) {
    stream_done_ = {};
    std::promise<void> started;
    asio::post(io_, [&] {
        source_ = std::make_unique<link::VectorLineSource>(lines);
        {
            std::lock_guard lock(mutex_);
            job_running_ = true;
        }
        link_->stream(*source_, [this](const std::optional<link::StreamFailure>& failure) {
            stream_done_.set_value(failure);
        });
        started.set_value();
    });
    started.get_future().wait();
}

std::optional<link::StreamFailure> LinkHarness::wait_stream(std::chrono::milliseconds timeout) {
    auto future = stream_done_.get_future();
    if (future.wait_for(timeout) != std::future_status::ready) {
        return link::StreamFailure{"test timeout", -1, 0};
    }
    return future.get();
}

std::optional<link::StreamFailure> LinkHarness::stream(const std::vector<std::string>& lines,
                                                      std::chrono::milliseconds timeout) {
    start_stream(lines);
    return wait_stream(timeout);
}

std::vector<WireRecord> LinkHarness::writes() const {
    std::lock_guard lock(mutex_);
    return writes_;
}

std::vector<WireRecord> LinkHarness::replies() const {
    std::lock_guard lock(mutex_);
    return replies_;
}

std::string LinkHarness::recent_traffic(std::size_t count) const {
    std::vector<std::pair<Clock::time_point, std::string>> lines;
    {
        std::lock_guard lock(mutex_);
        const std::size_t w0 = writes_.size() > count ? writes_.size() - count : 0;
        const std::size_t r0 = replies_.size() > count ? replies_.size() - count : 0;
        for (std::size_t i = w0; i < writes_.size(); ++i) lines.emplace_back(writes_[i].at, "> " + writes_[i].bytes);
        for (std::size_t i = r0; i < replies_.size(); ++i) lines.emplace_back(replies_[i].at, "< " + replies_[i].bytes + "\n");
    }
    std::stable_sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string text;
    const auto t0 = lines.empty() ? Clock::time_point{} : lines.front().first;
    for (const auto& [at, line] : lines) {
        text += std::to_string(std::chrono::duration_cast<std::chrono::microseconds>(at - t0).count()) + " us " + line;
    }
    const std::vector<MockLogEntry> log = mock_.log();
    const std::size_t l0 = log.size() > count ? log.size() - count : 0;
    text += "mock log:\n";
    for (std::size_t i = l0; i < log.size(); ++i) {
        const MockLogEntry& e = log[i];
        text += e.is_fault() ? "! " + e.fault + " at " + std::to_string(e.at) + "\n"
                             : "  N" + (e.n ? std::to_string(*e.n) : std::string("-")) + " " + e.cmd + "\n";
    }
    return text;
}

int LinkHarness::job_writes_of(long long n) const {
    std::lock_guard lock(mutex_);
    int count = 0;
    for (const WireRecord& w : job_writes_) count += starts_with_number(w.bytes, n) ? 1 : 0;
    return count;
}

void LinkHarness::corrupt_first_write_of(long long n) {
    std::lock_guard lock(mutex_);
    fault_ = {n, false};
}

std::vector<MockLogEntry> LinkHarness::executed_job() const {
    const std::vector<MockLogEntry> executed = mock_.executed();
    std::size_t start = 0;
    for (std::size_t i = 0; i < executed.size(); ++i) {
        if (executed[i].cmd == "M110 N0") start = i + 1;
    }
    return {executed.begin() + static_cast<long>(start), executed.end()};
}

std::vector<std::string> short_moves(int count) {
    std::vector<std::string> lines;
    lines.reserve(static_cast<std::size_t>(count));
    for (int i = 1; i <= count; ++i) {
        lines.push_back("G1 X" + std::to_string(i % 100) + "." + std::to_string(i % 7) + " Y" +
                        std::to_string(i % 50) + " F9000");
    }
    return lines;
}

std::string check_executed_exactly_once(const std::vector<MockLogEntry>& executed,
                                        const std::vector<std::string>& program) {
    std::size_t next_program_line = 0;
    std::optional<long long> previous_n;
    for (const MockLogEntry& entry : executed) {
        if (!entry.n) return "unnumbered command executed: " + entry.cmd;
        if (previous_n && *entry.n != *previous_n + 1) {
            return "N" + std::to_string(*entry.n) + " executed after N" + std::to_string(*previous_n);
        }
        previous_n = entry.n;
        if (entry.cmd == "M105" || entry.cmd == "M114") continue;  // the link's probes and barriers
        if (next_program_line >= program.size()) return "extra command executed: " + entry.cmd;
        if (entry.cmd != program[next_program_line]) {
            return "line " + std::to_string(next_program_line + 1) + " executed as '" + entry.cmd + "', sent '" +
                   program[next_program_line] + "'";
        }
        ++next_program_line;
    }
    if (next_program_line != program.size()) {
        return "only " + std::to_string(next_program_line) + " of " + std::to_string(program.size()) +
               " lines executed";
    }
    return "";
}

}  // namespace lamina::testing

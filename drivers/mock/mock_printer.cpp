// MockPrinter (the public face of MockEngine), MockPrinterThread (a mock on
// its own io_context thread, for tests) and the JSON-lines log format.
#include "drivers/mock/mock_printer.hpp"

#include <cstdio>
#include <future>

#include <asio/post.hpp>
#include <nlohmann/json.hpp>

#include "drivers/mock/mock_engine.hpp"

namespace lamina {

std::string to_json_line(const MockLogEntry& entry) {
    nlohmann::ordered_json line;
    if (entry.is_fault()) {
        line["fault"] = entry.fault;
        line["at"] = entry.at;
    } else {
        line["n"] = entry.n ? nlohmann::ordered_json(*entry.n) : nlohmann::ordered_json(nullptr);
        line["cmd"] = entry.cmd;
        // Milliseconds are what the simulation resolves; keep the line short.
        line["t"] = std::round(entry.t * 1000.0) / 1000.0;
    }
    // `{"n": 17, "cmd": "G1 X10", "t": 1.234}`: a space after ':' and ','.
    std::string compact = line.dump();
    std::string out;
    out.reserve(compact.size() + 8);
    bool in_string = false;
    for (std::size_t i = 0; i < compact.size(); ++i) {
        const char c = compact[i];
        out.push_back(c);
        if (c == '"' && (i == 0 || compact[i - 1] != '\\')) in_string = !in_string;
        if (!in_string && (c == ':' || c == ',')) out.push_back(' ');
    }
    return out;
}

MockPrinter::MockPrinter(asio::io_context& io, MockOptions options)
    : engine_(std::make_shared<MockEngine>(io, std::move(options))) {
    engine_->begin();
}

MockPrinter::~MockPrinter() {
    engine_->stop();
}

const std::string& MockPrinter::pty_path() const {
    return engine_->pty_path();
}
std::vector<MockLogEntry> MockPrinter::log() const {
    return engine_->log();
}

void MockPrinter::write_log_jsonl(std::ostream& out) const {
    for (const MockLogEntry& entry : engine_->log()) out << to_json_line(entry) << "\n";
}

void MockPrinter::on_log(std::function<void(const MockLogEntry&)> callback) {
    engine_->on_log(std::move(callback));
}
void MockPrinter::stop() {
    engine_->stop();
}
MockStats MockPrinter::stats() const {
    return engine_->stats();
}

MockPrinterThread::MockPrinterThread(MockOptions options) : options_(std::move(options)) {}

MockPrinterThread::~MockPrinterThread() {
    stop();
}

void MockPrinterThread::start() {
    if (printer_) return;
    printer_ = std::make_unique<MockPrinter>(io_, options_);
    thread_ = std::thread([this] { io_.run(); });
}

const std::string& MockPrinterThread::pty_path() const {
    static const std::string none;
    return printer_ ? printer_->pty_path() : none;
}

void MockPrinterThread::stop() {
    if (!thread_.joinable()) return;
    asio::post(io_, [this] {
        printer_->stop();
        io_.stop();
    });
    thread_.join();
}

std::vector<MockLogEntry> MockPrinterThread::log() const {
    return printer_ ? printer_->log() : std::vector<MockLogEntry>{};
}

std::vector<MockLogEntry> MockPrinterThread::executed() const {
    std::vector<MockLogEntry> commands;
    for (MockLogEntry& entry : log())
        if (!entry.is_fault()) commands.push_back(std::move(entry));
    return commands;
}

MockStats MockPrinterThread::stats() const {
    return printer_ ? printer_->stats() : MockStats{};
}

bool MockPrinterThread::wait_until(
    const std::function<bool(const std::vector<MockLogEntry>&)>& done,
    std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        if (done(log())) return true;
        if (std::chrono::steady_clock::now() >= deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

}  // namespace lamina

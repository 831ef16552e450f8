// See engine_harness.hpp.
#include "tests/drivers/link/support/engine_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace lamina::link::engine_test {

std::optional<std::string> ListSource::next() {
    if (lines_.empty()) return std::nullopt;
    std::string line = lines_.front();
    lines_.pop_front();
    return line;
}

std::vector<std::string> moves(int count) {
    std::vector<std::string> lines;
    for (int i = 1; i <= count; ++i) lines.push_back("G1 X" + std::to_string(i));
    return lines;
}

EngineOptions window_of(int lines) {
    EngineOptions options;
    options.flow.max_lines = lines;
    options.flow.max_bytes = 1000;
    return options;
}

Harness::Harness(EngineOptions options) : engine(options, events()) {}

EngineEvents Harness::events() {
    EngineEvents e;
    e.write = [this](std::string bytes) { wire.push_back(std::move(bytes)); };
    e.write_urgent = [this](std::string bytes) { urgent.push_back(std::move(bytes)); };
    e.failed = [this](const StreamFailure& f) { failure = f; };
    e.resend = [this](long long n) { resends.push_back(n); };
    e.temperatures = [this](const Temperatures&) { ++temperature_reports; };
    e.printer_reset = [this] { ++resets; };
    return e;
}

void Harness::answer_confirmation() {
    ASSERT_EQ(engine.state(), StreamState::draining);
    ASSERT_NE(wire.back().find(" M114*"), std::string::npos) << wire.back();
    reply("X:0.00 Y:0.00 Z:0.00 E:0.00 Count X:0 Y:0 Z:0");
    reply("ok");
}

void Harness::advance(Duration d) {
    now += d;
    engine.on_tick(now);
}

int Harness::times_sent(long long n) const {
    std::string prefix = "N";
    prefix += std::to_string(n);
    prefix += ' ';
    return static_cast<int>(
        std::count_if(wire.begin(), wire.end(), [&](const std::string& w) { return w.rfind(prefix, 0) == 0; }));
}

std::vector<std::string> Harness::sent_since(std::size_t index) const {
    return {wire.begin() + static_cast<long>(index), wire.end()};
}

}  // namespace lamina::link::engine_test

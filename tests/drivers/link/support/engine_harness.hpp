// What the delivery engine tests share: a line source fed by the test, a
// harness that drives a DeliveryEngine with replies as strings and a fake
// clock and records what went over the wire, and small option builders.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/link/delivery_engine.hpp"

namespace lamina::link::engine_test {

// Lines handed to the engine in order; `closed` says no more will come.
class ListSource : public LineSource {
public:
    explicit ListSource(std::vector<std::string> lines) : lines_(lines.begin(), lines.end()) {}
    std::optional<std::string> next() override;
    bool exhausted() const override { return lines_.empty() && closed; }
    void add(std::string line) { lines_.push_back(std::move(line)); }
    bool closed = true;

private:
    std::deque<std::string> lines_;
};

// "G1 X1" … "G1 X<count>".
std::vector<std::string> moves(int count);

// A window of `lines` lines whose byte limit never matters.
EngineOptions window_of(int lines);

struct Harness {
    explicit Harness(EngineOptions options = {});

    EngineEvents events();
    void reply(std::string_view line) { engine.on_line(line, now); }
    // After a fault the stream ends only once the printer answers an M114
    // barrier sent after every line: its position report proves them all.
    void answer_confirmation();
    void advance(Duration d);
    // How often the line numbered n went over the wire.
    int times_sent(long long n) const;
    std::vector<std::string> sent_since(std::size_t index) const;

    TimePoint now{};
    std::vector<std::string> wire, urgent;
    std::vector<long long> resends;
    std::optional<StreamFailure> failure;
    int temperature_reports = 0;
    int resets = 0;
    DeliveryEngine engine;
};

}  // namespace lamina::link::engine_test

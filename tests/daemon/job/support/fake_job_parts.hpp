// Fakes for the job manager's three collaborators: a layer source that makes
// numbered layers (and can fail at one), a planner that holds `ahead` layers
// back like the skins need, and a printer channel with a window that
// acknowledges only when the test says so.
#pragma once

#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "daemon/job/layer_source.hpp"
#include "daemon/job/printer_channel.hpp"

namespace lamina::testing {

class FakeLayerSource : public LayerSource {
public:
    FakeLayerSource(std::size_t count, int fail_at = -1) : count_(count), fail_at_(fail_at) {}
    std::size_t layer_count() const override { return count_; }
    double layer_z(std::size_t index) const override { return 0.1 + 0.2 * static_cast<double>(index); }
    Layer slice(std::size_t index) override {
        if (static_cast<int>(index) == fail_at_) throw InputError("body 'b' face 3: degenerate surface");
        Layer layer;
        layer.z = layer_z(index);
        return layer;
    }

private:
    std::size_t count_;
    int fail_at_;
};

// Layer i's G-code is "; layer i" then `lines_per_layer` moves "G1 X<j> Z<z>".
class FakePlanner : public GcodePlanner {
public:
    FakePlanner(int ahead, int lines_per_layer) : ahead_(ahead), lines_per_layer_(lines_per_layer) {}
    std::vector<std::string> start_gcode() override { return {"; start", "M140 S60", "G28"}; }
    std::vector<std::string> push_layer(Layer layer) override {
        held_.push_back(layer.z);
        if (static_cast<int>(held_.size()) <= ahead_) return {};
        std::vector<std::string> out = layer_lines(held_.front());
        held_.pop_front();
        return out;
    }
    std::vector<std::string> finish() override {
        std::vector<std::string> out;
        for (double z : held_) {
            auto more = layer_lines(z);
            out.insert(out.end(), more.begin(), more.end());
        }
        held_.clear();
        out.push_back("M104 S0");
        return out;
    }
    int layers_needed_ahead() const override { return ahead_; }

    static std::vector<std::string> expected_program(std::size_t layers, int lines_per_layer);

private:
    std::vector<std::string> layer_lines(double z) const {
        std::vector<std::string> out{"; layer"};
        for (int j = 0; j < lines_per_layer_; ++j)
            out.push_back("G1 X" + std::to_string(j) + " Z" + std::to_string(z));
        return out;
    }
    int ahead_;
    int lines_per_layer_;
    std::deque<double> held_;
};

inline std::vector<std::string> FakePlanner::expected_program(std::size_t layers, int lines_per_layer) {
    std::vector<std::string> out{"M140 S60", "G28"};
    for (std::size_t i = 0; i < layers; ++i)
        for (int j = 0; j < lines_per_layer; ++j)
            out.push_back("G1 X" + std::to_string(j) + " Z" + std::to_string(0.1 + 0.2 * static_cast<double>(i)));
    out.push_back("M104 S0");
    return out;
}

class FakeChannel : public PrinterChannel {
public:
    explicit FakeChannel(std::size_t window) : window_(window) {}
    bool ready() const override { return ready_; }
    std::size_t room() const override { return in_flight_ < window_ ? window_ - in_flight_ : 0; }
    void send(std::string line) override {
        sent.push_back(std::move(line));
        ++in_flight_;
    }
    void emergency_stop() override { emergency_stops++; }

    // Acknowledges the oldest line in flight; false when none is.
    bool acknowledge() {
        if (in_flight_ == 0) return false;
        --in_flight_;
        if (on_ack) on_ack();
        return true;
    }
    std::size_t in_flight() const { return in_flight_; }

    std::vector<std::string> sent;
    int emergency_stops = 0;
    bool ready_ = true;
    std::function<void()> on_ack;

private:
    std::size_t window_;
    std::size_t in_flight_ = 0;
};

}  // namespace lamina::testing

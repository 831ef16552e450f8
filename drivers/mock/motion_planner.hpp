// The mock printer's motion model: Marlin's planner as a queue of at most
// BLOCK_BUFFER_SIZE moves executed one after another, each taking
// distance / feed rate (constant speed: no acceleration ramps). Tracks the
// position with G90/G91 (XYZ) and M82/M83 (E) modes and G92. Times are the
// mock's simulated seconds. Pure code, driven by the firmware model.
#pragma once

#include <deque>
#include <string>

namespace lamina {

struct AxisPosition {
    double x = 0, y = 0, z = 0, e = 0;
};

// The words of one G-code command: letter → value, e.g. X10 F1200.
struct GcodeWords {
    bool has(char letter) const;
    double get(char letter, double fallback) const;
    double values[26] = {};
    bool present[26] = {};
};
GcodeWords parse_words(const std::string& command);  // skips the command word itself

class MotionPlanner {
  public:
    explicit MotionPlanner(int capacity);

    // Drops finished moves; call with the current time before asking.
    void advance(double now);
    bool full() const { return static_cast<int>(end_times_.size()) >= capacity_; }
    bool empty() const { return end_times_.empty(); }
    int moves_free() const { return capacity_ - static_cast<int>(end_times_.size()); }
    // When the oldest queued move ends (a slot frees), and when all end.
    double next_slot_time() const;
    double drain_time() const;

    // G0/G1: queues the move (the planner must not be full) and returns its
    // duration in simulated seconds; zero-length moves are not queued.
    double add_move(const GcodeWords& words, double now);
    void set_position(const GcodeWords& words);  // G92
    void home();                                 // G28: all axes to 0
    // The next gap is intended (M400, G4, M109…): not counted as an underrun.
    void expect_pause() { any_move_ = false; }
    void set_absolute_xyz(bool absolute) { absolute_xyz_ = absolute; }
    void set_absolute_e(bool absolute) { absolute_e_ = absolute; }
    const AxisPosition& position() const { return position_; }
    double feed_rate_mm_per_min() const { return feed_rate_; }

    // Times the planner ran dry between two moves with the printer still busy
    // receiving: a starved planner means a pause in the print.
    long long underruns() const { return underruns_; }

  private:
    int capacity_;
    std::deque<double> end_times_;
    double last_end_ = 0;
    bool any_move_ = false;
    long long underruns_ = 0;
    AxisPosition position_;
    double feed_rate_ = 1200;  // Marlin's default 20 mm/s
    bool absolute_xyz_ = true;
    bool absolute_e_ = true;
};

}  // namespace lamina

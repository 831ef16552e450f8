// How far ahead of the printer the slicing worker may run, in layers
// ("ahead" = highest sliced layer index − index of the layer being sent).
// Three places hold layers past the one being sent: the planner keeps
// `planner_hold` layers for the skins (PrintJob::layers_needed_ahead(), the
// profile's top_layers), the worker holds one more while it waits for room,
// and the look-ahead queue holds the rest. The queue needs room for at least
// one layer, so the depth actually used is
//
//     effective = max(lookahead_layers, planner_hold + 2)
//
// and the queue's capacity is effective − planner_hold − 1. Pure value code.
#pragma once

#include <algorithm>
#include <cstddef>

namespace lamina {

struct LookaheadBudget {
    int configured = 4;    // lookahead_layers from lamina.json
    int planner_hold = 0;  // layers the planner keeps back (skins)

    int effective() const { return std::max(configured, planner_hold + 2); }
    std::size_t queue_capacity() const { return static_cast<std::size_t>(effective() - planner_hold - 1); }
};

}  // namespace lamina

// The CPU time the calling thread has used, for the comparison's per-layer
// timings: the machine the report is generated on is shared, so wall-clock
// time per layer says more about the other users than about the slicer. A
// thread's CPU time is what one core spent on this layer, whoever else runs.
#pragma once

#include <ctime>

namespace lamina::compare {

// Milliseconds of CPU time used by the calling thread so far.
inline double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

}  // namespace lamina::compare

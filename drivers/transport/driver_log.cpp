// The drivers' diagnostic sink (see driver_log.hpp).
#include "drivers/transport/driver_log.hpp"

#include <iostream>
#include <mutex>
#include <utility>

namespace lamina {

namespace {
std::mutex& sink_mutex() {
    static std::mutex m;
    return m;
}
DriverLogSink& current_sink() {
    static DriverLogSink sink;
    return sink;
}
}  // namespace

DriverLogSink set_driver_log_sink(DriverLogSink sink) {
    std::lock_guard lock(sink_mutex());
    return std::exchange(current_sink(), std::move(sink));
}

void driver_log(const std::string& line) {
    std::lock_guard lock(sink_mutex());
    if (current_sink()) {
        current_sink()(line);
    } else {
        std::cerr << "lamina drivers: " << line << "\n";
    }
}

}  // namespace lamina

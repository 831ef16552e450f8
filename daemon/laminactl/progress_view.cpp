// See progress_view.hpp.
#include "daemon/laminactl/progress_view.hpp"

#include <cmath>
#include <cstdio>

namespace lamina::ctl {

using nlohmann::json;

std::string ProgressView::duration(double seconds) {
    if (!(seconds >= 0)) return "--:--";
    long total = std::lround(seconds);
    char text[32];
    if (total >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
    else std::snprintf(text, sizeof text, "%02ld:%02ld", total / 60, total % 60);
    return text;
}

namespace {
long long layer_shown(const json& s) { return s.value("layer_printing", -1LL) + 1; }
// The state, or "loading" while the daemon still loads the job's model.
std::string state_shown(const json& s) {
    return s.value("loading", false) ? std::string("loading") : s.value("state", std::string("?"));
}
}  // namespace

std::string ProgressView::bar_line(const json& s, int width) {
    double progress = s.value("progress", 0.0);
    int filled = static_cast<int>(std::lround(progress * width));
    std::string bar(1, '[');
    bar.append(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    bar.push_back(']');
    char text[256];
    json remaining = s.value("remaining_s", json());
    std::snprintf(text, sizeof text, " %3.0f%% layer %lld/%lld (sliced %lld) %s elapsed, %s left, %lld resends, %s",
                  progress * 100, layer_shown(s), s.value("total_layers", 0LL), s.value("layers_sliced", 0LL),
                  duration(s.value("elapsed_s", 0.0)).c_str(),
                  remaining.is_number() ? duration(remaining.get<double>()).c_str() : "--:--",
                  s.value("resends", 0LL), state_shown(s).c_str());
    return bar + text;
}

std::string ProgressView::plain_line(const json& s) {
    char text[256];
    std::snprintf(text, sizeof text, "%s: layer %lld/%lld, sliced %lld, %lld lines acknowledged, %lld resends",
                  state_shown(s).c_str(), layer_shown(s), s.value("total_layers", 0LL),
                  s.value("layers_sliced", 0LL), s.value("lines_acknowledged", 0LL), s.value("resends", 0LL));
    return text;
}

void ProgressView::show(const json& status) {
    if (terminal_) {
        out_ << "\r\033[K" << bar_line(status, 30) << std::flush;
        drew_ = true;
        return;
    }
    // Plain: a line when the layer or the state changes (not the counters).
    std::string key = state_shown(status) + "/" + std::to_string(layer_shown(status));
    if (key == last_plain_) return;
    last_plain_ = key;
    out_ << plain_line(status) << "\n" << std::flush;
}

void ProgressView::summary(const json& s) {
    if (terminal_ && drew_) out_ << "\n";
    out_ << s.value("state", std::string("?")) << ": " << s.value("file", std::string()) << ", "
         << layer_shown(s) << "/" << s.value("total_layers", 0LL) << " layers, " << s.value("lines_sent", 0LL)
         << " lines sent, " << s.value("lines_acknowledged", 0LL) << " acknowledged, " << s.value("resends", 0LL)
         << " resends, " << duration(s.value("elapsed_s", 0.0));
    std::string error = s.value("last_error", std::string());
    if (!error.empty()) out_ << " (" << error << ")";
    out_ << "\n" << std::flush;
}

}  // namespace lamina::ctl

// How `laminactl … --watch` and `laminactl watch` show a job: on a terminal
// one live line redrawn in place (a bar, layer printed / sliced / total,
// percent, elapsed and remaining time, resends); otherwise plain lines, one
// per layer and per state change, for logs and pipes. Then a summary.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

namespace lamina::ctl {

class ProgressView {
public:
    ProgressView(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}

    // Shows a job.status result (or notify.job params).
    void show(const nlohmann::json& status);
    // After the job ended: "done: 100 layers, 23456 lines, 0 resends, 2 min 3 s".
    void summary(const nlohmann::json& status);

    static std::string duration(double seconds);
    static std::string bar_line(const nlohmann::json& status, int width);
    static std::string plain_line(const nlohmann::json& status);

private:
    std::ostream& out_;
    bool terminal_;
    std::string last_plain_;
    bool drew_ = false;
};

}  // namespace lamina::ctl

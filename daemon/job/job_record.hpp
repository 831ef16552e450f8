// What is kept about a job after it ends, and while it runs: which file and
// profile, how far it got (layer and line), and why it stopped. Written to
// the state directory atomically on every state change and every layer, so a
// daemon that is killed mid-print finds, on restart, the job as it was and
// marks it "interrupted" (recover_interrupted). Event-loop thread only.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "daemon/job/job_state.hpp"

namespace lamina {

struct JobRecord {
    long long id = 0;
    std::string file;
    std::string profile;
    JobState state = JobState::idle;
    int layer_printing = -1;       // the layer whose lines are being sent (−1: start G-code)
    std::size_t layers_sliced = 0;
    std::size_t total_layers = 0;
    long long lines_sent = 0;
    long long lines_acknowledged = 0;
    long long resends = 0;
    double started_at = 0;         // Unix time
    double ended_at = 0;           // 0 while running
    std::string last_error;        // why it failed or was cancelled ("printer reset", …)
};

nlohmann::json to_json(const JobRecord& record);
// Throws std::runtime_error naming the field for a record that does not parse.
JobRecord job_record_from_json(const nlohmann::json& value);

class JobRecordStore {
public:
    explicit JobRecordStore(std::string state_dir);

    // Atomically replaces <state_dir>/last-job.json.
    void save(const JobRecord& record) const;
    std::optional<JobRecord> load() const;
    // A record still in a running state means the daemon died during the job:
    // it becomes failed with "interrupted: …" (saved back) and is returned.
    std::optional<JobRecord> recover_interrupted() const;
    std::string path() const;

private:
    std::string state_dir_;
};

}  // namespace lamina

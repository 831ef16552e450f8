// See job_record.hpp.
#include "daemon/job/job_record.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "daemon/common/file_io.hpp"
#include "daemon/common/log.hpp"

namespace lamina {

using nlohmann::json;

json to_json(const JobRecord& r) {
    return json{{"id", r.id},
                {"file", r.file},
                {"profile", r.profile},
                {"state", to_string(r.state)},
                {"layer_printing", r.layer_printing},
                {"layers_sliced", r.layers_sliced},
                {"total_layers", r.total_layers},
                {"lines_sent", r.lines_sent},
                {"lines_acknowledged", r.lines_acknowledged},
                {"resends", r.resends},
                {"started_at", r.started_at},
                {"ended_at", r.ended_at},
                {"last_error", r.last_error}};
}

JobRecord job_record_from_json(const json& v) {
    JobRecord r;
    try {
        r.id = v.at("id").get<long long>();
        r.file = v.at("file").get<std::string>();
        r.profile = v.at("profile").get<std::string>();
        auto state = parse_job_state(v.at("state").get<std::string>());
        if (!state) throw std::runtime_error("state: unknown value " + v.at("state").dump());
        r.state = *state;
        r.layer_printing = v.at("layer_printing").get<int>();
        r.layers_sliced = v.at("layers_sliced").get<std::size_t>();
        r.total_layers = v.at("total_layers").get<std::size_t>();
        r.lines_sent = v.at("lines_sent").get<long long>();
        r.lines_acknowledged = v.at("lines_acknowledged").get<long long>();
        r.resends = v.at("resends").get<long long>();
        r.started_at = v.at("started_at").get<double>();
        r.ended_at = v.at("ended_at").get<double>();
        r.last_error = v.at("last_error").get<std::string>();
    } catch (const json::exception& e) {
        throw std::runtime_error(std::string("job record: ") + e.what());
    }
    return r;
}

JobRecordStore::JobRecordStore(std::string state_dir) : state_dir_(std::move(state_dir)) {}

std::string JobRecordStore::path() const { return (std::filesystem::path(state_dir_) / "last-job.json").string(); }

void JobRecordStore::save(const JobRecord& record) const {
    try {
        write_file_atomically(path(), to_json(record).dump(2) + "\n");
    } catch (const std::exception& e) {
        log_error("job", std::string("cannot save the job record: ") + e.what());
    }
}

std::optional<JobRecord> JobRecordStore::load() const {
    std::error_code ec;
    if (!std::filesystem::exists(path(), ec)) return std::nullopt;
    try {
        return job_record_from_json(json::parse(read_file(path())));
    } catch (const std::exception& e) {
        log_warning("job", "ignoring the job record " + path() + ": " + e.what());
        return std::nullopt;
    }
}

std::optional<JobRecord> JobRecordStore::recover_interrupted() const {
    auto record = load();
    if (!record || !is_running(record->state)) return record;
    std::string was = to_string(record->state);
    record->state = JobState::failed;
    record->last_error = "interrupted: the daemon stopped while the job was " + was + " (layer " +
                         std::to_string(record->layer_printing) + ", line " +
                         std::to_string(record->lines_acknowledged) + " acknowledged)";
    record->ended_at = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    save(*record);
    log_warning("job", "job " + std::to_string(record->id) + " " + record->last_error);
    return record;
}

}  // namespace lamina

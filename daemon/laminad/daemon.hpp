// laminad's parts composed on one event loop: the control socket and its
// method table, the models folder, the printer service, the job manager and
// the job records. Methods are registered by topic in daemon_*_methods.cpp,
// one handler per method. Everything here runs on the event-loop thread,
// except the short-lived helper threads that slice a layer for job.layer
// (they post their answer back).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <asio/io_context.hpp>

#include "core/slice/patch_index.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/control/control_server.hpp"
#include "daemon/control/file_store.hpp"
#include "daemon/job/job_manager.hpp"
#include "daemon/job/job_record.hpp"
#include "daemon/laminad/printer_service.hpp"

namespace lamina {

struct DaemonOptions {
    DaemonConfig config;
    std::string config_path;    // "" when running on built-in defaults
    std::string mock_log_path;  // where the built-in mock writes its execution log
    int activated_fd = -1;      // the control socket from systemd, or −1
};

class Daemon {
public:
    Daemon(asio::io_context& io, DaemonOptions options);
    ~Daemon();

    // Opens the control socket and connects the printer (in the background).
    void start();
    // SIGTERM: a running job is cancelled safely (end script, heaters off)
    // and recorded, then `done` is called.
    void shutdown(std::function<void()> done);
    // One line for systemd's STATUS=: "printing layer 12/80 of sphere.json".
    std::string status_line() const;

private:
    void register_server_methods();
    void register_printer_methods();
    void register_file_methods();
    void register_job_methods();

    void connect_printer_in_background();
    void on_job_changed(const JobRecord& record);
    rpc::json job_status() const;
    rpc::json start_job(const rpc::Params& params);
    void slice_layer_for_request(std::size_t index, bool svg, control::Responder respond);
    void inspect_model_for_request(const std::string& path, double tolerance, control::Responder respond);
    // Runs `work` on a helper thread and posts its result (or its exception's
    // message, as a model error) back to the loop as the answer.
    void answer_from_helper(control::Responder respond, std::function<rpc::json()> work);

    asio::io_context& io_;
    DaemonOptions options_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    control::MethodTable methods_;
    control::FileStore files_;
    JobRecordStore records_;
    PrinterService printer_;
    JobManager jobs_;
    control::ControlServer server_;
    double job_tolerance_mm_ = 0.02;
    std::vector<std::jthread> helpers_;
    JobState last_notified_state_ = JobState::idle;
    int last_notified_layer_ = -2;
};

}  // namespace lamina

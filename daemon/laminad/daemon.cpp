// See daemon.hpp: construction, start, shutdown and job notifications.
#include "daemon/laminad/daemon.hpp"

#include <filesystem>

#include <asio/post.hpp>

#include "daemon/common/log.hpp"
#include "daemon/common/sd_notify.hpp"

namespace lamina {

namespace {
control::ServerOptions server_options(const DaemonOptions& o) {
    control::ServerOptions s;
    s.socket_path = o.config.socket;
    s.activated_fd = o.activated_fd;
    s.limits.max_request_bytes = o.config.max_request_bytes;
    return s;
}

std::string prepared_state_dir(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) log_warning("laminad", "cannot create the state directory " + dir + ": " + ec.message());
    return dir;
}
}  // namespace

Daemon::Daemon(asio::io_context& io, DaemonOptions options)
    : io_(io),
      options_(std::move(options)),
      files_(options_.config.models_dir),
      records_(prepared_state_dir(options_.config.state_dir)),
      printer_(io, options_.config.printer,
               PrinterService::Events{
                   [this] { jobs_.on_line_acknowledged(); },
                   [this] { jobs_.on_room(); },
                   [this](const std::string& reason) { jobs_.fail(reason); },
                   [this](rpc::json info) { server_.notify("link", std::move(info)); },
                   [this](rpc::json t) { server_.notify("temperature", std::move(t)); },
                   [](long long) {},
               }),
      jobs_(io, printer_.channel(), records_, options_.config.lookahead_layers,
            JobManager::Observers{
                [this](const JobRecord& r) { on_job_changed(r); },
                [this](std::size_t index, const Layer& layer) {
                    server_.notify("layer", {{"event", "sliced"},
                                             {"index", index},
                                             {"z", layer.z},
                                             {"regions", layer.regions.size()},
                                             {"layers_sliced", jobs_.record().layers_sliced},
                                             {"layer_printing", jobs_.record().layer_printing},
                                             {"total_layers", jobs_.record().total_layers}});
                }}),
      server_(io, methods_, server_options(options_)) {
    register_server_methods();
    register_printer_methods();
    register_file_methods();
    register_job_methods();
}

Daemon::~Daemon() {
    for (auto& helper : helpers_) helper.request_stop();
    helpers_.clear();  // joins
    printer_.write_mock_log(options_.mock_log_path);
}

void Daemon::answer_from_helper(control::Responder respond, std::function<rpc::json()> work) {
    helpers_.emplace_back([this, respond, work = std::move(work)](std::stop_token) {
        rpc::json result;
        try {
            result = work();
        } catch (const std::exception& e) {
            std::string message = e.what();
            asio::post(io_, [respond, message] { respond.error(rpc::bad_model, message); });
            return;
        }
        asio::post(io_, [respond, result = std::move(result)] { respond.result(result); });
    });
}

void Daemon::start() {
    server_.start();
    if (jobs_.record().id > 0)
        log_info("laminad", "last job " + std::to_string(jobs_.record().id) + ": " + to_string(jobs_.record().state) +
                                (jobs_.record().last_error.empty() ? "" : " (" + jobs_.record().last_error + ")"));
    connect_printer_in_background();
}

void Daemon::connect_printer_in_background() {
    printer_.connect(std::nullopt, std::nullopt, [this](const std::string& error) {
        if (!error.empty()) log_warning("laminad", "printer not connected: " + error);
        sd_notify_state("STATUS=" + status_line());
    });
}

void Daemon::on_job_changed(const JobRecord& record) {
    bool state_changed = record.state != last_notified_state_;
    bool layer_changed = record.layer_printing != last_notified_layer_;
    if (state_changed || layer_changed) {
        last_notified_state_ = record.state;
        last_notified_layer_ = record.layer_printing;
        server_.notify("job", job_status());
        if (layer_changed)
            server_.notify("layer", {{"event", "printing"},
                                     {"index", record.layer_printing},
                                     {"layers_sliced", record.layers_sliced},
                                     {"total_layers", record.total_layers}});
        sd_notify_state("STATUS=" + status_line());
    }
    if (is_finished(record.state)) {
        printer_.end_job_stream();
        printer_.write_mock_log(options_.mock_log_path);
    }
}

std::string Daemon::status_line() const {
    const JobRecord& r = jobs_.record();
    std::string printer = printer_.is_ready() ? "printer ready" : "printer not connected";
    if (!is_running(r.state)) {
        if (r.id == 0) return "idle, " + printer;
        return std::string("idle (last job ") + to_string(r.state) + "), " + printer;
    }
    return std::string(to_string(r.state)) + " layer " + std::to_string(r.layer_printing + 1) + "/" +
           std::to_string(r.total_layers) + " of " + r.file;
}

void Daemon::shutdown(std::function<void()> done) {
    auto finish = [this, done] {
        printer_.write_mock_log(options_.mock_log_path);
        server_.stop();
        done();
    };
    if (!is_running(jobs_.state()) || jobs_.state() == JobState::cancelling || !printer_.is_ready()) {
        if (is_running(jobs_.state())) jobs_.fail("the daemon was stopped (SIGTERM) while the printer was unreachable");
        finish();
        return;
    }
    log_warning("laminad", "stopping: cancelling the running job safely");
    jobs_.cancel("cancelled: the daemon was stopped (SIGTERM)", [finish](std::optional<std::string>) { finish(); });
}

}  // namespace lamina

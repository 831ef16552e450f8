// bench_daemon: how soon the printer gets its first line. For each example
// model (examples/models, core/model/examples.hpp), the time from sending the
// `job.start` request on the control socket to the first G-code line of the
// job arriving at the printer, through a real `laminad` process (its model
// loading, patch index, planner, look-ahead queue and printer link) and the
// mock printer on a pty. The target (issue 6) is under 50 ms; on a 40 mm
// sphere CuraEngine 4.13 writes its first byte after 0.29 s and PrusaSlicer
// 2.5 after 0.82 s.
//
// The mock runs in this process, on its own thread: its log callback
// timestamps each command on the same steady clock as the request. The
// counter `first_layer_sliced_ms` is the time to the `notify.layer` event of
// layer 0 being sliced, as a subscribed client sees it.
//
//   bench_daemon [--benchmark_filter=sphere]   (LAMINA_BINARY_DIR/daemon/laminad/laminad is run)
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <asio/executor_work_guard.hpp>
#include <asio/io_context.hpp>
#include <asio/post.hpp>
#include <nlohmann/json.hpp>

#include "core/model/examples.hpp"
#include "core/model/model_json.hpp"
#include "drivers/mock/mock_printer.hpp"
#include "tests/daemon/control/support/socket_client.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// The mock printer on its own io_context thread, every command timestamped on arrival.
class TimedMock {
public:
    TimedMock() : guard_(asio::make_work_guard(io_)) {
        lamina::MockOptions options;
        options.baud = 1000000;
        options.speed_factor = 1000;  // heating and moves of the start and cancel scripts pass quickly
        printer_ = std::make_unique<lamina::MockPrinter>(io_, options);
        printer_->on_log([this](const lamina::MockLogEntry& entry) {
            if (entry.is_fault()) return;
            std::lock_guard lock(mutex_);
            commands_.push_back({Clock::now(), entry.cmd});
            arrived_.notify_all();
        });
        thread_ = std::thread([this] { io_.run(); });
    }
    ~TimedMock() {
        asio::post(io_, [this] { printer_->stop(); });
        guard_.reset();
        io_.stop();
        thread_.join();
    }
    const std::string& pty() const { return printer_->pty_path(); }
    std::size_t count() const {
        std::lock_guard lock(mutex_);
        return commands_.size();
    }
    // The arrival time of the first job command logged after `mark` (link
    // probes M105 and the stream's M110 are not the job's).
    std::optional<Clock::time_point> first_job_command_after(std::size_t mark, std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        std::optional<Clock::time_point> found;
        arrived_.wait_for(lock, timeout, [&] {
            for (std::size_t i = mark; i < commands_.size(); ++i) {
                const std::string& cmd = commands_[i].cmd;
                if (cmd.rfind("M105", 0) == 0 || cmd.rfind("M110", 0) == 0) continue;
                found = commands_[i].at;
                return true;
            }
            return false;
        });
        return found;
    }

private:
    struct Command {
        Clock::time_point at;
        std::string cmd;
    };
    asio::io_context io_;
    asio::executor_work_guard<asio::io_context::executor_type> guard_;
    std::unique_ptr<lamina::MockPrinter> printer_;
    std::thread thread_;
    mutable std::mutex mutex_;
    std::condition_variable arrived_;
    std::vector<Command> commands_;
};

// laminad as a child process in a temporary folder, the example models in its models folder.
class Daemon {
public:
    explicit Daemon(const std::string& pty) : dir_(fs::temp_directory_path() / ("lamina-bench-daemon-" + std::to_string(::getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "models");
        for (const std::string& name : lamina::example_model_names())
            std::ofstream(dir_ / "models" / (name + ".json")) << lamina::write_model_json(lamina::example_model(name));
        json config{{"printer", {{"port", pty}, {"baud", 1000000}, {"profile", "generic-i3"}, {"material", "pla"}}},
                    {"socket", socket()},
                    {"models_dir", (dir_ / "models").string()},
                    {"state_dir", (dir_ / "state").string()},
                    {"lookahead_layers", 4},
                    {"log_level", "warning"}};
        std::ofstream(dir_ / "lamina.json") << config.dump(2);
        std::string program = LAMINA_BINARY_DIR "/daemon/laminad/laminad", config_path = (dir_ / "lamina.json").string(),
                    log = (dir_ / "laminad.err").string();
        pid_ = ::fork();
        if (pid_ == 0) {
            int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (err >= 0) ::dup2(err, 2);
            ::execl(program.c_str(), program.c_str(), "--config", config_path.c_str(), static_cast<char*>(nullptr));
            ::_exit(127);
        }
        wait_until_ready();
    }
    ~Daemon() {
        ::kill(pid_, SIGTERM);
        ::waitpid(pid_, nullptr, 0);
        fs::remove_all(dir_);
    }
    std::string socket() const { return (dir_ / "control.sock").string(); }
    json call(const std::string& method, json params = json::object()) const {
        lamina::testing::SocketClient client(socket());
        return client.call(method, std::move(params));
    }

private:
    void wait_until_ready() const {
        auto end = Clock::now() + 20s;
        while (Clock::now() < end) {
            lamina::testing::SocketClient probe(socket());
            if (probe.connected() && probe.call("printer.info").value("result", json::object()).value("state", "") == "ready")
                return;
            std::this_thread::sleep_for(20ms);
        }
        throw std::runtime_error("laminad did not become ready with the mock printer (see " + (dir_ / "laminad.err").string() + ")");
    }
    fs::path dir_;
    pid_t pid_ = -1;
};

TimedMock* mock = nullptr;
Daemon* daemon_process = nullptr;

bool job_finished(const json& status) {
    std::string state = status.value("state", "");
    return state == "done" || state == "failed" || state == "cancelled";
}

// Ends the running job (cancel: the end script, heaters off) and waits for it.
void end_job() {
    daemon_process->call("job.cancel");
    auto end = Clock::now() + 30s;
    while (Clock::now() < end && !job_finished(daemon_process->call("job.status").value("result", json()))) std::this_thread::sleep_for(5ms);
}

// Milliseconds from now until the subscribed client sees layer 0 sliced.
std::optional<double> first_layer_sliced_ms(lamina::testing::SocketClient& layers, Clock::time_point t0) {
    auto end = t0 + 20s;
    while (Clock::now() < end) {
        auto line = layers.read_line(std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()));
        if (!line) return std::nullopt;
        json message = json::parse(*line, nullptr, false);
        if (message.value("method", "") != "notify.layer") continue;
        const json& params = message.at("params");
        if (params.value("event", "") == "sliced" && params.value("index", -1) == 0)
            return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }
    return std::nullopt;
}

void first_line(benchmark::State& state, const std::string& model) {
    double layer_ms_total = 0;
    for (auto _ : state) {
        lamina::testing::SocketClient layers(daemon_process->socket());
        layers.call("subscribe", {{"topics", {"layer"}}});
        lamina::testing::SocketClient control(daemon_process->socket());
        const std::size_t mark = mock->count();
        const Clock::time_point t0 = Clock::now();
        json started = control.call("job.start", {{"file", model + ".json"}});
        if (!started.contains("result")) {
            state.SkipWithError(("job.start refused: " + started.dump()).c_str());
            break;
        }
        auto first = mock->first_job_command_after(mark, 20s);
        auto layer_ms = first_layer_sliced_ms(layers, t0);
        end_job();
        if (!first || !layer_ms) {
            state.SkipWithError("no job line reached the printer, or layer 0 was never reported");
            break;
        }
        state.SetIterationTime(std::chrono::duration<double>(*first - t0).count());
        layer_ms_total += *layer_ms;
    }
    state.counters["first_layer_sliced_ms"] =
        benchmark::Counter(layer_ms_total, benchmark::Counter::kAvgIterations);
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    try {
        TimedMock timed_mock;
        Daemon daemon(timed_mock.pty());
        mock = &timed_mock;
        daemon_process = &daemon;
        for (const std::string& name : lamina::example_model_names())
            benchmark::RegisterBenchmark(("first_line/" + name).c_str(), first_line, name)
                ->UseManualTime()
                ->Iterations(5)
                ->Unit(benchmark::kMillisecond);
        benchmark::RunSpecifiedBenchmarks();
        benchmark::Shutdown();
    } catch (const std::exception& e) {
        std::cerr << "bench_daemon: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

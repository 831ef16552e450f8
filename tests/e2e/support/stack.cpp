// See stack.hpp.
#include "tests/e2e/support/stack.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/daemon/control/support/socket_client.hpp"

namespace lamina::e2e {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

Process::Process(const std::vector<std::string>& argv, const std::string& stderr_path, bool capture_stdout) {
    int out[2] = {-1, -1};
    if (capture_stdout && ::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
        int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (err >= 0) ::dup2(err, 2);
        if (capture_stdout) ::dup2(out[1], 1);
        else if (err >= 0) ::dup2(err, 1);
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    if (capture_stdout) {
        ::close(out[1]);
        stdout_fd_ = out[0];
    }
}

Process::~Process() {
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
    if (stdout_fd_ >= 0) ::close(stdout_fd_);
}

Process::Process(Process&& o) noexcept { *this = std::move(o); }

Process& Process::operator=(Process&& o) noexcept {
    std::swap(pid_, o.pid_);
    std::swap(stdout_fd_, o.stdout_fd_);
    std::swap(buffered_, o.buffered_);
    return *this;
}

std::string Process::read_stdout_line(std::chrono::milliseconds timeout) {
    auto end = std::chrono::steady_clock::now() + timeout;
    while (buffered_.find('\n') == std::string::npos) {
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
        if (left.count() <= 0) return "";
        pollfd p{stdout_fd_, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return "";
        char chunk[4096];
        ssize_t n = ::read(stdout_fd_, chunk, sizeof chunk);
        if (n <= 0) return "";
        buffered_.append(chunk, static_cast<std::size_t>(n));
    }
    std::string line = buffered_.substr(0, buffered_.find('\n'));
    buffered_.erase(0, line.size() + 1);
    return line;
}

void Process::signal(int sig) const {
    if (pid_ > 0) ::kill(pid_, sig);
}

int Process::wait(std::chrono::milliseconds timeout) {
    auto end = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
        int status = 0;
        pid_t r = ::waitpid(pid_, &status, WNOHANG);
        if (r == pid_) {
            pid_ = -1;
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        if (std::chrono::steady_clock::now() > end) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
            pid_ = -1;
            return -1;
        }
        std::this_thread::sleep_for(10ms);
    }
    return -1;
}

std::string binary(const std::string& relative) { return (fs::path(LAMINA_BINARY_DIR) / relative).string(); }

long long peak_memory_kib(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stoll(line.substr(6));
    throw std::runtime_error("no VmHWM for process " + std::to_string(pid));
}

RunResult run(const std::vector<std::string>& argv) {
    fs::path dir = fs::temp_directory_path();
    std::string tag = std::to_string(::getpid()) + "-" + std::to_string(std::rand());
    fs::path out = dir / ("lamina-run-" + tag + ".out"), err = dir / ("lamina-run-" + tag + ".err");
    std::string command;
    for (const auto& a : argv) command += "'" + a + "' ";
    RunResult r;
    int status = std::system((command + ">" + out.string() + " 2>" + err.string()).c_str());
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream o(out), e(err);
    std::stringstream so, se;
    so << o.rdbuf();
    se << e.rdbuf();
    r.out = so.str();
    r.err = se.str();
    fs::remove(out);
    fs::remove(err);
    return r;
}

Stack::Stack(StackOptions options) : options_(std::move(options)) {
    static int counter = 0;
    dir_ = fs::temp_directory_path() / ("lamina-e2e-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "models");
    fs::create_directories(dir_ / "state");
    if (options_.with_mock) {
        std::vector<std::string> argv{binary("daemon/cli/lamina"), "mock-printer", "--log", (dir_ / "mock.jsonl").string(),
                                      "--speed", std::to_string(options_.mock_speed), "--baud",
                                      std::to_string(options_.mock_baud)};
        if (!options_.faults.empty()) {
            argv.push_back("--faults");
            argv.push_back(options_.faults);
        }
        mock_ = Process(argv, (dir_ / "mock.err").string(), true);
        pty_ = mock_.read_stdout_line(10s);
        if (pty_.empty()) throw std::runtime_error("the mock printer printed no pty path");
    }
    std::string port = options_.port.empty() ? pty_ : options_.port;
    json config{{"printer", {{"port", port}, {"baud", 1000000}, {"profile", "generic-i3"}, {"material", "pla"}}},
                {"socket", (dir_ / "control.sock").string()},
                {"models_dir", (dir_ / "models").string()},
                {"state_dir", (dir_ / "state").string()},
                {"lookahead_layers", options_.lookahead_layers},
                {"log_level", !options_.log_level.empty()     ? options_.log_level
                              : ::getenv("LAMINA_E2E_DEBUG") ? "debug"
                                                             : "info"}};
    std::ofstream(dir_ / "lamina.json") << config.dump(2);
}

Stack::~Stack() {
    if (daemon_.running()) {
        daemon_.signal(SIGTERM);
        daemon_.wait(20s);
    }
    if (mock_.running()) {
        mock_.signal(SIGTERM);
        mock_.wait(5s);
    }
    if (!::getenv("LAMINA_KEEP_E2E")) fs::remove_all(dir_);
}

void Stack::start_daemon() {
    daemon_ = Process({binary("daemon/laminad/laminad"), "--config", (dir_ / "lamina.json").string()},
                      (dir_ / "laminad.err").string(), false);
    auto end = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < end) {
        testing::SocketClient probe(socket());
        if (probe.connected()) {
            // Wait for the printer handshake when there is a printer.
            if (!options_.with_mock && options_.port.empty()) return;
            auto deadline = std::chrono::steady_clock::now() + 10s;
            while (std::chrono::steady_clock::now() < deadline) {
                json info = call("printer.info").value("result", json::object());
                if (info.value("state", "") == "ready" || !options_.with_mock) return;
                std::this_thread::sleep_for(50ms);
            }
            throw std::runtime_error("the printer did not become ready:\n" + daemon_log());
        }
        std::this_thread::sleep_for(20ms);
    }
    throw std::runtime_error("laminad did not open its socket:\n" + daemon_log());
}

void Stack::kill_daemon(int sig) {
    daemon_.signal(sig);
    daemon_.wait(30s);
}

int Stack::stop_daemon() {
    daemon_.signal(SIGTERM);
    return daemon_.wait(60s);
}

json Stack::call(const std::string& method, json params) {
    testing::SocketClient client(socket());
    if (!client.connected()) throw std::runtime_error("cannot connect to laminad");
    return client.call(method, std::move(params));
}

json Stack::wait_for_job(const std::function<bool(const json&)>& predicate, std::chrono::milliseconds timeout) {
    auto end = std::chrono::steady_clock::now() + timeout;
    json status;
    while (std::chrono::steady_clock::now() < end) {
        status = call("job.status").value("result", json());
        if (predicate(status)) return status;
        std::this_thread::sleep_for(20ms);
    }
    return status;
}

std::vector<json> Stack::mock_log() const {
    std::vector<json> entries;
    std::ifstream in(dir_ / "mock.jsonl");
    std::string line;
    while (std::getline(in, line)) {
        json entry = json::parse(line, nullptr, false);
        if (!entry.is_discarded()) entries.push_back(entry);
    }
    return entries;
}

std::vector<std::string> Stack::executed_commands() const {
    std::vector<std::string> out;
    for (const json& e : mock_log())
        if (e.contains("cmd")) out.push_back(e.at("cmd").get<std::string>());
    return out;
}

void Stack::add_model(const std::string& name, const std::string& json_text) {
    std::ofstream(dir_ / "models" / name) << json_text;
}

std::string Stack::daemon_log() const {
    std::ifstream in(dir_ / "laminad.err");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace lamina::e2e

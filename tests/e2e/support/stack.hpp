// The whole stack as real processes for end-to-end tests: `lamina
// mock-printer` on a pty (its execution log as JSON lines), `laminad` with a
// configuration in a temporary folder pointing at that pty, and helpers to
// call the control socket and run `laminactl`.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lamina::e2e {

// A child process; stdout captured through a pipe when asked.
class Process {
public:
    Process() = default;
    Process(const std::vector<std::string>& argv, const std::string& stderr_path, bool capture_stdout);
    ~Process();
    Process(Process&& other) noexcept;
    Process& operator=(Process&& other) noexcept;

    std::string read_stdout_line(std::chrono::milliseconds timeout);
    void signal(int sig) const;
    int wait(std::chrono::milliseconds timeout);  // exit status, or −1 on timeout (then killed)
    bool running() const { return pid_ > 0; }
    pid_t pid() const { return pid_; }

private:
    pid_t pid_ = -1;
    int stdout_fd_ = -1;
    std::string buffered_;
};

std::string binary(const std::string& relative);  // LAMINA_BINARY_DIR/relative

// A running process's peak resident memory (VmHWM of /proc/<pid>/status), in
// KiB; throws std::runtime_error when it cannot be read.
long long peak_memory_kib(pid_t pid);

struct RunResult {
    int status = -1;
    std::string out, err;
};
RunResult run(const std::vector<std::string>& argv);

struct StackOptions {
    std::string faults;
    double mock_speed = 200;
    unsigned mock_baud = 1000000;  // the mock's emulated wire rate
    int lookahead_layers = 4;
    bool with_mock = true;
    std::string port;  // overrides the mock's pty path
    std::string log_level;  // laminad's; empty: debug with LAMINA_E2E_DEBUG set, else info
};

class Stack {
public:
    explicit Stack(StackOptions options = {});
    ~Stack();

    void start_daemon();
    void kill_daemon(int sig);
    int stop_daemon();  // SIGTERM and wait

    nlohmann::json call(const std::string& method, nlohmann::json params = nlohmann::json::object());
    // Polls job.status until `predicate` holds; returns the last status.
    nlohmann::json wait_for_job(const std::function<bool(const nlohmann::json&)>& predicate,
                                std::chrono::milliseconds timeout = std::chrono::seconds(120));
    // The mock's executed commands (no faults), in order.
    std::vector<nlohmann::json> mock_log() const;
    std::vector<std::string> executed_commands() const;

    void add_model(const std::string& name, const std::string& json_text);
    const std::filesystem::path& dir() const { return dir_; }
    pid_t daemon_pid() const { return daemon_.pid(); }
    std::string socket() const { return (dir_ / "control.sock").string(); }
    std::string daemon_log() const;

private:
    StackOptions options_;
    std::filesystem::path dir_;
    Process mock_;
    Process daemon_;
    std::string pty_;
};

}  // namespace lamina::e2e

// The daemon after a USB unplug (issue 6, "link lost"; PROTOCOL.md "Connect,
// reset, disconnect"): the job that was printing fails with the reason and
// keeps its record, the daemon keeps reopening the port with back-off, and
// once the board is back it is ready for the next job — the interrupted job
// is never resumed on its own. The printer's port is a symlink, as
// /dev/serial/by-id/… links are: the first mock vanishes mid-job, a second
// one comes up later and the link is re-pointed to it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "core/model/model_json.hpp"
#include "core/nurbs/builders.hpp"
#include "tests/e2e/support/stack.hpp"

namespace lamina::e2e {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string sphere_model(double radius) {
    Model model;
    model.bodies.push_back(make_sphere(Vec3{0, 0, radius}, radius, "sphere"));
    return write_model_json(model);
}

// `lamina mock-printer` with these faults; its pty path, from its first line.
Process start_mock(const fs::path& dir, const std::string& name, const std::string& faults, std::string& pty) {
    std::vector<std::string> argv{binary("daemon/cli/lamina"), "mock-printer", "--speed", "200", "--baud", "1000000",
                                  "--log", (dir / (name + ".jsonl")).string()};
    if (!faults.empty()) {
        argv.push_back("--faults");
        argv.push_back(faults);
    }
    Process mock(argv, (dir / (name + ".err")).string(), true);
    pty = mock.read_stdout_line(10s);
    return mock;
}

void point_link(const fs::path& link, const std::string& target) {
    const fs::path fresh = link.string() + ".new";
    fs::remove(fresh);
    fs::create_symlink(target, fresh);
    fs::rename(fresh, link);
}

bool finished(const json& s) {
    std::string state = s.value("state", "");
    return state == "done" || state == "failed" || state == "cancelled";
}

json printer_info(Stack& stack) { return stack.call("printer.info").value("result", json::object()); }

json wait_until_ready(Stack& stack, std::chrono::seconds timeout) {
    const auto give_up = std::chrono::steady_clock::now() + timeout;
    json info = printer_info(stack);
    while (info.value("state", "") != "ready" && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(100ms);
        info = printer_info(stack);
    }
    return info;
}

TEST(DaemonReconnect, AfterAnUnplugTheJobFailsAndTheBoardIsUsableAgainOnceItIsBack) {
    const fs::path dir = fs::temp_directory_path() / ("lamina-e2e-replug-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path port = dir / "printer";
    std::string first_pty;
    Process first = start_mock(dir, "first", "vanish_at=300", first_pty);
    ASSERT_FALSE(first_pty.empty());
    point_link(port, first_pty);

    StackOptions options;
    options.with_mock = false;
    options.port = port.string();
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(4));
    stack.start_daemon();
    ASSERT_EQ(wait_until_ready(stack, 10s).value("state", ""), "ready") << stack.daemon_log();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    json failed = stack.wait_for_job(finished, 60s);
    EXPECT_EQ(failed.value("state", ""), "failed") << stack.daemon_log();
    EXPECT_NE(failed.value("last_error", "").find("vanished"), std::string::npos) << failed.dump();
    EXPECT_GT(failed.value("lines_acknowledged", 0LL), 0);

    // Unplugged: the daemon answers and says so while it retries.
    std::this_thread::sleep_for(500ms);
    EXPECT_NE(printer_info(stack).value("state", ""), "ready");
    EXPECT_NE(stack.daemon_log().find("reconnect attempt 1"), std::string::npos) << stack.daemon_log();

    std::string second_pty;
    Process second = start_mock(dir, "second", "", second_pty);
    ASSERT_FALSE(second_pty.empty());
    point_link(port, second_pty);
    json info = wait_until_ready(stack, 30s);
    ASSERT_EQ(info.value("state", ""), "ready") << info.dump() << stack.daemon_log();

    // Nothing was resumed: the failed job is still the last one.
    json status = stack.call("job.status").value("result", json::object());
    EXPECT_EQ(status.value("state", ""), "failed");
    EXPECT_EQ(status.value("id", 0), failed.value("id", 0));

    // The next job prints to the end on the board that came back.
    stack.add_model("small.json", sphere_model(1.5));
    ASSERT_TRUE(stack.call("job.start", {{"file", "small.json"}}).contains("result"));
    json done = stack.wait_for_job([](const json& s) { return finished(s) && s.value("file", "") == "small.json"; },
                                   120s);
    EXPECT_EQ(done.value("state", ""), "done") << done.dump() << stack.daemon_log();
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lamina::e2e

// End to end through real processes and the pty (issue 6, "Tests that must
// exist"): lamina mock-printer, laminad and laminactl. A small sphere (r 5 mm,
// 50 layers) keeps each print to seconds; the oracle is the G-code the core
// pipeline writes for the same model and profile, computed here in-process.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <thread>

#include "core/gcode/profile.hpp"
#include "core/model/model_json.hpp"
#include "core/nurbs/builders.hpp"
#include "daemon/common/file_io.hpp"
#include "daemon/job/core_job_parts.hpp"
#include "tests/e2e/support/stack.hpp"

namespace lamina::e2e {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

std::string sphere_model(double radius) {
    Model model;
    model.bodies.push_back(make_sphere(Vec3{0, 0, radius}, radius, "sphere"));
    return write_model_json(model);
}

PrintSettings generic_settings() {
    std::string dir = LAMINA_SOURCE_DIR "/config/";
    PrinterProfile p = parse_printer_profile(read_file(dir + "printers/generic-i3.json"), "generic-i3");
    MaterialProfile m = parse_material_profile(read_file(dir + "materials/pla.json"), "pla");
    return merge_settings(p, m, {});
}

// The lines the daemon must stream: the core pipeline's G-code without comments.
std::vector<std::string> expected_program(const std::string& model_json) {
    Model model = parse_model_json(model_json, "sphere.json");
    CoreJobParts parts = make_core_job(model, generic_settings(), 0.02);
    std::vector<std::string> all = parts.planner->start_gcode();
    for (std::size_t i = 0; i < parts.source->layer_count(); ++i) {
        auto lines = parts.planner->push_layer(parts.source->slice(i));
        all.insert(all.end(), lines.begin(), lines.end());
    }
    auto rest = parts.planner->finish();
    all.insert(all.end(), rest.begin(), rest.end());
    std::vector<std::string> sendable;
    for (auto& l : all)
        if (!l.empty() && l.front() != ';') sendable.push_back(l);
    return sendable;
}

// The job's commands in the mock's log: after the stream's `M110`, probes removed.
std::vector<std::string> job_commands(const std::vector<std::string>& executed) {
    auto start = std::find_if(executed.rbegin(), executed.rend(),
                              [](const std::string& c) { return c.rfind("M110", 0) == 0; });
    std::vector<std::string> out;
    for (auto it = start.base(); it != executed.end(); ++it)
        if (*it != "M105") out.push_back(*it);
    return out;
}

bool finished(const json& s) {
    std::string state = s.value("state", "");
    return state == "done" || state == "failed" || state == "cancelled";
}

TEST(EndToEnd, AFullPrintExecutesExactlyTheGcodeOfTheModel) {
    Stack stack;
    std::string model = sphere_model(5);
    stack.add_model("sphere.json", model);
    stack.start_daemon();
    json started = stack.call("job.start", {{"file", "sphere.json"}});
    ASSERT_TRUE(started.contains("result")) << started.dump() << stack.daemon_log();
    json status = stack.wait_for_job(finished);
    ASSERT_EQ(status.value("state", ""), "done") << status.dump() << stack.daemon_log();
    std::vector<std::string> expected = expected_program(model);
    std::vector<std::string> executed = job_commands(stack.executed_commands());
    EXPECT_EQ(executed.size(), expected.size());
    EXPECT_TRUE(executed == expected) << "the mock's execution log differs from the G-code";
    EXPECT_EQ(status.value("lines_acknowledged", 0LL), static_cast<long long>(expected.size()));
}

TEST(EndToEnd, PrintingStartsBeforeSlicingFinishesAndStaysWithinTheLookahead) {
    StackOptions options;
    options.mock_speed = 20;
    // Larger than the planner's own window (skins: top_layers) plus one
    // waiting batch, so the configured budget is the binding bound.
    options.lookahead_layers = 8;
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    json first = stack.wait_for_job([](const json& s) { return s.value("lines_acknowledged", 0LL) > 0 || finished(s); });
    EXPECT_GT(first.value("lines_acknowledged", 0LL), 0);
    EXPECT_LT(first.value("layers_sliced", 0LL), first.value("total_layers", 0LL))
        << "the first line was acknowledged only after slicing ended";
    long long max_ahead = 0;
    json status = first;
    while (!finished(status)) {
        max_ahead = std::max(max_ahead, status.value("layers_ahead", 0LL));
        std::this_thread::sleep_for(10ms);
        status = stack.call("job.status").value("result", json());
    }
    EXPECT_EQ(status.value("state", ""), "done") << stack.daemon_log();
    EXPECT_LE(max_ahead, 8) << "the worker ran further ahead than lookahead_layers";
}

TEST(EndToEnd, PauseParksAndResumeContinuesThenCancelTurnsTheHeatersOff) {
    StackOptions options;
    options.mock_speed = 5;
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    stack.wait_for_job([](const json& s) { return s.value("layer_printing", -1) >= 2 || finished(s); });
    json paused = stack.call("job.pause");
    ASSERT_EQ(paused.at("result").value("state", ""), "paused") << paused.dump();
    auto at_pause = stack.executed_commands();
    ASSERT_GE(at_pause.size(), 2u);
    EXPECT_EQ(at_pause.back().rfind("G1 X0 Y200", 0), 0u) << "the pause script parks last: " << at_pause.back();
    std::this_thread::sleep_for(500ms);
    EXPECT_EQ(stack.executed_commands().size(), at_pause.size()) << "nothing runs while paused";
    EXPECT_EQ(stack.call("job.resume").at("result").value("state", ""), "printing");
    stack.wait_for_job([&](const json& s) {
        return s.value("lines_acknowledged", 0LL) > paused.at("result").value("lines_acknowledged", 0LL) + 50 || finished(s);
    });
    json cancelled = stack.call("job.cancel");
    ASSERT_EQ(cancelled.at("result").value("state", ""), "cancelled") << cancelled.dump();
    auto executed = stack.executed_commands();
    auto tail = std::vector<std::string>(executed.end() - 4, executed.end());
    EXPECT_EQ(tail, (std::vector<std::string>{"M104 S0", "M140 S0", "M107", "M84"}));
    json status = stack.call("job.status").at("result");
    EXPECT_EQ(status.value("state", ""), "cancelled");
}

TEST(EndToEnd, EmergencyStopPutsM112OnTheWireAndFailsTheJob) {
    StackOptions options;
    options.mock_speed = 5;
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    stack.wait_for_job([](const json& s) { return s.value("layer_printing", -1) >= 1 || finished(s); });
    EXPECT_TRUE(stack.call("printer.emergency_stop").at("result").value("stopped", false));
    json status = stack.wait_for_job(finished, 10s);
    EXPECT_EQ(status.value("state", ""), "failed");
    EXPECT_EQ(status.value("last_error", ""), "emergency stop");
    std::this_thread::sleep_for(300ms);
    auto executed = stack.executed_commands();
    EXPECT_NE(std::find(executed.begin(), executed.end(), "M112"), executed.end()) << "M112 must reach the printer";
}

TEST(EndToEnd, WithOnePercentCorruptionBothWaysThePrintStillMatchesTheGcode) {
    StackOptions options;
    options.faults = "seed=11,rx_flip=0.01,tx_flip=0.01";
    Stack stack(options);
    std::string model = sphere_model(4);
    stack.add_model("sphere.json", model);
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    json status = stack.wait_for_job(finished, 300s);
    ASSERT_EQ(status.value("state", ""), "done") << status.dump() << stack.daemon_log();
    EXPECT_GT(status.value("resends", 0LL), 0) << "1% corruption should have caused resends";
    EXPECT_TRUE(job_commands(stack.executed_commands()) == expected_program(model));
}

TEST(EndToEnd, APrinterResetMidPrintFailsTheJobWithTheReasonAndTheLayer) {
    StackOptions options;
    options.faults = "reset_at=600";
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    json status = stack.wait_for_job(finished, 60s);
    EXPECT_EQ(status.value("state", ""), "failed") << stack.daemon_log();
    EXPECT_NE(status.value("last_error", "").find("reset"), std::string::npos) << status.dump();
    EXPECT_GE(status.value("layer_printing", -1), 0);
    EXPECT_GT(status.value("lines_acknowledged", 0LL), 0);
}

TEST(EndToEnd, AKilledDaemonShowsTheInterruptedJobAfterARestart) {
    StackOptions options;
    options.mock_speed = 5;
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    json before = stack.wait_for_job([](const json& s) { return s.value("layer_printing", -1) >= 2 || finished(s); });
    stack.kill_daemon(SIGKILL);
    stack.start_daemon();
    RunResult status = run({binary("daemon/laminactl/laminactl"), "--socket", stack.socket(), "status"});
    EXPECT_EQ(status.status, 0) << status.err;
    EXPECT_NE(status.out.find("failed"), std::string::npos) << status.out;
    EXPECT_NE(status.out.find("interrupted"), std::string::npos) << status.out;
    json job = stack.call("job.status").at("result");
    EXPECT_EQ(job.value("id", 0), before.value("id", 0));
    EXPECT_GE(job.value("layer_printing", -1), 2);
}

TEST(EndToEnd, SigtermDuringAPrintCancelsItSafelyAndRecordsIt) {
    StackOptions options;
    options.mock_speed = 5;
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    stack.wait_for_job([](const json& s) { return s.value("layer_printing", -1) >= 1 || finished(s); });
    EXPECT_EQ(stack.stop_daemon(), 0);
    auto executed = stack.executed_commands();
    ASSERT_GE(executed.size(), 4u);
    EXPECT_EQ(std::vector<std::string>(executed.end() - 4, executed.end()),
              (std::vector<std::string>{"M104 S0", "M140 S0", "M107", "M84"}));
    json record = json::parse(read_file((stack.dir() / "state" / "last-job.json").string()));
    EXPECT_EQ(record.value("state", ""), "cancelled");
    EXPECT_NE(record.value("last_error", "").find("SIGTERM"), std::string::npos);
}

}  // namespace
}  // namespace lamina::e2e

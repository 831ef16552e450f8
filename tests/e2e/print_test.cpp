// End to end through real processes and the pty (issue 6, "Tests that must
// exist"): lamina mock-printer, laminad and laminactl. A small sphere (r 5 mm,
// 50 layers) keeps each print to seconds; the oracle is the G-code that the
// `lamina` executable writes for the same model, profile and material
// (`lamina slice MODEL -o FILE.gcode`), without its comments and blank lines.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>
#include <thread>

#include "core/gcode/profile.hpp"
#include "core/model/model_json.hpp"
#include "core/nurbs/builders.hpp"
#include "daemon/common/file_io.hpp"
#include "tests/e2e/support/gcode_program.hpp"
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

// The lines the daemon must stream for a model of the stack's models folder:
// what `lamina slice` writes with the stack's profile and material.
std::vector<std::string> expected_program(const Stack& stack, const std::string& model_name) {
    return lamina_slice_program((stack.dir() / "models" / model_name).string(),
                                (stack.dir() / (model_name + ".gcode")).string(), "generic-i3", "pla");
}

// The job's commands in the mock's log: after the stream's `M110`, the link's
// own probes removed (M105 temperature polls, and the M114 barrier it sends to
// learn whether every line was accepted, drivers/link/delivery_engine.cpp;
// neither is in the profiles' G-code).
std::vector<std::string> job_commands(const std::vector<std::string>& executed) {
    auto start = std::find_if(executed.rbegin(), executed.rend(),
                              [](const std::string& c) { return c.rfind("M110", 0) == 0; });
    std::vector<std::string> out;
    for (auto it = start.base(); it != executed.end(); ++it)
        if (*it != "M105" && *it != "M114") out.push_back(*it);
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
    std::vector<std::string> expected = expected_program(stack, "sphere.json");
    ASSERT_GT(expected.size(), 100u);
    std::vector<std::string> executed = job_commands(stack.executed_commands());
    EXPECT_EQ(executed.size(), expected.size());
    auto mismatch = std::mismatch(executed.begin(), executed.end(), expected.begin(), expected.end());
    EXPECT_TRUE(executed == expected) << "the mock's execution log differs from lamina slice's G-code at command "
                                      << (mismatch.first - executed.begin()) << ": executed '"
                                      << (mismatch.first == executed.end() ? "(end)" : *mismatch.first) << "', G-code '"
                                      << (mismatch.second == expected.end() ? "(end)" : *mismatch.second) << "'";
    EXPECT_EQ(status.value("lines_acknowledged", 0LL), static_cast<long long>(expected.size()));
}

// At log level debug the whole conversation with the board is in the log,
// from its first line: the handshake is where an unfamiliar firmware shows
// what it is.
TEST(EndToEnd, TheDebugLogHoldsTheHandshakeLineByLine) {
    StackOptions options;
    options.log_level = "debug";
    Stack stack(options);
    stack.start_daemon();
    const std::string log = stack.daemon_log();
    auto traced = [&](const std::string& direction, const std::string& text) {
        std::istringstream lines(log);
        for (std::string line; std::getline(lines, line);)
            if (line.find("wire: ") != std::string::npos && line.find(direction + " ") != std::string::npos &&
                line.find(text) != std::string::npos)
                return true;
        return false;
    };
    EXPECT_TRUE(traced("->", "M110 N0")) << log;
    EXPECT_TRUE(traced("->", "M115")) << log;
    EXPECT_TRUE(traced("<-", "FIRMWARE_NAME:")) << "the board's answer too:\n" << log;
}

TEST(EndToEnd, PrintingStartsBeforeSlicingFinishesAndStaysWithinTheEffectiveLookahead) {
    StackOptions options;
    options.mock_speed = 20;
    // Below what the skins need (top_layers + 2): the daemon raises it and
    // says so in job.status.
    options.lookahead_layers = 2;
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    json first = stack.wait_for_job([](const json& s) { return s.value("lines_acknowledged", 0LL) > 0 || finished(s); });
    EXPECT_GT(first.value("lines_acknowledged", 0LL), 0);
    EXPECT_LT(first.value("layers_sliced", 0LL), first.value("total_layers", 0LL))
        << "the first line was acknowledged only after slicing ended";
    const int effective = first.value("effective_lookahead_layers", 0);
    EXPECT_EQ(first.value("lookahead_layers", 0), 2);
    EXPECT_EQ(effective, std::max(2, generic_settings().top_layers + 2));
    long long max_ahead = 0;
    json status = first;
    while (!finished(status)) {
        max_ahead = std::max(max_ahead, status.value("layers_ahead", 0LL));
        std::this_thread::sleep_for(10ms);
        status = stack.call("job.status").value("result", json());
    }
    EXPECT_EQ(status.value("state", ""), "done") << stack.daemon_log();
    EXPECT_LE(max_ahead, effective) << "the worker ran further ahead than the effective look-ahead";
    EXPECT_GE(max_ahead, effective - 1) << "the look-ahead should be used (the printer is the slower one)";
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

// job.layer slices the asked layer of the running job on a helper thread: a
// sphere's layer is the exact circle's disc (area within the τ-band), drawn
// as SVG on request; a layer past the top is "not found", naming the count.
TEST(EndToEnd, JobLayerAnswersWithTheSlicedLayerWhilePrinting) {
    StackOptions options;
    options.mock_speed = 5;
    Stack stack(options);
    stack.add_model("sphere.json", sphere_model(8));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    stack.wait_for_job([](const json& s) { return s.value("layer_printing", -1) >= 1 || finished(s); });
    const json answer = stack.call("job.layer", {{"index", 30}, {"svg", true}});
    ASSERT_TRUE(answer.contains("result")) << answer.dump();
    const json& layer = answer.at("result").at("layer");
    const double z = layer.at("z").get<double>(), radius2 = 64 - (z - 8) * (z - 8);
    ASSERT_EQ(layer.at("regions").size(), 1u) << "z " << z;
    const json& outer = layer.at("regions")[0].at("outer");
    double twice_area = 0;
    for (std::size_t i = 0, n = outer.size(); i < n; ++i) {
        const json &a = outer[i], &b = outer[(i + 1) % n];
        twice_area += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
    }
    const double tau = 0.02, exact = std::numbers::pi * radius2;
    EXPECT_NEAR(twice_area / 2, exact, 2 * tau * 2 * std::numbers::pi * std::sqrt(radius2)) << "z " << z;
    EXPECT_NE(answer.at("result").at("svg").get<std::string>().find("<svg xmlns="), std::string::npos);
    const json past = stack.call("job.layer", {{"index", 100000}});
    ASSERT_TRUE(past.contains("error")) << past.dump();
    EXPECT_EQ(past.at("error").at("code").get<int>(), -32002);
    EXPECT_NE(past.at("error").at("message").get<std::string>().find("the job has"), std::string::npos);
    EXPECT_EQ(stack.call("job.cancel").at("result").value("state", ""), "cancelled");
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
    stack.add_model("sphere.json", sphere_model(4));
    stack.start_daemon();
    ASSERT_TRUE(stack.call("job.start", {{"file", "sphere.json"}}).contains("result"));
    json status = stack.wait_for_job(finished, 300s);
    ASSERT_EQ(status.value("state", ""), "done") << status.dump() << stack.daemon_log();
    EXPECT_GT(status.value("resends", 0LL), 0) << "1% corruption should have caused resends";
    EXPECT_TRUE(job_commands(stack.executed_commands()) == expected_program(stack, "sphere.json"))
        << "the mock's execution log differs from lamina slice's G-code";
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

TEST(EndToEnd, AModelThatCannotBeLoadedFailsTheJobWithTheLoadersMessage) {
    Stack stack;
    stack.add_model("broken.json", "{\"format\": \"lamina-nurbs\", \"bodies\": [{\"faces\": 3}]}");
    stack.start_daemon();
    json started = stack.call("job.start", {{"file", "broken.json"}});
    ASSERT_TRUE(started.contains("result")) << "job.start answers at once; the worker loads the model";
    json status = stack.wait_for_job(finished, 20s);
    EXPECT_EQ(status.value("state", ""), "failed");
    // The loader's own message, as model.inspect reports it (−32003).
    json inspected = stack.call("model.inspect", {{"file", "broken.json"}});
    ASSERT_TRUE(inspected.contains("error")) << inspected.dump();
    EXPECT_EQ(status.value("last_error", ""), inspected.at("error").value("message", "")) << status.dump();
    EXPECT_NE(status.value("last_error", "").find("broken.json"), std::string::npos) << status.dump();
    EXPECT_EQ(status.value("lines_acknowledged", -1LL), 0);
}

// A model that takes a second or more to load (a sphere of radius 30 mm: its
// patch index holds some 80,000 tiny patches) must not stall the socket:
// job.start answers at once and job.status keeps answering while the worker
// loads it.
TEST(EndToEnd, TheSocketKeepsAnsweringWhileABigModelIsLoading) {
    Stack stack;
    // Slicing no longer waits for a whole-model subdivision (the patch index is
    // lazy), so what takes long to load is a large file: 784 small spheres,
    // megabytes of JSON to parse, check and decompose.
    Model big;
    for (int i = 0; i < 28; ++i)
        for (int j = 0; j < 28; ++j)
            big.bodies.push_back(make_sphere(Vec3{-74.25 + 5.5 * i, -74.25 + 5.5 * j, 1.5}, 1.5,
                                             "ball_" + std::to_string(i) + "_" + std::to_string(j)));
    stack.add_model("big.json", write_model_json(big));
    stack.start_daemon();
    auto t0 = std::chrono::steady_clock::now();
    json started = stack.call("job.start", {{"file", "big.json"}});
    auto start_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(started.contains("result")) << started.dump();
    EXPECT_LT(start_ms, 500) << "job.start waited for the model";
    int answered_while_loading = 0;
    double slowest_ms = 0;
    for (int i = 0; i < 400; ++i) {
        auto before = std::chrono::steady_clock::now();
        json status = stack.call("job.status").at("result");
        slowest_ms = std::max(slowest_ms,
                              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count());
        if (!status.value("loading", false)) break;
        EXPECT_EQ(status.value("state", ""), "slicing");
        EXPECT_EQ(status.value("total_layers", -1LL), 0);
        ++answered_while_loading;
        std::this_thread::sleep_for(10ms);
    }
    EXPECT_GE(answered_while_loading, 3) << "the model loaded too quickly to show the loading phase";
    std::cout << "job.status answered " << answered_while_loading << " times while the model loaded (slowest "
              << slowest_ms << " ms)\n";
    EXPECT_LT(slowest_ms, 250) << "a job.status call waited for the model load";
    json cancelled = stack.call("job.cancel");
    EXPECT_EQ(cancelled.at("result").value("state", ""), "cancelled") << cancelled.dump();
}

}  // namespace
}  // namespace lamina::e2e

// The control socket of a running laminad: every error code of CONTROL_API.md
// from the real method handlers, path traversal, the 10 MiB line, and
// laminactl's messages (no daemon; a daemon error as one line).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/model/model_json.hpp"
#include "core/nurbs/builders.hpp"
#include "daemon/control/base64.hpp"
#include "tests/daemon/control/support/socket_client.hpp"
#include "tests/e2e/support/stack.hpp"

namespace lamina::e2e {
namespace {

using nlohmann::json;

int code(const json& reply) { return reply.at("error").at("code").get<int>(); }

class DaemonSocket : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        StackOptions options;
        options.with_mock = false;
        options.port = "/nonexistent/ttyACM9";  // no printer: the daemon still serves
        stack_ = new Stack(options);
        Model model;
        model.bodies.push_back(make_box(Vec3{0, 0, 0}, Vec3{10, 10, 10}, "box"));
        stack_->add_model("box.json", write_model_json(model));
        Model ball;
        ball.bodies.push_back(make_sphere(Vec3{0, 0, 50}, 50, "ball"));
        stack_->add_model("big_ball.json", write_model_json(ball));
        stack_->add_model("broken.json", "{\"format\": \"lamina-nurbs\", \"bodies\": [{\"faces\": 3}]}");
        stack_->start_daemon();
    }
    static void TearDownTestSuite() {
        delete stack_;
        stack_ = nullptr;
    }
    static Stack* stack_;
};
Stack* DaemonSocket::stack_ = nullptr;

TEST_F(DaemonSocket, EveryMethodOfTheApiIsServed) {
    json info = stack_->call("server.info").at("result");
    std::vector<std::string> methods = info.at("methods");
    for (const char* m : {"server.info", "printer.info", "printer.ports", "printer.connect", "printer.disconnect",
                          "printer.gcode", "printer.emergency_stop", "files.list", "files.upload", "files.delete",
                          "model.inspect", "job.start", "job.status", "job.pause", "job.resume", "job.cancel",
                          "job.layer", "subscribe"})
        EXPECT_NE(std::find(methods.begin(), methods.end(), m), methods.end()) << m;
}

TEST_F(DaemonSocket, EachApplicationErrorHasItsCode) {
    EXPECT_EQ(code(stack_->call("job.pause")), -32001);
    EXPECT_EQ(stack_->call("job.pause").at("error").at("message"), "cannot pause: not printing");
    EXPECT_EQ(code(stack_->call("files.delete", {{"name", "missing.json"}})), -32002);
    EXPECT_EQ(code(stack_->call("model.inspect", {{"file", "broken.json"}})), -32003);
    // job.start does not load the model (the job's worker does, and a model it
    // cannot load fails the job: print_test.cpp), so −32003 comes from model.inspect.
    EXPECT_EQ(code(stack_->call("job.start", {{"file", "box.json"}})), -32004) << "no printer is connected";
    EXPECT_EQ(code(stack_->call("printer.gcode", {{"script", {"M105"}}})), -32004);
    EXPECT_EQ(code(stack_->call("files.upload", {{"name", "../escape.json"}, {"offset", 0}, {"data", ""}, {"final", true}})),
              -32005);
    EXPECT_EQ(code(stack_->call("job.start", {{"file", "../../etc/passwd"}})), -32005);
    EXPECT_EQ(code(stack_->call("job.start", json::object())), -32602);
    EXPECT_EQ(code(stack_->call("job.start", {{"file", "box.json"}, {"profile", "no-such-printer"}})), -32602);
    EXPECT_EQ(code(stack_->call("no.such")), -32601);
}

TEST_F(DaemonSocket, GarbageAndATenMebibyteLineLeaveTheDaemonServing) {
    lamina::testing::SocketClient client(stack_->socket());
    client.send_raw("\x01\x02 garbage\n");
    EXPECT_EQ(code(json::parse(*client.read_line())), -32700);
    client.send_raw("{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"files.list\",\"params\":{\"pad\":\"" +
                    std::string(10u << 20, 'z') + "\"}}\n");
    EXPECT_EQ(code(json::parse(*client.read_line())), -32006);
    EXPECT_TRUE(client.call("files.list").contains("result"));
    EXPECT_TRUE(stack_->call("server.info").contains("result"));
}

TEST_F(DaemonSocket, AnUploadedModelIsListedAndCanBeInspected) {
    Model model;
    model.bodies.push_back(make_sphere(Vec3{0, 0, 3}, 3, "ball"));
    std::string text = write_model_json(model);
    std::string half = text.substr(0, text.size() / 2), rest = text.substr(text.size() / 2);
    EXPECT_TRUE(stack_->call("files.upload", {{"name", "ball.json"}, {"offset", 0}, {"data", encode_base64(half)}}).contains("result"));
    json last = stack_->call("files.upload", {{"name", "ball.json"}, {"offset", half.size()}, {"data", encode_base64(rest)}, {"final", true}});
    EXPECT_EQ(last.at("result").at("stored"), text.size());
    json inspect = stack_->call("model.inspect", {{"file", "ball.json"}}).at("result");
    EXPECT_EQ(inspect.at("bodies").size(), 1u);
    EXPECT_GT(inspect.at("tiny_patches").get<long long>(), 0);
    EXPECT_TRUE(inspect.at("tiny_patches_counted_all").get<bool>());
}

// model.inspect loads and counts on a helper thread: while it works, the
// event loop (which feeds the printer during a print) goes on answering.
TEST_F(DaemonSocket, InspectingABigModelDoesNotHoldUpOtherRequests) {
    lamina::testing::SocketClient slow(stack_->socket());
    // At τ = 0.0005 a 100 mm sphere has far more tiny patches than a report
    // counts: a few seconds of counting before the answer.
    ASSERT_TRUE(slow.send_raw(R"({"jsonrpc":"2.0","id":7,"method":"model.inspect",)"
                              R"("params":{"file":"big_ball.json","tolerance":0.0005}})"
                              "\n"));
    EXPECT_TRUE(stack_->call("server.info").contains("result"));
    EXPECT_EQ(slow.read_line(std::chrono::milliseconds(1)), std::nullopt)
        << "server.info was answered while model.inspect was still counting";
    const std::optional<std::string> answer = slow.read_line(std::chrono::milliseconds(120000));
    ASSERT_TRUE(answer.has_value());
    const json result = json::parse(*answer).at("result");
    EXPECT_FALSE(result.at("tiny_patches_counted_all").get<bool>());
    EXPECT_GE(result.at("tiny_patches").get<long long>(), 1000000);
}

TEST_F(DaemonSocket, LaminactlPrintsADaemonErrorAsOneLineAndFails) {
    RunResult r = run({binary("daemon/laminactl/laminactl"), "--socket", stack_->socket(), "pause"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "laminactl: cannot pause: not printing (error -32001)\n");
}

TEST(Laminactl, SaysClearlyWhenNoDaemonIsListening) {
    RunResult r = run({binary("daemon/laminactl/laminactl"), "--socket", "/nonexistent/lamina.sock", "status"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no daemon is listening on /nonexistent/lamina.sock"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST(Laminad, AConfigurationErrorNamesTheKeyAndExitsWith2) {
    std::string path = (std::filesystem::temp_directory_path() / "lamina-bad-config.json").string();
    std::ofstream(path) << R"({"printer": {"port": "mock", "bauds": 115200}})";
    RunResult r = run({binary("daemon/laminad/laminad"), "--config", path});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("printer.bauds: unknown key"), std::string::npos) << r.err;
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace lamina::e2e

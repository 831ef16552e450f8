// ControlServer: the control socket's transport rules (CONTROL_API.md) with
// a few test methods: error codes of the envelope, batches, notifications,
// limits (oversized lines, garbage, slow and many clients), mode 0660 and
// socket activation.
#include "daemon/control/control_server.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <filesystem>
#include <future>
#include <thread>

#include "tests/daemon/control/support/socket_client.hpp"

namespace lamina::control {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::SocketClient;

class ControlServerTest : public ::testing::Test {
protected:
    void SetUp() override {
        path_ = (std::filesystem::temp_directory_path() /
                 ("lamina-ctl-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".sock"))
                    .string();
        // Sun paths are short; fall back to a shorter name when needed.
        if (path_.size() > 100) path_ = "/tmp/lamina-ctl-" + std::to_string(::getpid()) + ".sock";
        // {"method":"echo","params":{"text":"hi"}} → {"text":"hi"}
        methods_.add_immediate("echo", false, [](const CallContext&, const rpc::Params& p) {
            return json{{"text", p.string("text")}};
        });
        methods_.add_immediate("state.change", true, [](const CallContext& c, const rpc::Params&) {
            return json{{"uid", c.peer.uid}, {"pid", c.peer.pid}};
        });
        // Answers after a delay, without blocking the loop.
        methods_.add("later", Method{[this](const CallContext&, const rpc::Params&, Responder respond) {
                                         auto timer = std::make_shared<asio::steady_timer>(io_, 50ms);
                                         timer->async_wait([timer, respond](std::error_code) {
                                             respond.result("late");
                                         });
                                     },
                                     false});
        methods_.add_immediate("fails", false, [](const CallContext&, const rpc::Params&) -> json {
            throw rpc::RpcError(rpc::wrong_state, "cannot pause: not printing");
        });
    }

    void start(ServerOptions options = {}) {
        if (options.socket_path.empty()) options.socket_path = path_;
        server_ = std::make_unique<ControlServer>(io_, methods_, options);
        server_->start();
        thread_ = std::thread([this] { io_.run(); });
    }

    void TearDown() override {
        if (server_) asio::post(io_, [this] { server_->stop(); });
        work_.reset();
        io_.stop();
        if (thread_.joinable()) thread_.join();
        server_.reset();
        std::filesystem::remove(path_);
    }

    void notify_on_loop(const std::string& topic, json params) {
        std::promise<void> done;
        asio::post(io_, [&] {
            server_->notify(topic, std::move(params));
            done.set_value();
        });
        done.get_future().wait();
    }

    std::string path_;
    asio::io_context io_;
    asio::executor_work_guard<asio::io_context::executor_type> work_ = asio::make_work_guard(io_);
    MethodTable methods_;
    std::unique_ptr<ControlServer> server_;
    std::thread thread_;
};

int error_code(const json& reply) { return reply.at("error").at("code").get<int>(); }

TEST_F(ControlServerTest, ACallGetsItsResultWithItsId) {
    start();
    SocketClient client(path_);
    ASSERT_TRUE(client.connected());
    json reply = client.call("echo", {{"text", "hi"}}, 42);
    EXPECT_EQ(reply.at("jsonrpc"), "2.0");
    EXPECT_EQ(reply.at("id"), 42);
    EXPECT_EQ(reply.at("result").at("text"), "hi");
}

TEST_F(ControlServerTest, GarbageIsAParseErrorAndTheConnectionStaysUsable) {
    start();
    SocketClient client(path_);
    client.send_raw("this is { not json\n");
    auto line = client.read_line();
    ASSERT_TRUE(line);
    json reply = json::parse(*line);
    EXPECT_EQ(error_code(reply), -32700);
    EXPECT_TRUE(reply.at("id").is_null());
    EXPECT_EQ(client.call("echo", {{"text", "still here"}}).at("result").at("text"), "still here");
}

TEST_F(ControlServerTest, EnvelopeErrorsHaveTheirCodes) {
    start();
    SocketClient client(path_);
    client.send_raw(R"({"jsonrpc":"1.0","id":1,"method":"echo"})" "\n");
    EXPECT_EQ(error_code(json::parse(*client.read_line())), -32600);
    client.send_raw(R"({"jsonrpc":"2.0","id":2,"method":7})" "\n");
    EXPECT_EQ(error_code(json::parse(*client.read_line())), -32600);
    client.send_raw("42\n");
    EXPECT_EQ(error_code(json::parse(*client.read_line())), -32600);
    json unknown = client.call("no.such.method", json::object(), 3);
    EXPECT_EQ(error_code(unknown), -32601);
    EXPECT_NE(unknown.at("error").at("message").get<std::string>().find("no.such.method"), std::string::npos);
    json missing = client.call("echo", json::object(), 4);
    EXPECT_EQ(error_code(missing), -32602);
    EXPECT_NE(missing.at("error").at("message").get<std::string>().find("text"), std::string::npos)
        << "invalid params must name the parameter";
    json wrong_type = client.call("echo", {{"text", 5}}, 5);
    EXPECT_EQ(error_code(wrong_type), -32602);
    json app = client.call("fails", json::object(), 6);
    EXPECT_EQ(error_code(app), -32001);
    EXPECT_EQ(app.at("error").at("message"), "cannot pause: not printing");
}

TEST_F(ControlServerTest, ABatchIsAnsweredAsOneArrayInOrderWithoutNotifications) {
    start();
    SocketClient client(path_);
    client.send_raw(R"([{"jsonrpc":"2.0","id":1,"method":"later"},)"
                    R"({"jsonrpc":"2.0","method":"echo","params":{"text":"n"}},)"
                    R"({"jsonrpc":"2.0","id":3,"method":"echo","params":{"text":"c"}},)"
                    R"({"jsonrpc":"2.0","id":4,"method":"nope"}])" "\n");
    json reply = json::parse(*client.read_line());
    ASSERT_TRUE(reply.is_array());
    ASSERT_EQ(reply.size(), 3u);
    EXPECT_EQ(reply[0].at("result"), "late");
    EXPECT_EQ(reply[1].at("result").at("text"), "c");
    EXPECT_EQ(error_code(reply[2]), -32601);
    client.send_raw("[]\n");
    EXPECT_EQ(error_code(json::parse(*client.read_line())), -32600);
}

TEST_F(ControlServerTest, ANotificationGetsNoReply) {
    start();
    SocketClient client(path_);
    client.send_raw(R"({"jsonrpc":"2.0","method":"echo","params":{"text":"x"}})" "\n");
    EXPECT_FALSE(client.read_line(200ms).has_value());
}

TEST_F(ControlServerTest, AnOversizedLineIsRefusedAndTheConnectionStaysUsable) {
    ServerOptions options;
    options.limits.max_request_bytes = 1 << 20;
    start(options);
    SocketClient big(path_);
    SocketClient other(path_);
    std::string huge = R"({"jsonrpc":"2.0","id":1,"method":"echo","params":{"text":")" +
                       std::string(10u << 20, 'a') + "\"}}\n";
    auto writer = std::async(std::launch::async, [&] { return big.send_raw(huge); });
    // While the 10 MiB line streams in, another client is served.
    EXPECT_EQ(other.call("echo", {{"text", "served"}}).at("result").at("text"), "served");
    auto line = big.read_line();
    ASSERT_TRUE(line);
    EXPECT_EQ(error_code(json::parse(*line)), -32006);
    EXPECT_TRUE(writer.get());
    EXPECT_EQ(big.call("echo", {{"text", "after"}}, 2).at("result").at("text"), "after");
    EXPECT_EQ(other.call("echo", {{"text", "again"}}).at("result").at("text"), "again");
}

TEST_F(ControlServerTest, FiftyConcurrentClientsAllGetTheirAnswers) {
    start();
    std::vector<std::future<bool>> results;
    for (int i = 0; i < 50; ++i) {
        results.push_back(std::async(std::launch::async, [this, i] {
            SocketClient client(path_);
            if (!client.connected()) return false;
            for (int k = 0; k < 5; ++k) {
                std::string text = std::to_string(i) + "/" + std::to_string(k);
                json reply = client.call(k % 2 ? "later" : "echo", {{"text", text}}, k);
                if (!reply.is_object() || reply.at("id") != k) return false;
                if (k % 2 == 0 && reply.at("result").at("text") != text) return false;
            }
            return true;
        }));
    }
    int ok = 0;
    for (auto& r : results) ok += r.get() ? 1 : 0;
    EXPECT_EQ(ok, 50);
}

TEST_F(ControlServerTest, NotificationsCarryAMonotonicSeqAndATimestampForSubscribedTopicsOnly) {
    start();
    SocketClient job(path_);
    SocketClient temperature(path_);
    EXPECT_EQ(job.call("subscribe", {{"topics", {"job"}}}).at("result").at("topics"), json({"job"}));
    temperature.call("subscribe", {{"topics", {"temperature"}}});
    EXPECT_EQ(error_code(job.call("subscribe", {{"topics", {"weather"}}})), -32602);
    notify_on_loop("job", {{"state", "printing"}});
    notify_on_loop("temperature", {{"hotend", 200.5}});
    notify_on_loop("job", {{"state", "done"}});
    json first = json::parse(*job.read_line());
    json second = json::parse(*job.read_line());
    EXPECT_EQ(first.at("method"), "notify.job");
    EXPECT_FALSE(first.contains("id"));
    EXPECT_EQ(first.at("params").at("state"), "printing");
    EXPECT_EQ(second.at("params").at("state"), "done");
    EXPECT_LT(first.at("params").at("seq").get<long long>(), second.at("params").at("seq").get<long long>());
    EXPECT_GT(first.at("params").at("timestamp").get<double>(), 1.6e9);
    json t = json::parse(*temperature.read_line());
    EXPECT_EQ(t.at("method"), "notify.temperature");
    EXPECT_FALSE(temperature.read_line(100ms).has_value()) << "not subscribed to job";
}

TEST_F(ControlServerTest, AClientThatStopsReadingIsDroppedAndOthersAreStillServed) {
    ServerOptions options;
    options.limits.max_pending_output_bytes = 256 << 10;
    options.limits.write_stall_timeout = 1000ms;
    start(options);
    SocketClient sleeper(path_);
    SocketClient other(path_);
    sleeper.call("subscribe", {{"topics", {"log"}}});
    std::string text(4096, 'x');
    for (int i = 0; i < 400; ++i) notify_on_loop("log", {{"line", text}});
    EXPECT_EQ(other.call("echo", {{"text", "ok"}}).at("result").at("text"), "ok");
    EXPECT_TRUE(sleeper.closed_by_peer(5000ms)) << "the non-reading client must be dropped";
    EXPECT_EQ(other.call("echo", {{"text", "ok"}}).at("result").at("text"), "ok");
}

TEST_F(ControlServerTest, PeerCredentialsAreKnownForEveryCall) {
    start();
    SocketClient client(path_);
    json reply = client.call("state.change");
    EXPECT_EQ(reply.at("result").at("uid"), ::getuid());
    EXPECT_EQ(reply.at("result").at("pid"), ::getpid());
}

TEST_F(ControlServerTest, TheSocketFileIsMode0660) {
    start();
    struct stat info {};
    ASSERT_EQ(::stat(path_.c_str(), &info), 0);
    EXPECT_TRUE(S_ISSOCK(info.st_mode));
    EXPECT_EQ(info.st_mode & 0777, 0660u);
}

TEST_F(ControlServerTest, ASocketHandedOverBySystemdIsServed) {
    int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path_.c_str(), sizeof address.sun_path - 1);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    ASSERT_EQ(::listen(fd, 16), 0);
    ServerOptions options;
    options.socket_path = "/nonexistent/never-bound.sock";
    options.activated_fd = fd;
    start(options);
    SocketClient client(path_);
    EXPECT_EQ(client.call("echo", {{"text", "activated"}}).at("result").at("text"), "activated");
}

}  // namespace
}  // namespace lamina::control

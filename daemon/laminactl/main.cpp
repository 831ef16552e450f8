// laminactl: the command-line client of laminad's control socket. Each
// command is one function below; errors (no daemon, a refused request) are
// one clear line on stderr and a non-zero exit: 1 for a runtime failure or a
// daemon error, 2 for bad usage.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>

#include "daemon/common/arguments.hpp"
#include "daemon/common/file_io.hpp"
#include "daemon/control/base64.hpp"
#include "daemon/laminactl/progress_view.hpp"
#include "daemon/laminactl/rpc_client.hpp"

namespace lamina::ctl {
namespace {

using nlohmann::json;

constexpr const char* usage_text =
    "usage: laminactl [--socket PATH] COMMAND [ARGS]\n"
    "commands:\n"
    "  status [--json]                       the printer and the current (or last) job\n"
    "  print FILE [--profile P] [--material M] [--set key=value]... [--watch]\n"
    "                                        print a model from the models folder, or a local file (uploaded first)\n"
    "  pause | resume | cancel | estop       control the running job / emergency stop\n"
    "  upload PATH                           copy a model into the models folder\n"
    "  files                                 list the models folder\n"
    "  ports                                 serial ports and USB printer boards\n"
    "  connect [PORT]                        connect the printer\n"
    "  gcode LINE...                         send G-code lines, print the replies\n"
    "  layer N [--svg OUT.svg]               a sliced layer of the current job\n"
    "  watch                                 follow the job until it ends\n";

struct Context {
    std::string socket;
    std::vector<std::string> args;  // after the command name
};

std::string upload(RpcClient& client, const std::string& path) {
    std::string bytes = read_file(path);
    std::string name = std::filesystem::path(path).filename().string();
    constexpr std::size_t chunk = 512 * 1024;
    std::size_t offset = 0;
    do {
        std::size_t n = std::min(chunk, bytes.size() - offset);
        client.call("files.upload", {{"name", name},
                                     {"offset", offset},
                                     {"data", encode_base64(std::string_view(bytes).substr(offset, n))},
                                     {"final", offset + n >= bytes.size()}});
        offset += n;
    } while (offset < bytes.size());
    return name;
}

bool is_finished(const json& status) {
    std::string s = status.value("state", std::string());
    return s == "done" || s == "failed" || s == "cancelled";
}

// Follows the job until it ends; exit 0 when it is done.
int watch_job(RpcClient& client) {
    ProgressView view(std::cout, ::isatty(STDOUT_FILENO) == 1);
    client.call("subscribe", {{"topics", {"job", "layer"}}});
    json status = client.call("job.status");
    if (status.value("state", std::string()) == "idle") {
        std::cout << "no job\n";
        return 0;
    }
    while (!is_finished(status)) {
        view.show(status);
        client.next_notification(std::chrono::milliseconds(500));
        status = client.call("job.status");
    }
    view.summary(status);
    return status.value("state", std::string()) == "done" ? 0 : 1;
}

int cmd_status(const Context& c) {
    Arguments a;
    a.flag("--json");
    a.parse(c.args);
    RpcClient client(c.socket);
    json printer = client.call("printer.info");
    json job = client.call("job.status");
    if (a.has("--json")) {
        std::cout << json{{"printer", printer}, {"job", job}}.dump(2) << "\n";
        return 0;
    }
    std::cout << "printer: " << printer.value("state", std::string()) << " on " << printer.value("port", std::string());
    if (!printer.value("firmware_name", std::string()).empty()) std::cout << " (" << printer["firmware_name"].get<std::string>() << ")";
    std::cout << "\n";
    if (job.value("id", 0) == 0) {
        std::cout << "job: none yet\n";
        return 0;
    }
    std::cout << "job " << job.value("id", 0) << ": " << job.value("file", std::string()) << ", "
              << ProgressView::plain_line(job) << ", " << ProgressView::duration(job.value("elapsed_s", 0.0))
              << " elapsed\n";
    if (!job.value("last_error", std::string()).empty())
        std::cout << "  stopped because: " << job["last_error"].get<std::string>() << "\n";
    return 0;
}

int cmd_print(const Context& c) {
    Arguments a;
    a.value("--profile").value("--material").repeated("--set").flag("--watch");
    a.parse(c.args);
    if (a.positional().size() != 1) throw UsageError("print takes one FILE");
    std::string file = a.positional().front();
    json settings = json::object();
    for (const std::string& assignment : a.all("--set")) {
        auto eq = assignment.find('=');
        if (eq == std::string::npos || eq == 0) throw UsageError("--set " + assignment + ": expected key=value");
        settings[assignment.substr(0, eq)] = assignment.substr(eq + 1);
    }
    RpcClient client(c.socket);
    if (std::filesystem::is_regular_file(file)) file = upload(client, file);
    json params{{"file", file}, {"settings", settings}};
    if (auto p = a.get("--profile")) params["profile"] = *p;
    if (auto m = a.get("--material")) params["material"] = *m;
    json started = client.call("job.start", params);
    std::cout << "job " << started.value("job", 0) << ": printing " << file << "\n";
    return a.has("--watch") ? watch_job(client) : 0;
}

int simple_call(const Context& c, const std::string& method, const std::string& done) {
    if (!c.args.empty()) throw UsageError("unexpected argument '" + c.args.front() + "'");
    RpcClient client(c.socket);
    json result = client.call(method);
    std::cout << done;
    if (result.is_object() && result.contains("state")) std::cout << " (" << result["state"].get<std::string>() << ")";
    std::cout << "\n";
    return 0;
}

int cmd_upload(const Context& c) {
    if (c.args.size() != 1) throw UsageError("upload takes one PATH");
    RpcClient client(c.socket);
    std::cout << "uploaded " << upload(client, c.args.front()) << "\n";
    return 0;
}

int cmd_files(const Context& c) {
    RpcClient client(c.socket);
    json result = client.call("files.list");
    for (const json& f : result.at("files")) std::cout << f.at("name").get<std::string>() << "\t" << f.at("size") << " bytes\n";
    if (result.at("files").empty()) std::cout << "(no models in " << result.value("folder", std::string()) << ")\n";
    return 0;
}

int cmd_ports(const Context& c) {
    RpcClient client(c.socket);
    json result = client.call("printer.ports");
    for (const json& p : result.at("ports"))
        std::cout << p.value("path", std::string()) << "\t" << p.value("id", std::string("-")) << "\t"
                  << (p.value("looks_like_printer", false) ? p.value("board", std::string("printer")) : "not a known board")
                  << "\n";
    if (result.at("ports").empty()) std::cout << "no serial ports found\n";
    if (!result.value("note", std::string()).empty()) std::cout << "note: " << result["note"].get<std::string>() << "\n";
    return 0;
}

int cmd_connect(const Context& c) {
    if (c.args.size() > 1) throw UsageError("connect takes at most one PORT");
    RpcClient client(c.socket);
    json params = json::object();
    if (!c.args.empty()) params["port"] = c.args.front();
    json info = client.call("printer.connect", params);
    std::cout << "connected to " << info.value("port", std::string()) << " (" << info.value("firmware_name", std::string()) << ")\n";
    return 0;
}

int cmd_gcode(const Context& c) {
    if (c.args.empty()) throw UsageError("gcode takes one or more lines, e.g. laminactl gcode M105");
    RpcClient client(c.socket);
    json result = client.call("printer.gcode", {{"script", c.args}});
    for (const json& line : result.at("replies")) std::cout << line.get<std::string>() << "\n";
    return 0;
}

int cmd_layer(const Context& c) {
    Arguments a;
    a.value("--svg");
    a.parse(c.args);
    if (a.positional().size() != 1) throw UsageError("layer takes one index N");
    long long index = Arguments::parse_integer(a.positional().front(), "layer N");
    RpcClient client(c.socket);
    json result = client.call("job.layer", {{"index", index}, {"svg", a.has("--svg")}});
    if (auto svg = a.get("--svg")) {
        write_file_atomically(*svg, result.at("svg").get<std::string>());
        std::cout << "layer " << index << " written to " << *svg << "\n";
    } else {
        std::cout << result.at("layer").dump(2) << "\n";
    }
    return 0;
}

int cmd_watch(const Context& c) {
    RpcClient client(c.socket);
    return watch_job(client);
}

const std::map<std::string, std::function<int(const Context&)>>& commands() {
    static const std::map<std::string, std::function<int(const Context&)>> all{
        {"status", cmd_status},
        {"print", cmd_print},
        {"pause", [](const Context& c) { return simple_call(c, "job.pause", "paused"); }},
        {"resume", [](const Context& c) { return simple_call(c, "job.resume", "resumed"); }},
        {"cancel", [](const Context& c) { return simple_call(c, "job.cancel", "cancelled"); }},
        {"estop", [](const Context& c) { return simple_call(c, "printer.emergency_stop", "emergency stop sent"); }},
        {"upload", cmd_upload},
        {"files", cmd_files},
        {"ports", cmd_ports},
        {"connect", cmd_connect},
        {"gcode", cmd_gcode},
        {"layer", cmd_layer},
        {"watch", cmd_watch},
    };
    return all;
}

}  // namespace
}  // namespace lamina::ctl

int main(int argc, char** argv) {
    using namespace lamina::ctl;
    std::vector<std::string> args(argv + 1, argv + argc);
    Context context;
    const char* env = std::getenv("LAMINA_SOCKET");
    context.socket = env ? env : "/run/lamina/control.sock";
    std::size_t i = 0;
    for (; i < args.size() && args[i].rfind("--", 0) == 0; ++i) {
        if (args[i] == "--help") {
            std::cout << usage_text;
            return 0;
        }
        if (args[i] == "--socket" && i + 1 < args.size()) context.socket = args[++i];
        else if (args[i].rfind("--socket=", 0) == 0) context.socket = args[i].substr(9);
        else {
            std::cerr << "laminactl: unknown option '" << args[i] << "'\n" << usage_text;
            return 2;
        }
    }
    if (i >= args.size()) {
        std::cerr << usage_text;
        return 2;
    }
    auto command = commands().find(args[i]);
    if (command == commands().end()) {
        std::cerr << "laminactl: unknown command '" << args[i] << "' (see laminactl --help)\n";
        return 2;
    }
    context.args.assign(args.begin() + static_cast<long>(i) + 1, args.end());
    try {
        return command->second(context);
    } catch (const lamina::UsageError& e) {
        std::cerr << "laminactl " << args[i] << ": " << e.what() << "\n";
        return 2;
    } catch (const ClientError& e) {
        std::cerr << "laminactl: " << e.what();
        if (e.code() != 0) std::cerr << " (error " << e.code() << ")";
        std::cerr << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "laminactl: " << e.what() << "\n";
        return 1;
    }
}

// See daemon_config.hpp. Each object is read by a small function that first
// refuses keys it does not know, then checks each value it takes.
#include "daemon/config/daemon_config.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "daemon/common/file_io.hpp"
#include "daemon/common/log.hpp"

namespace lamina {

namespace {
using nlohmann::json;

class Reader {
public:
    Reader(std::string source, std::string base_dir)
        : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw ConfigError(source_ + ": " + key + ": " + what);
    }

    void refuse_unknown(const json& object, const std::string& prefix,
                        const std::set<std::string>& known) const {
        if (!object.is_object()) fail(prefix.empty() ? "(top level)" : prefix, "must be an object");
        for (const auto& [key, value] : object.items()) {
            if (!known.contains(key)) {
                std::string names;
                for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
                fail(prefix + key, "unknown key (known: " + names + ")");
            }
        }
    }

    std::string text(const json& object, const std::string& key, const std::string& path,
                     const std::string& fallback) const {
        if (!object.contains(key)) return fallback;
        const json& value = object.at(key);
        if (!value.is_string()) fail(path, "must be a string");
        std::string s = value.get<std::string>();
        if (s.empty()) fail(path, "must not be empty");
        return s;
    }

    long long integer(const json& object, const std::string& key, const std::string& path,
                      long long fallback, long long lo, long long hi) const {
        if (!object.contains(key)) return fallback;
        const json& value = object.at(key);
        if (!value.is_number_integer()) fail(path, "must be an integer");
        long long n = value.get<long long>();
        if (n < lo || n > hi)
            fail(path, std::to_string(n) + " is out of range [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
        return n;
    }

    bool boolean(const json& object, const std::string& key, const std::string& path, bool fallback) const {
        if (!object.contains(key)) return fallback;
        const json& value = object.at(key);
        if (!value.is_boolean()) fail(path, "must be true or false");
        return value.get<bool>();
    }

    double number(const json& object, const std::string& key, const std::string& path,
                  double fallback, double lo, double hi) const {
        if (!object.contains(key)) return fallback;
        const json& value = object.at(key);
        if (!value.is_number()) fail(path, "must be a number");
        double x = value.get<double>();
        if (!(x >= lo && x <= hi))
            fail(path, value.dump() + " is out of range [" + json(lo).dump() + ", " + json(hi).dump() + "]");
        return x;
    }

    std::string path(const json& object, const std::string& key, const std::string& path_name,
                     const std::string& fallback) const {
        std::string p = text(object, key, path_name, fallback);
        if (p.find('\0') != std::string::npos) fail(path_name, "contains a NUL byte");
        if (std::filesystem::path(p).is_relative() && !base_dir_.empty())
            p = (std::filesystem::path(base_dir_) / p).lexically_normal().string();
        return p;
    }

private:
    std::string source_;
    std::string base_dir_;
};

constexpr std::array<unsigned, 11> standard_bauds{9600,   19200,  38400,  57600,  115200, 230400,
                                                  250000, 460800, 500000, 921600, 1000000};

MockPrinterConfig read_mock(const Reader& r, const json& object) {
    r.refuse_unknown(object, "printer.mock.", {"speed_factor", "faults"});
    MockPrinterConfig mock;
    mock.speed_factor = r.number(object, "speed_factor", "printer.mock.speed_factor", 1, 0.01, 10000);
    if (object.contains("faults")) {
        if (!object.at("faults").is_string()) r.fail("printer.mock.faults", "must be a string");
        mock.faults = object.at("faults").get<std::string>();
    }
    return mock;
}

PrinterConfig read_printer(const Reader& r, const json& object) {
    r.refuse_unknown(object, "printer.", {"port", "baud", "profile", "material", "window", "reconnect", "mock"});
    PrinterConfig printer;
    printer.port = r.text(object, "port", "printer.port", printer.port);
    if (printer.port != "auto" && printer.port != "mock" && printer.port.front() != '/')
        r.fail("printer.port", "'" + printer.port + "' is neither a device path (/dev/…), 'auto' nor 'mock'");
    long long baud = r.integer(object, "baud", "printer.baud", printer.baud, 1, 4000000);
    if (std::find(standard_bauds.begin(), standard_bauds.end(), static_cast<unsigned>(baud)) ==
        standard_bauds.end())
        r.fail("printer.baud", std::to_string(baud) + " is not a standard baud rate");
    printer.baud = static_cast<unsigned>(baud);
    printer.profile = r.text(object, "profile", "printer.profile", printer.profile);
    printer.material = r.text(object, "material", "printer.material", printer.material);
    printer.window = static_cast<int>(r.integer(object, "window", "printer.window", printer.window, 1, 64));
    printer.reconnect = r.boolean(object, "reconnect", "printer.reconnect", printer.reconnect);
    if (object.contains("mock")) printer.mock = read_mock(r, object.at("mock"));
    return printer;
}
}  // namespace

DaemonConfig parse_daemon_config(std::string_view text, const std::string& source,
                                 const std::string& base_dir) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        throw ConfigError(source + ": not valid JSON: " + e.what());
    }
    Reader r(source, base_dir);
    r.refuse_unknown(root, "", {"printer", "socket", "models_dir", "state_dir", "lookahead_layers",
                                "log_level", "max_request_bytes"});
    DaemonConfig config;
    config.source = source;
    if (root.contains("printer")) config.printer = read_printer(r, root.at("printer"));
    config.socket = r.path(root, "socket", "socket", config.socket);
    config.models_dir = r.path(root, "models_dir", "models_dir", config.models_dir);
    config.state_dir = r.path(root, "state_dir", "state_dir", config.state_dir);
    config.lookahead_layers =
        static_cast<int>(r.integer(root, "lookahead_layers", "lookahead_layers", config.lookahead_layers, 1, 200));
    config.log_level = r.text(root, "log_level", "log_level", config.log_level);
    if (!parse_log_level(config.log_level))
        r.fail("log_level", "'" + config.log_level + "' is not one of debug, info, warning, error");
    config.max_request_bytes = static_cast<std::size_t>(
        r.integer(root, "max_request_bytes", "max_request_bytes",
                  static_cast<long long>(config.max_request_bytes), 4096, 64LL << 20));
    return config;
}

DaemonConfig load_daemon_config(const std::string& path) {
    std::string text;
    try {
        text = read_file(path);
    } catch (const std::exception& e) {
        throw ConfigError(e.what());
    }
    std::string base = std::filesystem::path(path).parent_path().string();
    return parse_daemon_config(text, path, base);
}

std::string default_config_path() {
    if (std::filesystem::exists(LAMINA_INSTALLED_CONFIG)) return LAMINA_INSTALLED_CONFIG;
    if (std::filesystem::exists(LAMINA_SOURCE_CONFIG)) return LAMINA_SOURCE_CONFIG;
    return "";
}

}  // namespace lamina

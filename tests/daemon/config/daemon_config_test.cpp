// parse_daemon_config: lamina.json as FORMATS.md documents it; every error
// names the key.
#include "daemon/config/daemon_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "daemon/common/file_io.hpp"

namespace lamina {
namespace {

std::string error_of(const std::string& text) {
    try {
        parse_daemon_config(text, "lamina.json", "/etc/lamina");
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(DaemonConfig, TheDocumentedDefaultFileParsesToTheDocumentedValues) {
    DaemonConfig c = load_daemon_config(LAMINA_SOURCE_DIR "/config/lamina.json");
    EXPECT_EQ(c.printer.port, "auto");
    EXPECT_EQ(c.printer.baud, 115200u);
    EXPECT_EQ(c.printer.profile, "generic-i3");
    EXPECT_EQ(c.printer.window, 3);
    EXPECT_TRUE(c.printer.reconnect);
    EXPECT_EQ(c.socket, "/run/lamina/control.sock");
    EXPECT_EQ(c.models_dir, "/var/lib/lamina/models");
    EXPECT_EQ(c.state_dir, "/var/lib/lamina");
    EXPECT_EQ(c.lookahead_layers, 4);
    EXPECT_EQ(c.log_level, "info");
}

TEST(DaemonConfig, AnEmptyObjectGivesTheDefaults) {
    DaemonConfig c = parse_daemon_config("{}", "x", "");
    EXPECT_EQ(c.printer.port, "auto");
    EXPECT_EQ(c.max_request_bytes, 1u << 20);
}

TEST(DaemonConfig, UnknownKeysAreRefusedByName) {
    EXPECT_NE(error_of(R"({"lookahead": 4})").find("lookahead: unknown key"), std::string::npos);
    EXPECT_NE(error_of(R"({"printer": {"bauds": 9600}})").find("printer.bauds: unknown key"), std::string::npos);
    EXPECT_NE(error_of(R"({"printer": {"mock": {"speed": 2}}})").find("printer.mock.speed"), std::string::npos);
}

TEST(DaemonConfig, EveryValueIsChecked) {
    EXPECT_NE(error_of(R"({"printer": {"baud": 12345}})").find("printer.baud: 12345 is not a standard baud rate"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"printer": {"baud": "fast"}})").find("printer.baud: must be an integer"), std::string::npos);
    EXPECT_NE(error_of(R"({"printer": {"port": "ttyUSB0"}})").find("printer.port"), std::string::npos);
    EXPECT_NE(error_of(R"({"printer": {"window": 0}})").find("printer.window: 0 is out of range"), std::string::npos);
    EXPECT_NE(error_of(R"({"printer": {"reconnect": "yes"}})").find("printer.reconnect: must be true or false"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"lookahead_layers": 0})").find("lookahead_layers"), std::string::npos);
    EXPECT_NE(error_of(R"({"log_level": "loud"})").find("log_level: 'loud'"), std::string::npos);
    EXPECT_NE(error_of(R"({"socket": ""})").find("socket: must not be empty"), std::string::npos);
    EXPECT_NE(error_of(R"({"models_dir": 3})").find("models_dir: must be a string"), std::string::npos);
    EXPECT_NE(error_of(R"({"printer": []})").find("printer"), std::string::npos);
    EXPECT_NE(error_of("{").find("lamina.json: not valid JSON"), std::string::npos);
}

TEST(DaemonConfig, PortAcceptsAPathAutoAndMock) {
    for (std::string port : {"/dev/ttyACM0", "auto", "mock"})
        EXPECT_EQ(parse_daemon_config(R"({"printer": {"port": ")" + port + "\"}}", "x", "").printer.port, port);
}

TEST(DaemonConfig, RelativePathsAreTakenFromTheConfigFilesFolder) {
    DaemonConfig c = parse_daemon_config(R"({"socket": "run/control.sock", "models_dir": "/abs/models"})", "x",
                                         "/srv/lamina");
    EXPECT_EQ(c.socket, "/srv/lamina/run/control.sock");
    EXPECT_EQ(c.models_dir, "/abs/models");
}

TEST(DaemonConfig, AMissingFileIsAConfigErrorWithThePath) {
    try {
        load_daemon_config("/nonexistent/lamina.json");
        FAIL();
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/lamina.json"), std::string::npos);
    }
}

// config/schema/lamina.schema.json documents exactly the keys the loader
// reads: a file made of every documented key at its documented default
// parses to the built-in defaults, and the loader refuses anything else.
nlohmann::json defaults_of(const nlohmann::json& properties) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, property] : properties.items())
        object[key] = property.contains("properties") ? defaults_of(property.at("properties")) : property.at("default");
    return object;
}

TEST(DaemonConfig, TheSchemaDocumentsEveryKeyWithTheLoadersDefault) {
    auto schema = nlohmann::json::parse(read_file(LAMINA_SOURCE_DIR "/config/schema/lamina.schema.json"));
    nlohmann::json file = defaults_of(schema.at("properties"));
    DaemonConfig documented = parse_daemon_config(file.dump(), "lamina.json", "/etc/lamina");
    DaemonConfig built_in = parse_daemon_config("{}", "lamina.json", "/etc/lamina");
    EXPECT_EQ(documented.printer.port, built_in.printer.port);
    EXPECT_EQ(documented.printer.baud, built_in.printer.baud);
    EXPECT_EQ(documented.printer.profile, built_in.printer.profile);
    EXPECT_EQ(documented.printer.material, built_in.printer.material);
    EXPECT_EQ(documented.printer.window, built_in.printer.window);
    EXPECT_EQ(documented.printer.reconnect, built_in.printer.reconnect);
    EXPECT_EQ(documented.printer.mock.speed_factor, built_in.printer.mock.speed_factor);
    EXPECT_EQ(documented.printer.mock.faults, built_in.printer.mock.faults);
    EXPECT_EQ(documented.socket, built_in.socket);
    EXPECT_EQ(documented.models_dir, built_in.models_dir);
    EXPECT_EQ(documented.state_dir, built_in.state_dir);
    EXPECT_EQ(documented.lookahead_layers, built_in.lookahead_layers);
    EXPECT_EQ(documented.log_level, built_in.log_level);
    EXPECT_EQ(documented.max_request_bytes, built_in.max_request_bytes);
    // Nothing the schema leaves out is accepted.
    file["printer"]["undocumented"] = 1;
    EXPECT_THROW(parse_daemon_config(file.dump(), "lamina.json", "/etc/lamina"), ConfigError);
}

TEST(DaemonConfig, TheSchemaStatesTheEffectiveLookaheadRule) {
    auto schema = nlohmann::json::parse(read_file(LAMINA_SOURCE_DIR "/config/schema/lamina.schema.json"));
    std::string text = schema.at("properties").at("lookahead_layers").at("description");
    EXPECT_NE(text.find("max(lookahead_layers, k + 2)"), std::string::npos) << text;
}

}  // namespace
}  // namespace lamina

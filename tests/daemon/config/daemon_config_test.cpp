// parse_daemon_config: lamina.json as FORMATS.md documents it; every error
// names the key.
#include "daemon/config/daemon_config.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace lamina

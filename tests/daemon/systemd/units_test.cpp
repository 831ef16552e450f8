// The systemd units and snippets of systemd/: `systemd-analyze verify` accepts
// the service and the socket (pointed at the laminad just built), and the
// service has the settings issue 6 asks for. Skipped, with a message, where
// systemd-analyze is not installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string run(const std::string& command, int& status) {
    std::string output;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) {
        status = -1;
        return output;
    }
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    status = ::pclose(pipe);
    return output;
}

const fs::path units = fs::path(LAMINA_SOURCE_DIR) / "systemd";

TEST(SystemdUnits, SystemdAnalyzeVerifyAcceptsTheServiceAndTheSocket) {
    int status = 0;
    run("command -v systemd-analyze", status);
    if (status != 0) GTEST_SKIP() << "systemd-analyze is not installed: the units were not verified";
    fs::path laminad = fs::path(LAMINA_BINARY_DIR) / "daemon" / "laminad" / "laminad";
    ASSERT_TRUE(fs::exists(laminad)) << laminad;
    fs::path dir = fs::temp_directory_path() / ("lamina-units-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string service = read(units / "lamina.service");
    service = std::regex_replace(service, std::regex("/usr/bin/laminad"), laminad.string());
    std::ofstream(dir / "lamina.service") << service;
    fs::copy_file(units / "lamina.socket", dir / "lamina.socket", fs::copy_options::overwrite_existing);
    std::string output = run("cd " + dir.string() + " && systemd-analyze verify ./lamina.service ./lamina.socket", status);
    fs::remove_all(dir);
    // Only complaints about these units count (the host's own units may be odd).
    std::istringstream lines(output);
    std::string line, ours;
    while (std::getline(lines, line))
        if (line.find("lamina.") != std::string::npos) ours += line + "\n";
    EXPECT_TRUE(ours.empty()) << ours;
}

TEST(SystemdUnits, TheServiceIsANotifyServiceWithItsUserWatchdogAndHardening) {
    std::string service = read(units / "lamina.service");
    for (const char* setting :
         {"Type=notify", "User=lamina", "SupplementaryGroups=dialout", "StateDirectory=lamina", "RuntimeDirectory=lamina",
          "WatchdogSec=", "Restart=on-failure", "ProtectSystem=strict", "ProtectHome=yes", "PrivateTmp=yes",
          "NoNewPrivileges=yes", "DeviceAllow=char-ttyACM rw", "DeviceAllow=char-ttyUSB rw"})
        EXPECT_NE(service.find(setting), std::string::npos) << setting;
}

TEST(SystemdUnits, TheSocketIsTheDocumentedPathWithMode0660) {
    std::string socket = read(units / "lamina.socket");
    EXPECT_NE(socket.find("ListenStream=/run/lamina/control.sock"), std::string::npos);
    EXPECT_NE(socket.find("SocketMode=0660"), std::string::npos);
    EXPECT_NE(socket.find("SocketGroup=lamina"), std::string::npos);
}

TEST(SystemdUnits, TheUdevRuleListsTheCommonPrinterBoards) {
    std::string rules = read(units / "70-lamina-printers.rules");
    for (const char* id : {"2341", "1a86", "0403", "2c99", "1d50", "0483"})
        EXPECT_NE(rules.find(std::string("ATTRS{idVendor}==\"") + id + "\""), std::string::npos) << id;
    EXPECT_NE(rules.find("GROUP=\"dialout\""), std::string::npos);
}

TEST(SystemdUnits, SysusersMakesTheUserInDialoutAndTmpfilesItsFolders) {
    std::string users = read(units / "lamina.sysusers");
    EXPECT_NE(users.find("u lamina"), std::string::npos);
    EXPECT_NE(users.find("m lamina dialout"), std::string::npos);
    std::string tmpfiles = read(units / "lamina.tmpfiles");
    EXPECT_NE(tmpfiles.find("/var/lib/lamina/models"), std::string::npos);
}

}  // namespace

// laminad's configuration (FORMATS.md, "Daemon configuration: lamina.json"):
// the typed settings and the loader that checks every key and value. A typo
// in a key is an error naming it, never a silent default. Used once at start
// on the main thread.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lamina {

class ConfigError : public std::runtime_error {
public:
    explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

struct MockPrinterConfig {
    double speed_factor = 1;  // >1 runs the simulated motion faster than real time
    std::string faults;       // the mock's fault spec (PROTOCOL.md), empty for none
};

struct PrinterConfig {
    std::string port = "auto";   // a device path, "auto" (USB discovery) or "mock"
    unsigned baud = 115200;
    std::string profile = "generic-i3";  // a profile name from config/ or a file path
    std::string material = "pla";        // a material profile name or a file path
    int window = 3;                      // lines in flight (Marlin BUFSIZE − 1)
    // After the port vanished (USB unplug, board power-cycled): reopen it,
    // or the port now carrying the same board, with back-off. An interrupted
    // job stays failed; reconnecting only makes the printer usable again.
    bool reconnect = true;
    MockPrinterConfig mock;
};

struct DaemonConfig {
    PrinterConfig printer;
    std::string socket = "/run/lamina/control.sock";
    std::string models_dir = "/var/lib/lamina/models";
    std::string state_dir = "/var/lib/lamina";
    // How many layers the slicing worker may run ahead of the layer being
    // printed. Skins need k = top_layers layers above a layer before its
    // G-code is final, and the worker holds one layer more while it waits for
    // room, so the depth actually used is max(lookahead_layers, k + 2)
    // (daemon/job/lookahead_budget.hpp; job.status reports both as
    // lookahead_layers and effective_lookahead_layers). More only costs memory.
    int lookahead_layers = 4;
    std::string log_level = "info";
    std::size_t max_request_bytes = 1 << 20;  // a longer request line gets −32006
    std::string source;                       // where it was read from ("built-in defaults" …)
};

// Parses and checks a lamina.json text. Relative paths are taken relative to
// `base_dir` (the config file's folder). Throws ConfigError naming the source
// and the key: "lamina.json: printer.baud: 12 is not a standard baud rate".
DaemonConfig parse_daemon_config(std::string_view text, const std::string& source,
                                 const std::string& base_dir);

// Reads and parses a file (ConfigError when it cannot be read).
DaemonConfig load_daemon_config(const std::string& path);

// The file laminad reads without --config: /etc/lamina/lamina.json when it
// exists, else the source tree's config/lamina.json, else built-in defaults ("").
std::string default_config_path();

}  // namespace lamina

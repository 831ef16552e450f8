// `lamina ports [--json] [--watch]`: lists serial ports, the USB devices
// behind them and which look like printer boards (drivers/usb). Without a
// USB bus (containers) only serial ports are listed, after one log line on
// stderr. --watch then prints USB arrivals and removals until SIGINT/SIGTERM
// (hot-plug polled on the main thread's io_context).
#include <csignal>
#include <iostream>

#include <asio/io_context.hpp>
#include <asio/signal_set.hpp>
#include <nlohmann/json.hpp>

#include "daemon/cli/command.hpp"
#include "daemon/common/arguments.hpp"
#include "drivers/usb/port_discovery.hpp"
#include "drivers/usb/usb_hotplug.hpp"

namespace lamina::cli {
namespace {

constexpr const char* usage = "ports [--json] [--watch]";

nlohmann::ordered_json usb_json(const UsbDeviceRecord& d) {
    return {{"id", format_usb_id(d.vid, d.pid)},
            {"serial", d.serial},
            {"manufacturer", d.manufacturer},
            {"product", d.product},
            {"bus", d.bus},
            {"address", d.address},
            {"port_path", d.port_path}};
}

nlohmann::ordered_json board_json(const KnownBoard* board) {
    if (!board) return nullptr;
    return {{"name", board->name},
            {"confidence", to_string(board->confidence)},
            {"generic_bridge", board->generic_bridge}};
}

nlohmann::ordered_json report_json(const DiscoveryReport& report) {
    nlohmann::ordered_json ports = nlohmann::ordered_json::array();
    for (const DiscoveredPort& p : report.ports) {
        nlohmann::ordered_json port{{"path", p.port.path}, {"description", p.port.description}};
        port["usb_id"] =
            p.port.is_usb ? nlohmann::ordered_json(format_usb_id(p.port.vid, p.port.pid)) : nullptr;
        port["usb_serial"] = p.port.serial;
        port["usb"] = p.usb ? usb_json(*p.usb) : nlohmann::ordered_json(nullptr);
        port["matched_by"] = p.matched_by;
        port["board"] = board_json(p.board);
        ports.push_back(std::move(port));
    }
    nlohmann::ordered_json orphans = nlohmann::ordered_json::array();
    for (const UsbDeviceRecord& d : report.boards_without_port) {
        nlohmann::ordered_json entry = usb_json(d);
        entry["board"] = board_json(find_known_board(d.vid, d.pid));
        orphans.push_back(std::move(entry));
    }
    return {{"usb_available", report.usb_available},
            {"fallback_reason", report.fallback_reason.empty()
                                    ? nlohmann::ordered_json(nullptr)
                                    : nlohmann::ordered_json(report.fallback_reason)},
            {"ports", ports},
            {"boards_without_port", orphans}};
}

void print_text(const DiscoveryReport& report) {
    if (report.ports.empty()) std::cout << "no serial ports found\n";
    for (const DiscoveredPort& p : report.ports) {
        std::cout << p.port.path;
        if (p.port.is_usb) std::cout << "  " << format_usb_id(p.port.vid, p.port.pid);
        if (p.board)
            std::cout << "  " << p.board->name << " [" << to_string(p.board->confidence)
                      << (p.board->generic_bridge ? ", generic bridge: confirm with M115" : "")
                      << "]";
        if (!p.port.serial.empty()) std::cout << "  serial " << p.port.serial;
        if (p.usb) std::cout << "  usb " << p.usb->port_path;
        if (!p.port.description.empty()) std::cout << "  \"" << p.port.description << "\"";
        std::cout << "\n";
    }
    for (const UsbDeviceRecord& d : report.boards_without_port) {
        const KnownBoard* board = find_known_board(d.vid, d.pid);
        std::cout << "(no port)  " << format_usb_id(d.vid, d.pid) << "  "
                  << (board ? board->name : "") << "  usb " << d.port_path << "\n";
    }
}

int watch(bool as_json) {
    asio::io_context io;
    std::string why_not;
    auto watcher = UsbHotplugWatcher::start(
        io,
        [&](const UsbHotplugEvent& event) {
            const char* kind = event.kind == UsbHotplugEvent::Kind::arrived ? "arrived" : "left";
            if (as_json) {
                nlohmann::ordered_json line{{"event", kind}, {"device", usb_json(event.device)}};
                line["board"] = board_json(find_known_board(event.device.vid, event.device.pid));
                std::cout << line.dump() << std::endl;
            } else {
                std::cout << kind << "  " << format_usb_id(event.device.vid, event.device.pid)
                          << "  usb " << event.device.port_path << std::endl;
            }
        },
        why_not);
    if (!watcher) {
        std::cerr << "lamina ports: cannot watch USB hot-plug: " << why_not << "\n";
        return 1;
    }
    asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const asio::error_code&, int) { watcher.reset(); });
    io.run();
    return 0;
}

int run(const std::vector<std::string>& args) {
    Arguments arguments;
    arguments.flag("--json").flag("--watch").flag("--help");
    arguments.parse(args);
    if (arguments.has("--help")) {
        std::cout
            << "usage: lamina " << usage << "\n\n"
            << "Lists serial ports with the USB device behind each (VID:PID, serial number, USB "
               "port\n"
               "path) and flags known printer boards (a generic USB-serial bridge is only a hint:\n"
               "confirm with M115). Without a USB bus, lists serial ports only.\n"
               "  --json   one JSON document instead of text\n"
               "  --watch  then print USB arrivals and removals until interrupted\n";
        return 0;
    }
    if (!arguments.positional().empty())
        throw UsageError("unexpected argument '" + arguments.positional()[0] + "'");
    const bool as_json = arguments.has("--json");
    const DiscoveryReport report = discover_ports();
    if (as_json) {
        std::cout << report_json(report).dump(2) << "\n";
    } else {
        print_text(report);
    }
    return arguments.has("--watch") ? watch(as_json) : 0;
}

const RegisterCommand registration{
    {"ports", usage, "list serial ports and USB printer boards", &run}};

}  // namespace
}  // namespace lamina::cli

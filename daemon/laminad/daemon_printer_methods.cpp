// printer.* — the link to the printer. Event-loop thread.
#include "daemon/laminad/daemon.hpp"

#include "daemon/common/log.hpp"
#include "drivers/usb/known_boards.hpp"
#include "drivers/usb/port_discovery.hpp"

namespace lamina {

using rpc::json;

namespace {
json discovery_as_json() {
    DiscoveryReport report = discover_ports();
    json ports = json::array();
    for (const auto& p : report.ports) {
        json entry{{"path", p.port.path}, {"description", p.port.description}, {"usb", p.port.is_usb},
                   {"looks_like_printer", p.board != nullptr}};
        if (p.port.is_usb) entry["id"] = format_usb_id(p.port.vid, p.port.pid);
        if (p.board) {
            entry["board"] = p.board->name;
            entry["generic_bridge"] = p.board->generic_bridge;
        }
        if (p.usb) {
            entry["manufacturer"] = p.usb->manufacturer;
            entry["product"] = p.usb->product;
            entry["usb_port_path"] = p.usb->port_path;
        }
        if (!p.port.serial.empty()) entry["serial"] = p.port.serial;
        ports.push_back(entry);
    }
    json boards = json::array();
    for (const auto& d : report.boards_without_port) {
        const KnownBoard* board = find_known_board(d.vid, d.pid);
        boards.push_back({{"id", format_usb_id(d.vid, d.pid)}, {"board", board ? board->name : ""},
                          {"product", d.product}});
    }
    return {{"ports", ports}, {"usb_devices_without_port", boards}, {"usb_available", report.usb_available},
            {"note", report.fallback_reason}};
}
}  // namespace

void Daemon::register_printer_methods() {
    // {"method":"printer.info"} → {"result":{"state":"ready","port":"/dev/pts/3","baud":115200,
    //   "firmware_name":"Marlin 2.1.2 …","capabilities":{"AUTOREPORT_TEMP":true},"temperatures":{…}}}
    methods_.add_immediate("printer.info", false,
                           [this](const control::CallContext&, const rpc::Params&) { return printer_.info(); });

    // {"method":"printer.ports"} → {"result":{"ports":[{"path":"/dev/ttyACM0","id":"2341:0042",
    //   "board":"Arduino Mega 2560 R3 …","looks_like_printer":true}],"usb_available":true}}
    methods_.add_immediate("printer.ports", false, [](const control::CallContext&, const rpc::Params&) {
        try {
            return discovery_as_json();
        } catch (const std::exception& e) {
            throw rpc::RpcError(rpc::printer_error, std::string("cannot list ports: ") + e.what());
        }
    });

    // {"method":"printer.connect","params":{"port":"/dev/ttyACM0","baud":250000}}
    // → (after the handshake) {"result":{"state":"ready","firmware_name":"Marlin …",…}}
    methods_.add("printer.connect",
                 control::Method{[this](const control::CallContext&, const rpc::Params& p, control::Responder respond) {
                                     if (is_running(jobs_.state()))
                                         throw rpc::RpcError(rpc::wrong_state, "cannot connect: a job is running");
                                     auto port = p.optional_string("port");
                                     auto baud = p.optional_integer("baud", 1200, 4000000);
                                     printer_.connect(port, baud ? std::optional<unsigned>(static_cast<unsigned>(*baud))
                                                                 : std::nullopt,
                                                      [this, respond](const std::string& error) {
                                                          if (error.empty()) respond.result(printer_.info());
                                                          else respond.error(rpc::printer_error, error);
                                                      });
                                 },
                                 true});

    // {"method":"printer.disconnect"} → {"result":{"state":"disconnected"}}
    methods_.add_immediate("printer.disconnect", true, [this](const control::CallContext&, const rpc::Params&) {
        if (is_running(jobs_.state())) throw rpc::RpcError(rpc::wrong_state, "cannot disconnect: a job is running");
        printer_.disconnect();
        return json{{"state", "disconnected"}};
    });

    // {"method":"printer.gcode","params":{"script":["M105"]}}
    // → (every line acknowledged) {"result":{"replies":["ok T:21.0 /0.0 B:20.5 /0.0"]}}
    methods_.add("printer.gcode",
                 control::Method{[this](const control::CallContext&, const rpc::Params& p, control::Responder respond) {
                                     std::vector<std::string> lines = p.string_list("script");
                                     if (lines.empty()) throw rpc::RpcError(rpc::invalid_params, "params.script: no lines");
                                     if (is_running(jobs_.state()))
                                         throw rpc::RpcError(rpc::wrong_state,
                                                             "cannot send G-code: a job is running (pause or cancel it first)");
                                     printer_.run_gcode(std::move(lines),
                                                        [respond](const std::string& error, std::vector<std::string> replies) {
                                                            if (error.empty()) respond.result(json{{"replies", replies}});
                                                            else respond.error(rpc::printer_error, error);
                                                        });
                                 },
                                 true});

    // {"method":"printer.emergency_stop"} → (M112 on the wire) {"result":{"stopped":true}}
    methods_.add_immediate("printer.emergency_stop", true, [this](const control::CallContext&, const rpc::Params&) {
        if (!printer_.is_ready() && printer_.info().at("state") == "disconnected")
            throw rpc::RpcError(rpc::printer_error, "no printer is connected");
        log_warning("laminad", "emergency stop");
        printer_.emergency_stop();
        jobs_.fail("emergency stop");
        return json{{"stopped", true}};
    });
}

}  // namespace lamina

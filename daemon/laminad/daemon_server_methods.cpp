// server.info — what the daemon is and how it runs. Event-loop thread.
#include "daemon/laminad/daemon.hpp"

#include <unistd.h>

namespace lamina {

using rpc::json;

void Daemon::register_server_methods() {
    // {"jsonrpc":"2.0","id":1,"method":"server.info"}
    // → {"result":{"name":"laminad","version":"0.1.0","uptime_s":12.5,"pid":42,
    //     "config":"/etc/lamina/lamina.json","socket":"/run/lamina/control.sock",
    //     "models_dir":"/var/lib/lamina/models","state_dir":"/var/lib/lamina",
    //     "lookahead_layers":4,"state":"idle","printer":"ready","methods":[…]}}
    methods_.add_immediate("server.info", false, [this](const control::CallContext&, const rpc::Params&) {
        double uptime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        return json{{"name", "laminad"},
                    {"version", LAMINA_VERSION},
                    {"uptime_s", uptime},
                    {"pid", ::getpid()},
                    {"config", options_.config_path.empty() ? "(built-in defaults)" : options_.config_path},
                    {"socket", server_.describe()},
                    {"models_dir", options_.config.models_dir},
                    {"state_dir", options_.config.state_dir},
                    {"lookahead_layers", options_.config.lookahead_layers},
                    {"state", to_string(jobs_.state())},
                    {"printer", printer_.info().at("state")},
                    {"clients", server_.client_count()},
                    {"methods", methods_.names()}};
    });
}

}  // namespace lamina

// The methods the control socket answers, by name. A handler gets the call's
// context (who called, on which session), its params with typed access, and a
// Responder it must call exactly once — at once, or later when what it waits
// for has happened (printer.gcode waits for the acknowledgements). Handlers
// run on the event-loop thread and must never block it.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <sys/types.h>

#include "daemon/control/json_rpc.hpp"

namespace lamina::control {

class Session;

struct PeerCredentials {
    pid_t pid = -1;
    uid_t uid = static_cast<uid_t>(-1);
    gid_t gid = static_cast<gid_t>(-1);
    std::string describe() const;  // "uid 1000 gid 1000 pid 4242"
};

struct CallContext {
    PeerCredentials peer;
    std::shared_ptr<Session> session;  // the caller's connection (for subscribe)
};

// Delivers one answer. Calling it again, or after the client went away, is
// harmless: the second answer is dropped.
class Responder {
public:
    using Deliver = std::function<void(rpc::json reply)>;
    Responder(std::optional<rpc::json> id, Deliver deliver);

    void result(rpc::json value) const;
    void error(int code, const std::string& message) const;
    void error(const rpc::RpcError& e) const { error(e.code(), e.what()); }

private:
    struct State {
        std::optional<rpc::json> id;
        Deliver deliver;
        bool answered = false;
    };
    std::shared_ptr<State> state_;
};

using Handler = std::function<void(const CallContext&, const rpc::Params&, Responder)>;

struct Method {
    Handler handler;
    bool changes_state = false;  // the caller's credentials are logged for these
};

class MethodTable {
public:
    void add(const std::string& name, Method method);
    // Convenience for handlers that answer at once: the returned value is the result.
    void add_immediate(const std::string& name, bool changes_state,
                       std::function<rpc::json(const CallContext&, const rpc::Params&)> body);
    const Method* find(const std::string& name) const;
    std::vector<std::string> names() const;

private:
    std::map<std::string, Method> methods_;
};

}  // namespace lamina::control

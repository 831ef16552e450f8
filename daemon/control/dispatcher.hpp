// Turns one received line into calls and one reply line: a single request or
// a batch (an array; its replies are sent together as one array, in request
// order, once every call in it has answered). Garbage is −32700, a malformed
// envelope −32600, an unknown method −32601. Runs on the event-loop thread.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "daemon/control/method_table.hpp"

namespace lamina::control {

class Dispatcher {
public:
    explicit Dispatcher(const MethodTable& methods) : methods_(methods) {}

    // `send` is called at most once with the reply line (no trailing newline),
    // possibly later; not at all when the line held only notifications.
    void handle_line(std::string_view line, const CallContext& context,
                     std::function<void(std::string)> send) const;

private:
    void call(const rpc::json& message, const CallContext& context, Responder::Deliver deliver) const;
    const MethodTable& methods_;
};

}  // namespace lamina::control

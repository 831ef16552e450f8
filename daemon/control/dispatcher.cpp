// See dispatcher.hpp.
#include "daemon/control/dispatcher.hpp"

#include <memory>

#include "daemon/common/log.hpp"

namespace lamina::control {

using rpc::json;

namespace {
std::string dump(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }
}  // namespace

void Dispatcher::call(const json& message, const CallContext& context, Responder::Deliver deliver) const {
    json id;
    rpc::Request request;
    try {
        request = rpc::parse_request(message, id);
    } catch (const rpc::RpcError& e) {
        deliver(rpc::error_reply(id, e.code(), e.what()));
        return;
    }
    Responder respond(request.id, std::move(deliver));
    const Method* method = methods_.find(request.method);
    if (method == nullptr) {
        respond.error(rpc::method_not_found, "method not found: '" + request.method + "'");
        return;
    }
    if (method->changes_state) log_info("control", request.method + " by " + context.peer.describe());
    try {
        method->handler(context, rpc::Params(std::move(request.params)), respond);
    } catch (const rpc::RpcError& e) {
        respond.error(e);
    } catch (const std::exception& e) {
        log_error("control", request.method + " failed: " + e.what());
        respond.error(-32603, std::string("internal error: ") + e.what());
    }
}

void Dispatcher::handle_line(std::string_view line, const CallContext& context,
                             std::function<void(std::string)> send) const {
    json message = json::parse(line, nullptr, false);
    if (message.is_discarded()) {
        send(dump(rpc::error_reply(nullptr, rpc::parse_error, "parse error: not valid JSON")));
        return;
    }
    if (!message.is_array()) {
        call(message, context, [send](json reply) {
            if (!reply.is_null()) send(dump(reply));
        });
        return;
    }
    if (message.empty()) {
        send(dump(rpc::error_reply(nullptr, rpc::invalid_request, "an empty batch")));
        return;
    }
    struct Batch {
        std::vector<json> replies;
        std::size_t outstanding;
        std::function<void(std::string)> send;
    };
    auto batch = std::make_shared<Batch>(Batch{std::vector<json>(message.size()), message.size(), send});
    for (std::size_t i = 0; i < message.size(); ++i) {
        call(message[i], context, [batch, i](json reply) {
            batch->replies[i] = std::move(reply);
            if (--batch->outstanding > 0) return;
            json all = json::array();
            for (auto& r : batch->replies)
                if (!r.is_null()) all.push_back(std::move(r));
            if (!all.empty()) batch->send(dump(all));
        });
    }
}

}  // namespace lamina::control

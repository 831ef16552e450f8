// See method_table.hpp.
#include "daemon/control/method_table.hpp"

namespace lamina::control {

std::string PeerCredentials::describe() const {
    return "uid " + std::to_string(uid) + " gid " + std::to_string(gid) + " pid " + std::to_string(pid);
}

Responder::Responder(std::optional<rpc::json> id, Deliver deliver)
    : state_(std::make_shared<State>(State{std::move(id), std::move(deliver), false})) {}

void Responder::result(rpc::json value) const {
    if (state_->answered) return;
    state_->answered = true;
    if (state_->id) state_->deliver(rpc::result_reply(*state_->id, std::move(value)));
    else state_->deliver(nullptr);  // a notification: nothing is sent, but the call is complete
}

void Responder::error(int code, const std::string& message) const {
    if (state_->answered) return;
    state_->answered = true;
    if (state_->id) state_->deliver(rpc::error_reply(*state_->id, code, message));
    else state_->deliver(nullptr);
}

void MethodTable::add(const std::string& name, Method method) { methods_[name] = std::move(method); }

void MethodTable::add_immediate(const std::string& name, bool changes_state,
                                std::function<rpc::json(const CallContext&, const rpc::Params&)> body) {
    add(name, Method{[body = std::move(body)](const CallContext& context, const rpc::Params& params,
                                              Responder respond) { respond.result(body(context, params)); },
                     changes_state});
}

const Method* MethodTable::find(const std::string& name) const {
    auto it = methods_.find(name);
    return it == methods_.end() ? nullptr : &it->second;
}

std::vector<std::string> MethodTable::names() const {
    std::vector<std::string> out;
    for (const auto& [name, method] : methods_) out.push_back(name);
    return out;
}

}  // namespace lamina::control

// See json_rpc.hpp.
#include "daemon/control/json_rpc.hpp"

namespace lamina::rpc {

Request parse_request(const json& message, json& id_out) {
    id_out = nullptr;
    if (!message.is_object()) throw RpcError(invalid_request, "a request must be a JSON object");
    if (auto id = message.find("id"); id != message.end()) {
        if (id->is_string() || id->is_number() || id->is_null()) id_out = *id;
        else throw RpcError(invalid_request, "id must be a string, a number or null");
    }
    auto version = message.find("jsonrpc");
    if (version == message.end() || *version != "2.0")
        throw RpcError(invalid_request, "\"jsonrpc\" must be \"2.0\"");
    auto method = message.find("method");
    if (method == message.end() || !method->is_string())
        throw RpcError(invalid_request, "\"method\" must be a string");
    Request request;
    request.method = method->get<std::string>();
    if (message.contains("id")) request.id = id_out;
    if (auto params = message.find("params"); params != message.end()) {
        if (!params->is_object() && !params->is_array())
            throw RpcError(invalid_request, "\"params\" must be an object or an array");
        if (params->is_array() && !params->empty())
            throw RpcError(invalid_params, "params must be given by name (an object)");
        if (params->is_object()) request.params = *params;
    }
    return request;
}

json result_reply(const json& id, json result) {
    return json{{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}};
}

json error_reply(const json& id, int code, const std::string& message) {
    return json{{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}};
}

const json* Params::find(const std::string& name) const {
    if (!params_.is_object()) return nullptr;
    auto it = params_.find(name);
    if (it == params_.end() || it->is_null()) return nullptr;
    return &*it;
}

void Params::fail(const std::string& name, const std::string& what) const {
    throw RpcError(invalid_params, "params." + name + ": " + what);
}

bool Params::has(const std::string& name) const { return find(name) != nullptr; }

std::string Params::string(const std::string& name) const {
    auto value = optional_string(name);
    if (!value) fail(name, "missing (a string is required)");
    return *value;
}

std::optional<std::string> Params::optional_string(const std::string& name) const {
    const json* value = find(name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_string()) fail(name, "must be a string");
    return value->get<std::string>();
}

long long Params::integer(const std::string& name, long long lo, long long hi) const {
    auto value = optional_integer(name, lo, hi);
    if (!value) fail(name, "missing (an integer is required)");
    return *value;
}

std::optional<long long> Params::optional_integer(const std::string& name, long long lo, long long hi) const {
    const json* value = find(name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_number_integer()) fail(name, "must be an integer");
    long long n = value->get<long long>();
    if (n < lo || n > hi)
        fail(name, std::to_string(n) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return n;
}

std::optional<double> Params::optional_number(const std::string& name) const {
    const json* value = find(name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_number()) fail(name, "must be a number");
    return value->get<double>();
}

std::optional<bool> Params::optional_boolean(const std::string& name) const {
    const json* value = find(name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_boolean()) fail(name, "must be true or false");
    return value->get<bool>();
}

std::vector<std::string> Params::string_list(const std::string& name) const {
    const json* value = find(name);
    if (value == nullptr) fail(name, "missing (a list of strings is required)");
    std::vector<std::string> out;
    if (value->is_string()) {  // one text with lines
        std::string text = value->get<std::string>(), line;
        for (char c : text) {
            if (c == '\n') { if (!line.empty()) out.push_back(line); line.clear(); }
            else if (c != '\r') line += c;
        }
        if (!line.empty()) out.push_back(line);
        return out;
    }
    if (!value->is_array()) fail(name, "must be a list of strings");
    for (std::size_t i = 0; i < value->size(); ++i) {
        if (!(*value)[i].is_string()) fail(name + "[" + std::to_string(i) + "]", "must be a string");
        out.push_back((*value)[i].get<std::string>());
    }
    return out;
}

std::map<std::string, std::string> Params::optional_settings(const std::string& name) const {
    std::map<std::string, std::string> out;
    const json* value = find(name);
    if (value == nullptr) return out;
    if (!value->is_object()) fail(name, "must be an object of setting names to values");
    for (const auto& [key, item] : value->items()) {
        if (item.is_string()) out[key] = item.get<std::string>();
        else if (item.is_number() || item.is_boolean()) out[key] = item.dump();
        else fail(name + "." + key, "must be a string, a number or a boolean");
    }
    return out;
}

}  // namespace lamina::rpc

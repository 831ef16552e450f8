// JSON-RPC 2.0 as the control socket speaks it (CONTROL_API.md): the error
// codes, the one exception a method handler throws to answer with an error,
// typed access to a request's params (a wrong or missing one is −32602 naming
// the parameter), and the reply objects. Pure functions; no I/O.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lamina::rpc {

using nlohmann::json;

enum ErrorCode : int {
    parse_error = -32700,
    invalid_request = -32600,
    method_not_found = -32601,
    invalid_params = -32602,
    wrong_state = -32001,     // "cannot pause: not printing"
    not_found = -32002,
    bad_model = -32003,       // the model error's message
    printer_error = -32004,
    forbidden = -32005,       // a path outside the allowed folders
    too_large = -32006,
};

class RpcError : public std::runtime_error {
public:
    RpcError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
    int code() const { return code_; }

private:
    int code_;
};

// A checked request: `id` is absent for a notification (no reply is sent).
struct Request {
    std::optional<json> id;
    std::string method;
    json params = json::object();
};

// Checks the envelope ("jsonrpc": "2.0", a string method, params an object or
// array, id a string/number/null). Throws RpcError(invalid_request); when the
// id could be read, `id_out` holds it so the error reply can carry it.
Request parse_request(const json& message, json& id_out);

json result_reply(const json& id, json result);
json error_reply(const json& id, int code, const std::string& message);

// Typed parameter access: each getter throws RpcError(invalid_params) naming
// the parameter ("params.index: must be an integer").
class Params {
public:
    explicit Params(json params) : params_(std::move(params)) {}

    bool has(const std::string& name) const;
    std::string string(const std::string& name) const;
    std::optional<std::string> optional_string(const std::string& name) const;
    long long integer(const std::string& name, long long lo, long long hi) const;
    std::optional<long long> optional_integer(const std::string& name, long long lo, long long hi) const;
    std::optional<double> optional_number(const std::string& name) const;
    std::optional<bool> optional_boolean(const std::string& name) const;
    std::vector<std::string> string_list(const std::string& name) const;
    // An object of scalar values, turned into text ("0.2", "true", "gyroid").
    std::map<std::string, std::string> optional_settings(const std::string& name) const;
    const json& raw() const { return params_; }

private:
    const json* find(const std::string& name) const;
    [[noreturn]] void fail(const std::string& name, const std::string& what) const;
    json params_;
};

}  // namespace lamina::rpc

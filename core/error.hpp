// The one exception type core/ throws for bad input: a malformed model, an
// invalid setting, a degenerate surface it cannot work with. The message names
// what was wrong precisely (file, body, face, field); callers at the edge turn
// it into an exit status 2 or a JSON-RPC error. core/ never prints or exits.
#pragma once

#include <stdexcept>
#include <string>

namespace lamina {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace lamina

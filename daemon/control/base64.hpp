// Standard base64 (RFC 4648, with padding) for files.upload chunks. Pure code.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lamina {

// nullopt when `text` is not valid base64 (bad character, bad padding or length).
std::optional<std::string> decode_base64(std::string_view text);
std::string encode_base64(std::string_view bytes);

}  // namespace lamina

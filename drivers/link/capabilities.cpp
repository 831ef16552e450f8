// M115 capability parsing (see capabilities.hpp).
#include "drivers/link/capabilities.hpp"

namespace lamina::link {

bool PrinterCapabilities::absorb(const Reply& reply) {
    if (const auto* firmware_reply = std::get_if<FirmwareReply>(&reply)) {
        for (const auto& [key, value] : firmware_reply->fields) firmware[key] = value;
        return true;
    }
    if (const auto* capability = std::get_if<CapabilityReply>(&reply)) {
        capabilities[capability->name] = capability->enabled;
        return true;
    }
    return false;
}

bool PrinterCapabilities::has(const std::string& capability) const {
    const auto found = capabilities.find(capability);
    return found != capabilities.end() && found->second;
}

std::string PrinterCapabilities::firmware_name() const {
    const auto found = firmware.find("FIRMWARE_NAME");
    return found == firmware.end() ? std::string() : found->second;
}

}  // namespace lamina::link

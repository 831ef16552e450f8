// The reply classifier (see reply.hpp). Each form is recognised by a small
// function; parse_reply tries them in an order that keeps look-alikes apart
// (a fatal "Error:" before a communication "Error:", "ok T:" before a bare
// temperature line).
#include "drivers/link/reply.hpp"

#include <array>
#include <charconv>
#include <cstring>

namespace lamina::link {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\0'; }

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
    while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
    return text;
}

bool starts_with_nocase(std::string_view text, std::string_view prefix) {
    if (text.size() < prefix.size()) return false;
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        char a = text[i];
        char b = prefix[i];
        if (a >= 'A' && a <= 'Z') a = static_cast<char>(a - 'A' + 'a');
        if (b >= 'A' && b <= 'Z') b = static_cast<char>(b - 'A' + 'a');
        if (a != b) return false;
    }
    return true;
}

bool contains(std::string_view text, std::string_view part) {
    return text.find(part) != std::string_view::npos;
}

std::optional<long long> whole_number(std::string_view text) {
    long long value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
    return value;
}

std::optional<double> decimal(std::string_view text) {
    double value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
    return value;
}

// The leading number of `text` ("41" of "41 trailing"), skipping blanks.
std::optional<long long> leading_number(std::string_view text) {
    text = trimmed(text);
    std::size_t digits = 0;
    while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
    return whole_number(text.substr(0, digits));
}

std::vector<std::string_view> split_words(std::string_view text) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && is_blank(text[i])) ++i;
        std::size_t start = i;
        while (i < text.size() && !is_blank(text[i])) ++i;
        if (i > start) words.push_back(text.substr(start, i - start));
    }
    return words;
}

bool is_sensor_name(std::string_view name) {
    if (name.size() == 1) return std::strchr("TBCPARL", name[0]) != nullptr && name[0] != '\0';
    if (name[0] != 'T') return false;
    for (char c : name.substr(1)) {
        if (c < '0' || c > '9') return false;
    }
    return true;
}

std::optional<Reply> as_ok(std::string_view text) {
    if (!(text == "ok" || text.starts_with("ok ") || text.starts_with("ok\t"))) return std::nullopt;
    OkReply ok;
    const auto words = split_words(text.substr(2));
    for (std::size_t i = 0; i < words.size(); ++i) {
        std::string_view w = words[i];
        if (i == 0 && whole_number(w)) {
            ok.line = whole_number(w);
        } else if (w.size() > 1 && w[0] == 'N' && whole_number(w.substr(1))) {
            ok.line = whole_number(w.substr(1));
        } else if (w.size() > 1 && w[0] == 'P' && whole_number(w.substr(1))) {
            ok.planner_free = static_cast<int>(*whole_number(w.substr(1)));
        } else if (w.size() > 1 && w[0] == 'B' && whole_number(w.substr(1))) {
            ok.buffer_free = static_cast<int>(*whole_number(w.substr(1)));
        }
    }
    ok.temperatures = parse_temperatures(text.substr(2));
    return ok;
}

std::optional<Reply> as_resend(std::string_view text) {
    std::string_view rest;
    if (starts_with_nocase(text, "resend:")) {
        rest = text.substr(7);
    } else if (starts_with_nocase(text, "rs ")) {
        rest = text.substr(3);
    } else {
        return std::nullopt;
    }
    rest = trimmed(rest);
    if (!rest.empty() && (rest[0] == 'N' || rest[0] == 'n')) rest.remove_prefix(1);
    if (!rest.empty() && rest[0] == ':') rest.remove_prefix(1);
    const auto line = whole_number(trimmed(rest));
    if (!line || *line < 0) return std::nullopt;
    return ResendReply{*line};
}

std::optional<Reply> as_fatal(std::string_view text) {
    static constexpr std::array<std::string_view, 8> markers = {
        "Printer halted", "kill() called", "Thermal Runaway", "MAXTEMP triggered",
        "MINTEMP triggered", "Printer stopped due to errors", "system stopped", "THERMAL RUNAWAY"};
    const bool error_line = starts_with_nocase(text, "error:");
    if (text.starts_with("!!") || starts_with_nocase(text, "fatal:")) return FatalReply{std::string(text)};
    for (std::string_view marker : markers) {
        if (contains(text, marker) && (error_line || marker != "system stopped")) {
            return FatalReply{std::string(text)};
        }
    }
    return std::nullopt;
}

std::optional<Reply> as_comm_error(std::string_view text) {
    if (!starts_with_nocase(text, "error:")) return std::nullopt;
    const std::string_view message = trimmed(text.substr(6));
    const std::size_t last = message.find("Last Line:");
    CommErrorReply error{std::string(message), std::nullopt};
    if (last != std::string_view::npos) {
        error.last_line = leading_number(message.substr(last + 10));
        return error;
    }
    if (contains(message, "checksum") || contains(message, "Checksum") ||
        contains(message, "Line Number")) {
        return error;
    }
    return std::nullopt;
}

std::optional<Reply> as_busy(std::string_view text) {
    if (starts_with_nocase(text, "echo:")) text = trimmed(text.substr(5));
    if (!starts_with_nocase(text, "busy:")) return std::nullopt;
    return BusyReply{std::string(trimmed(text.substr(5)))};
}

std::optional<Reply> as_unknown_command(std::string_view text) {
    if (starts_with_nocase(text, "echo:")) text = trimmed(text.substr(5));
    if (!text.starts_with("Unknown command:")) return std::nullopt;
    std::string_view command = trimmed(text.substr(16));
    if (command.size() >= 2 && command.front() == '"' && command.back() == '"') {
        command = command.substr(1, command.size() - 2);
    }
    return UnknownCommandReply{std::string(command)};
}

std::optional<Reply> as_host_action(std::string_view text) {
    if (!text.starts_with("//action:")) return std::nullopt;
    std::string_view rest = text.substr(9);
    const std::size_t space = rest.find(' ');
    HostActionReply action;
    action.action = std::string(rest.substr(0, space));
    if (space != std::string_view::npos) action.argument = std::string(trimmed(rest.substr(space)));
    return action;
}

// Splits "KEY:value KEY2:value with spaces" at each upper-case KEY: that
// starts a word.
std::optional<Reply> as_firmware(std::string_view text) {
    if (!text.starts_with("FIRMWARE_NAME:")) return std::nullopt;
    auto key_at = [&](std::size_t pos) -> std::size_t {  // length of "KEY" at pos, 0 if none
        std::size_t end = pos;
        while (end < text.size() && ((text[end] >= 'A' && text[end] <= 'Z') || text[end] == '_' ||
                                     (end > pos && text[end] >= '0' && text[end] <= '9'))) {
            ++end;
        }
        return (end - pos >= 2 && end < text.size() && text[end] == ':') ? end - pos : 0;
    };
    FirmwareReply firmware;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t key_length = key_at(pos);
        std::size_t value_start = pos + key_length + 1;
        std::size_t next = value_start;
        while (next < text.size() && !(text[next - 1] == ' ' && key_at(next) > 0)) ++next;
        if (key_length > 0) {
            firmware.fields[std::string(text.substr(pos, key_length))] =
                std::string(trimmed(text.substr(value_start, next - value_start)));
        }
        pos = next;
    }
    return firmware;
}

std::optional<Reply> as_capability(std::string_view text) {
    if (!text.starts_with("Cap:")) return std::nullopt;
    std::string_view rest = text.substr(4);
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos || colon == 0) return std::nullopt;
    return CapabilityReply{std::string(rest.substr(0, colon)), trimmed(rest.substr(colon + 1)) == "1"};
}

std::optional<Reply> as_position(std::string_view text) {
    if (!text.starts_with("X:") || !contains(text, "Y:") || !contains(text, "Z:")) return std::nullopt;
    PositionReply position;
    double* axes[] = {&position.x, &position.y, &position.z, &position.e};
    const std::string_view names[] = {"X:", "Y:", "Z:", "E:"};
    const std::size_t count_at = text.find("Count");
    const std::string_view head = text.substr(0, count_at);
    for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t at = head.find(names[i]);
        if (at == std::string_view::npos) continue;
        std::string_view number = head.substr(at + 2);
        number = number.substr(0, number.find(' '));
        if (auto value = decimal(number)) *axes[i] = *value;
    }
    return position;
}

std::optional<Reply> as_temperature(std::string_view text) {
    if (!(text.starts_with("T:") || text.starts_with("T0:") || text.starts_with("B:"))) return std::nullopt;
    auto temperatures = parse_temperatures(text);
    if (!temperatures) return std::nullopt;
    return TemperatureReply{*temperatures};
}

}  // namespace

const TemperatureReading* Temperatures::find(std::string_view sensor) const {
    for (const auto& reading : readings) {
        if (reading.sensor == sensor) return &reading;
    }
    return nullptr;
}

std::optional<Temperatures> parse_temperatures(std::string_view text) {
    Temperatures result;
    TemperatureReading* last = nullptr;
    for (std::string_view word : split_words(text)) {
        if (word.front() == '/') {
            if (last && !last->target) last->target = decimal(word.substr(1));
            continue;
        }
        const std::size_t colon = word.find(':');
        last = nullptr;
        if (colon == std::string_view::npos || colon == 0) continue;
        const std::string_view name = word.substr(0, colon);
        std::string_view value = word.substr(colon + 1);
        std::optional<double> target;
        if (const std::size_t slash = value.find('/'); slash != std::string_view::npos) {
            target = decimal(value.substr(slash + 1));
            value = value.substr(0, slash);
        }
        const auto actual = decimal(value);
        if (!is_sensor_name(name) || !actual) continue;
        result.readings.push_back({std::string(name), *actual, target});
        last = &result.readings.back();
    }
    if (result.readings.empty()) return std::nullopt;
    return result;
}

Reply parse_reply(std::string_view line) {
    const std::string_view text = trimmed(line);
    if (text == "start") return StartReply{};
    if (text == "wait") return WaitReply{};
    using Classifier = std::optional<Reply> (*)(std::string_view);
    static constexpr Classifier classifiers[] = {
        as_ok,        as_resend,   as_fatal,          as_comm_error, as_busy,
        as_unknown_command, as_host_action, as_firmware, as_capability, as_position,
        as_temperature};
    for (Classifier classify : classifiers) {
        if (auto reply = classify(text)) return std::move(*reply);
    }
    return OtherReply{std::string(text)};
}

const char* reply_kind(const Reply& reply) {
    static constexpr const char* names[] = {
        "ok",       "resend",   "comm_error", "busy",       "wait",
        "start",    "temperature", "position", "firmware", "capability",
        "unknown_command", "fatal", "host_action", "other"};
    static_assert(std::size(names) == std::variant_size_v<Reply>);
    return names[reply.index()];
}

}  // namespace lamina::link

// Parsing and documenting the fault spec; seeded dice (see fault_spec.hpp).
#include "drivers/mock/fault_spec.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

namespace lamina {

namespace {

std::string trim(std::string_view text) {
    std::size_t begin = text.find_first_not_of(" \t");
    if (begin == std::string_view::npos) return {};
    std::size_t end = text.find_last_not_of(" \t");
    return std::string(text.substr(begin, end - begin + 1));
}

[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& why) {
    throw std::invalid_argument("fault spec: " + key + (value.empty() ? "" : "=" + value) + ": " +
                                why);
}

double probability(const std::string& key, const std::optional<std::string>& value) {
    if (!value) bad(key, "", "needs a probability, e.g. " + key + "=0.01");
    errno = 0;
    char* end = nullptr;
    double p = std::strtod(value->c_str(), &end);
    if (value->empty() || *end != '\0' || errno == ERANGE || !std::isfinite(p))
        bad(key, *value, "not a number");
    if (p < 0 || p > 1) bad(key, *value, "a probability must be between 0 and 1");
    return p;
}

long long integer(const std::string& key, const std::optional<std::string>& value, long long min) {
    if (!value) bad(key, "", "needs a whole number");
    errno = 0;
    char* end = nullptr;
    long long v = std::strtoll(value->c_str(), &end, 10);
    if (value->empty() || *end != '\0' || errno == ERANGE) bad(key, *value, "not a whole number");
    if (v < min) bad(key, *value, "must be at least " + std::to_string(min));
    return v;
}

void flag(const std::string& key, const std::optional<std::string>& value) {
    if (value && *value != "1" && *value != "true")
        bad(key, *value, "is a flag: give it without a value");
}

using Setter =
    std::function<void(FaultSpec&, const std::string&, const std::optional<std::string>&)>;

struct KeyInfo {
    Setter set;
    const char* help;
};

const std::map<std::string, KeyInfo>& keys() {
    using O = const std::optional<std::string>&;
    using K = const std::string&;
    static const std::map<std::string, KeyInfo> table = {
        {"seed",
         {[](FaultSpec& s, K k, O v) { s.seed = static_cast<std::uint64_t>(integer(k, v, 0)); },
          "seed=N          seed of the random fault schedule (default 1)"}},
        {"rx_flip",
         {[](FaultSpec& s, K k, O v) { s.rx_flip = probability(k, v); },
          "rx_flip=P       per received byte: flip one bit (never creating or destroying CR/LF)"}},
        {"rx_drop",
         {[](FaultSpec& s, K k, O v) { s.rx_drop = probability(k, v); },
          "rx_drop=P       per received byte: lose it"}},
        {"rx_insert",
         {[](FaultSpec& s, K k, O v) { s.rx_insert = probability(k, v); },
          "rx_insert=P     per received byte: insert a random printable byte after it"}},
        {"tx_flip",
         {[](FaultSpec& s, K k, O v) { s.tx_flip = probability(k, v); },
          "tx_flip=P       per sent byte: flip one bit (newlines untouched)"}},
        {"ok_drop",
         {[](FaultSpec& s, K k, O v) { s.ok_drop = probability(k, v); },
          "ok_drop=P       per acknowledgement: do not send the ok"}},
        {"ok_dup",
         {[](FaultSpec& s, K k, O v) { s.ok_dup = probability(k, v); },
          "ok_dup=P        per acknowledgement: send the ok twice"}},
        {"ok_garble",
         {[](FaultSpec& s, K k, O v) { s.ok_garble = probability(k, v); },
          "ok_garble=P     per acknowledgement: send it with one character corrupted"}},
        {"busy",
         {[](FaultSpec& s, K k, O v) { s.busy = probability(k, v); },
          "busy=P          per command: a 5 s busy period first (echo:busy: processing every 2 "
          "s)"}},
        {"resend",
         {[](FaultSpec& s, K k, O v) { s.resend = probability(k, v); },
          "resend=P        per numbered line: ask for it again although it arrived intact"}},
        {"resend_repeat",
         {[](FaultSpec& s, K k, O v) { s.resend_repeat = static_cast<int>(integer(k, v, 1)); },
          "resend_repeat=K send every \"Resend: N\" K times (Repetier style)"}},
        {"no_ok_after_resend",
         {[](FaultSpec& s, K k, O v) {
              flag(k, v);
              s.no_ok_after_resend = true;
          },
          "no_ok_after_resend  omit the ok that Marlin sends after \"Resend: N\""}},
        {"advanced_ok",
         {[](FaultSpec& s, K k, O v) {
              flag(k, v);
              s.advanced_ok = true;
          },
          "advanced_ok     answer `ok N<line> P<planner free> B<buffer free>`"}},
        {"no_timeouts",
         {[](FaultSpec& s, K k, O v) { s.no_timeouts_ms = static_cast<double>(integer(k, v, 1)); },
          "no_timeouts=MS  send \"wait\" after MS ms (simulated) with no command to run (Marlin "
          "NO_TIMEOUTS)"}},
        {"reset_at",
         {[](FaultSpec& s, K k, O v) { s.reset_at = integer(k, v, 0); },
          "reset_at=N      when line N arrives: reboot (start banner, line counter 0, N lost)"}},
        {"vanish_at",
         {[](FaultSpec& s, K k, O v) { s.vanish_at = integer(k, v, 0); },
          "vanish_at=N     when line N arrives: the device disappears (pty closed, host sees "
          "hang-up)"}},
        {"fatal_at",
         {[](FaultSpec& s, K k, O v) { s.fatal_at = integer(k, v, 0); },
          "fatal_at=N      when line N is due to run: thermal runaway error, then halted"}},
        {"silence_at",
         {[](FaultSpec& s, K k, O v) { s.silence_at = integer(k, v, 0); },
          "silence_at=N    when line N arrives: never answer or execute anything again"}},
    };
    return table;
}

}  // namespace

FaultSpec parse_fault_spec(std::string_view spec) {
    FaultSpec result;
    std::size_t start = 0;
    while (start <= spec.size()) {
        std::size_t comma = spec.find(',', start);
        if (comma == std::string_view::npos) comma = spec.size();
        std::string item = trim(spec.substr(start, comma - start));
        start = comma + 1;
        if (item.empty()) continue;
        std::optional<std::string> value;
        std::string key = item;
        if (std::size_t eq = item.find('='); eq != std::string::npos) {
            key = trim(item.substr(0, eq));
            value = trim(item.substr(eq + 1));
        }
        auto found = keys().find(key);
        if (found == keys().end()) {
            std::string known;
            for (const auto& [name, info] : keys()) known += (known.empty() ? "" : ", ") + name;
            throw std::invalid_argument("fault spec: unknown key '" + key + "' (known: " + known +
                                        ")");
        }
        found->second.set(result, key, value);
    }
    return result;
}

std::string fault_spec_help() {
    std::string text;
    for (const auto& [name, info] : keys()) text += std::string("  ") + info.help + "\n";
    return text;
}

namespace {
std::uint64_t mix_seed(std::uint64_t seed, std::string_view stream_name) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the stream name
    for (char c : stream_name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    std::uint64_t z = seed ^ h;  // splitmix64 finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
}  // namespace

FaultDice::FaultDice(std::uint64_t seed, std::string_view stream_name)
    : generator_(mix_seed(seed, stream_name)) {}

bool FaultDice::chance(double p) {
    if (p <= 0) return false;
    double u = static_cast<double>(generator_() >> 11) * 0x1.0p-53;
    return u < p;
}

unsigned FaultDice::pick(unsigned n) {
    return static_cast<unsigned>(generator_() % n);
}

}  // namespace lamina

// The mock printer's fault plan: which faults to inject, at which rates and
// at which line numbers, parsed from a spec such as
// "seed=7,rx_flip=0.02,ok_drop=0.005,resend_repeat=3,reset_at=5000".
// Random faults come from std::mt19937_64 streams derived from the seed, one
// stream per kind of event (received bytes, sent bytes, oks, lines), so the
// same seed and the same traffic give the same faults. Pure code, no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lamina {

struct FaultSpec {
    std::uint64_t seed = 1;
    // Probabilities per received byte (host → printer). At most one of these
    // hits any one line, and never its first byte, so Marlin's line checks
    // always detect it.
    double rx_flip = 0;    // flip one bit (never into or out of CR/LF)
    double rx_drop = 0;    // lose the byte
    double rx_insert = 0;  // add a random printable byte after it
    // Probability per sent byte (printer → host), newlines never touched.
    double tx_flip = 0;
    // Probabilities per `ok` acknowledging a command.
    double ok_drop = 0;
    double ok_dup = 0;
    double ok_garble = 0;
    // Probabilities per command: a busy period before executing it; a
    // spontaneous resend request for a line that arrived intact.
    double busy = 0;
    double resend = 0;
    int resend_repeat = 1;            // each "Resend: N" sent this many times (Repetier style)
    bool no_ok_after_resend = false;  // omit the "ok" after "Resend: N"
    bool advanced_ok = false;         // `ok N<n> P<planner free> B<ring free>`
    double no_timeouts_ms = 0;  // Marlin's NO_TIMEOUTS: "wait" after this long with nothing to do
    // At the first arrival of the numbered line with this N:
    std::optional<long long> reset_at;    // reboot (banner, line counter cleared; the line is lost)
    std::optional<long long> vanish_at;   // close the pty master: the host sees a hang-up
    std::optional<long long> fatal_at;    // thermal runaway message, then halted
    std::optional<long long> silence_at;  // stop answering and executing, for good
};

// Throws std::invalid_argument naming the offending key or value. An empty
// spec means no faults.
FaultSpec parse_fault_spec(std::string_view spec);

// One paragraph per key, for `lamina mock-printer --help`.
std::string fault_spec_help();

// A reproducible stream of random decisions for one kind of event.
class FaultDice {
  public:
    FaultDice(std::uint64_t seed, std::string_view stream_name);
    // True with probability p; draws nothing when p <= 0.
    bool chance(double p);
    // Uniform in [0, n).
    unsigned pick(unsigned n);

  private:
    std::mt19937_64 generator_;
};

}  // namespace lamina

// The fuzzed entry points, shared by the libFuzzer programs and the corpus
// replay test. Each takes arbitrary bytes and must neither crash nor hold
// memory beyond the line cap, whatever they are (NULs, 64 KiB without LF,
// CR-only endings). They check their own invariants and abort on a violation.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lamina::fuzz {

// Every line of `data` (and `data` as one line) through parse_reply.
void fuzz_reply(const std::uint8_t* data, std::size_t size);
// `data` fed to a LineReader in chunks whose sizes come from the data itself;
// every line delivered is classified; the reader never buffers past its cap.
void fuzz_line_reader(const std::uint8_t* data, std::size_t size);

}  // namespace lamina::fuzz

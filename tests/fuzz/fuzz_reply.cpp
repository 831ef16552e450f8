// libFuzzer program for parse_reply (clang, LAMINA_FUZZ=ON):
//   fuzz_reply tests/fuzz/corpus/reply
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    lamina::fuzz::fuzz_reply(data, size);
    return 0;
}

// libFuzzer program for the LineReader (clang, LAMINA_FUZZ=ON):
//   fuzz_line_reader -max_len=70000 tests/fuzz/corpus/line_reader
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    lamina::fuzz::fuzz_line_reader(data, size);
    return 0;
}

// Replays every file of the given corpus folders through both fuzzed entry
// points, plus generated edge cases (64 KiB without LF, a megabyte of NULs,
// CR-only endings), so CI runs the fuzz corpus as an ordinary test with any
// compiler. Exit 0 when every input passed (an invariant violation aborts).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_entry_points.hpp"

namespace {

void run_both(const std::string& bytes) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    lamina::fuzz::fuzz_reply(data, bytes.size());
    lamina::fuzz::fuzz_line_reader(data, bytes.size());
}

std::vector<std::string> generated_cases() {
    std::string cr_only;
    for (int i = 0; i < 200; ++i) cr_only += "ok T:21.0 /0.0\rResend: " + std::to_string(i) + "\r";
    return {std::string(64 * 1024, 'x'),
            std::string(1 << 20, '\0'),
            std::string(64 * 1024, 'x') + "\nok\n",
            cr_only,
            std::string("\0start\r\n", 8),
            std::string(5000, '\r') + std::string(5000, '\n')};
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t count = 0;
    for (int i = 1; i < argc; ++i) {
        for (const auto& entry : std::filesystem::directory_iterator(argv[i])) {
            if (!entry.is_regular_file()) continue;
            std::ifstream file(entry.path(), std::ios::binary);
            run_both(std::string(std::istreambuf_iterator<char>(file), {}));
            ++count;
        }
    }
    for (const std::string& bytes : generated_cases()) {
        run_both(bytes);
        ++count;
    }
    std::printf("%zu inputs passed\n", count);
    return count > 6 ? 0 : 1;
}

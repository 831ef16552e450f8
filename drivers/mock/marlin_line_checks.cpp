// Marlin's line reader and line checks (see marlin_line_checks.hpp).
#include "drivers/mock/marlin_line_checks.hpp"

#include <cstdlib>
#include <cstring>

namespace lamina {

std::optional<std::string> MarlinLineReader::feed(char c) {
    if (c == '\n' || c == '\r') {
        std::string line;
        line.swap(buffer_);
        in_comment_ = false;
        if (line.empty()) return std::nullopt;
        return line;
    }
    if (in_comment_) return std::nullopt;
    if (c == ';') {
        in_comment_ = true;
        return std::nullopt;
    }
    if (c == '\b') {
        if (!buffer_.empty()) buffer_.pop_back();
        return std::nullopt;
    }
    if (buffer_.size() < marlin_max_cmd_size - 1) buffer_.push_back(c);
    return std::nullopt;
}

void MarlinLineReader::clear() {
    buffer_.clear();
    in_comment_ = false;
}

int xor_checksum(std::string_view bytes) {
    unsigned char sum = 0;
    for (char c : bytes) sum = static_cast<unsigned char>(sum ^ static_cast<unsigned char>(c));
    return sum;
}

namespace {

std::string trimmed(std::string_view text) {
    std::size_t begin = text.find_first_not_of(' ');
    if (begin == std::string_view::npos) return {};
    std::size_t end = text.find_last_not_of(' ');
    return std::string(text.substr(begin, end - begin + 1));
}

// The command text as Marlin's parser sees it: after "N<digits>", before '*'.
std::string command_text(std::string_view line, bool numbered) {
    std::size_t pos = 0;
    if (numbered) {
        pos = 1;
        if (pos < line.size() && (line[pos] == '-' || line[pos] == '+')) ++pos;
        while (pos < line.size() && line[pos] >= '0' && line[pos] <= '9') ++pos;
    }
    std::string_view rest = line.substr(pos);
    if (std::size_t star = rest.rfind('*'); star != std::string_view::npos)
        rest = rest.substr(0, star);
    return trimmed(rest);
}

}  // namespace

LineCheck check_marlin_line(std::string_view raw, long long last_n) {
    std::size_t skip = raw.find_first_not_of(' ');
    std::string_view line = skip == std::string_view::npos ? std::string_view{} : raw.substr(skip);
    LineCheck result;
    const bool numbered = !line.empty() && line.front() == 'N';
    result.command = command_text(line, numbered);
    result.is_m110 = line.find("M110") != std::string_view::npos;
    if (!numbered) return result;

    std::string text(line);
    result.n = std::strtoll(text.c_str() + 1, nullptr, 10);
    const char* number_at = text.c_str();
    if (result.is_m110) {
        // "N0 M110 N5": the N after M110 is the new number.
        if (const char* second = std::strchr(text.c_str() + text.find("M110") + 4, 'N'))
            number_at = second;
    }
    const long long n = std::strtoll(number_at + 1, nullptr, 10);
    result.new_last_n = n;
    if (n != last_n + 1 && !result.is_m110) {
        result.verdict = LineCheck::Verdict::wrong_line_number;
        return result;
    }
    std::size_t star = text.rfind('*');
    if (star == std::string::npos) {
        result.verdict = LineCheck::Verdict::no_checksum;
        return result;
    }
    if (std::strtol(text.c_str() + star + 1, nullptr, 10) !=
        xor_checksum(std::string_view(text).substr(0, star)))
        result.verdict = LineCheck::Verdict::checksum_mismatch;
    return result;
}

const char* marlin_error_text(LineCheck::Verdict verdict) {
    switch (verdict) {
        case LineCheck::Verdict::wrong_line_number:
            return "Line Number is not Last Line Number+1, Last Line: ";
        case LineCheck::Verdict::no_checksum:
            return "No Checksum with line number, Last Line: ";
        case LineCheck::Verdict::checksum_mismatch:
            return "checksum mismatch, Last Line: ";
        case LineCheck::Verdict::accepted:
            break;
    }
    return "";
}

}  // namespace lamina

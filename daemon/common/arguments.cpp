// Implementation of the shared command-line parser (see arguments.hpp).
#include "daemon/common/arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace lamina {

Arguments& Arguments::option(const std::string& name, Kind kind) {
    declared_[name] = kind;
    return *this;
}

void Arguments::parse(const std::vector<std::string>& args) {
    bool only_positional = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (only_positional || arg.size() < 2 || arg[0] != '-' || arg == "-") {
            positional_.push_back(arg);
            continue;
        }
        if (arg == "--") {
            only_positional = true;
            continue;
        }
        std::string name = arg;
        std::optional<std::string> inline_value;
        if (auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
            name = arg.substr(0, eq);
            inline_value = arg.substr(eq + 1);
        }
        auto found = declared_.find(name);
        if (found == declared_.end()) {
            // A negative number is a positional, not an option.
            char* end = nullptr;
            std::strtod(arg.c_str(), &end);
            if (end && *end == '\0') {
                positional_.push_back(arg);
                continue;
            }
            throw UsageError("unknown option " + name);
        }
        if (found->second == Kind::flag) {
            if (inline_value) throw UsageError("option " + name + " takes no value");
            values_[name].push_back("1");
            continue;
        }
        std::string v;
        if (inline_value) {
            v = *inline_value;
        } else {
            if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
            v = args[++i];
        }
        if (found->second == Kind::value && values_.count(name))
            throw UsageError("option " + name + " given twice");
        values_[name].push_back(v);
    }
}

bool Arguments::has(const std::string& name) const { return values_.count(name) != 0; }

std::optional<std::string> Arguments::get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::string Arguments::get_or(const std::string& name, const std::string& fallback) const {
    auto v = get(name);
    return v ? *v : fallback;
}

std::vector<std::string> Arguments::all(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Arguments::parse_number(const std::string& text, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end == nullptr || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw UsageError(what + ": '" + text + "' is not a number");
    return v;
}

long long Arguments::parse_integer(const std::string& text, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || end == nullptr || *end != '\0' || errno == ERANGE)
        throw UsageError(what + ": '" + text + "' is not an integer");
    return v;
}

std::optional<double> Arguments::number(const std::string& name) const {
    auto v = get(name);
    if (!v) return std::nullopt;
    return parse_number(*v, name);
}

double Arguments::number_or(const std::string& name, double fallback) const {
    auto v = number(name);
    return v ? *v : fallback;
}

std::optional<long long> Arguments::integer(const std::string& name) const {
    auto v = get(name);
    if (!v) return std::nullopt;
    return parse_integer(*v, name);
}

long long Arguments::integer_or(const std::string& name, long long fallback) const {
    auto v = integer(name);
    return v ? *v : fallback;
}

}  // namespace lamina

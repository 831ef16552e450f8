// A small command-line parser shared by `lamina`, `laminad` and `laminactl`.
// Options are declared up front (flag, single value, repeatable value); an
// unknown option, a missing value or a value that is not a number is a
// UsageError naming the option, which the programs turn into exit status 2.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lamina {

class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

class Arguments {
public:
    enum class Kind { flag, value, repeated };

    // Declare an option such as "--tolerance" before parse().
    Arguments& option(const std::string& name, Kind kind);
    Arguments& flag(const std::string& name) { return option(name, Kind::flag); }
    Arguments& value(const std::string& name) { return option(name, Kind::value); }
    Arguments& repeated(const std::string& name) { return option(name, Kind::repeated); }

    // Accepts "--name value" and "--name=value"; everything not starting with
    // "--" (or after a lone "--") is positional. Short "-o" is accepted as an
    // alias when declared as such.
    void parse(const std::vector<std::string>& args);

    bool has(const std::string& name) const;
    std::optional<std::string> get(const std::string& name) const;
    std::string get_or(const std::string& name, const std::string& fallback) const;
    std::vector<std::string> all(const std::string& name) const;
    std::optional<double> number(const std::string& name) const;
    double number_or(const std::string& name, double fallback) const;
    std::optional<long long> integer(const std::string& name) const;
    long long integer_or(const std::string& name, long long fallback) const;
    const std::vector<std::string>& positional() const { return positional_; }

    // Parse a number given on the command line for `what`, or throw UsageError.
    static double parse_number(const std::string& text, const std::string& what);
    static long long parse_integer(const std::string& text, const std::string& what);

private:
    std::map<std::string, Kind> declared_;
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positional_;
};

}  // namespace lamina

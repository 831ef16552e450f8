// `lamina example NAME [-o FILE]`: writes one of the built-in example models
// (core/model/examples.hpp) in the `lamina-nurbs` format, to standard output
// or atomically to FILE. examples/models/*.json are made with it. Main thread.
#include <iostream>

#include "core/model/examples.hpp"
#include "core/model/model_json.hpp"
#include "daemon/cli/command.hpp"
#include "daemon/common/arguments.hpp"
#include "daemon/common/file_io.hpp"

namespace lamina::cli {
namespace {

constexpr const char* usage = "example NAME [-o FILE]";

std::string name_list() {
    std::string names;
    for (const std::string& n : example_model_names()) names += (names.empty() ? "" : ", ") + n;
    return names;
}

int run(const std::vector<std::string>& args) {
    Arguments arguments;
    arguments.value("-o").flag("--help");
    arguments.parse(args);
    if (arguments.has("--help")) {
        std::cout << "usage: lamina " << usage << "\n\nWrites a built-in example model as "
                  << "lamina-nurbs JSON (to FILE, or standard output).\nnames: " << name_list()
                  << "\n";
        return 0;
    }
    if (arguments.positional().size() != 1)
        throw UsageError("give exactly one example name (" + name_list() + ")");
    const std::string text = write_model_json(example_model(arguments.positional()[0]));
    if (auto output = arguments.get("-o")) {
        write_file_atomically(*output, text);
    } else {
        std::cout << text;
    }
    return 0;
}

const RegisterCommand registration{
    {"example", usage, "write a built-in example model as JSON", &run}};

}  // namespace
}  // namespace lamina::cli

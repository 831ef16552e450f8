// Whole-file reads and atomic writes (see file_io.hpp).
#include "daemon/common/file_io.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace lamina {

std::string read_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError("cannot read '" + path + "': it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
    std::ostringstream out;
    out << in.rdbuf();
    if (in.bad()) throw InputError("cannot read '" + path + "': read error");
    return out.str();
}

void write_file_atomically(const std::string& path, const std::string& contents) {
    const std::string temporary = path + ".partial";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
        out << contents;
        out.flush();
        if (!out) throw InputError("cannot write '" + path + "': write error");
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) throw InputError("cannot write '" + path + "': " + ec.message());
}

}  // namespace lamina

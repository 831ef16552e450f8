// Reading and writing whole files at the edge of the program (core/ is handed
// the bytes, never a path). Errors are InputError with the path and the
// system's reason, e.g. "cannot read 'x.json': No such file or directory".
#pragma once

#include <string>

namespace lamina {

std::string read_file(const std::string& path);
// Writes to a temporary file beside `path`, then renames it over `path`, so a
// reader never sees a half-written file.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace lamina

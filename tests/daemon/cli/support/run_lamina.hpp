// Test support: runs the built `lamina` binary with arguments through the
// shell (popen), capturing standard output and standard error separately, and
// a temporary directory per test for the files a command reads or writes.
#pragma once

#include <filesystem>
#include <string>

namespace lamina::test {

struct RunResult {
    int exit_status = -1;
    std::string out;  // standard output
    std::string err;  // standard error
};

// `arguments` is appended to the binary's path as shell words; quote paths
// with quoted().
RunResult run_lamina(const std::string& arguments);
std::string quoted(const std::string& word);

// A fresh directory, removed when the object goes.
class TemporaryDirectory {
  public:
    TemporaryDirectory();
    ~TemporaryDirectory();
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    std::filesystem::path path() const { return path_; }
    std::string write(const std::string& name, const std::string& text) const;

  private:
    std::filesystem::path path_;
};

std::string read_text_file(const std::filesystem::path& path);

}  // namespace lamina::test

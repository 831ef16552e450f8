// See file_store.hpp.
#include "daemon/control/file_store.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "daemon/control/base64.hpp"

namespace lamina::control {

namespace fs = std::filesystem;
using rpc::RpcError;

namespace {
double modified_time(const fs::path& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return 0;
    return static_cast<double>(info.st_mtim.tv_sec) + static_cast<double>(info.st_mtim.tv_nsec) * 1e-9;
}

bool inside(const fs::path& folder, const fs::path& path) {
    auto f = folder.begin(), p = path.begin();
    for (; f != folder.end(); ++f, ++p)
        if (p == path.end() || *f != *p) return false;
    return p != path.end();
}
}  // namespace

FileStore::FileStore(std::string models_dir) : models_dir_(std::move(models_dir)) {
    std::error_code ec;
    fs::create_directories(models_dir_, ec);
}

std::string FileStore::checked_path(const std::string& name) const {
    if (name.empty()) throw RpcError(rpc::invalid_params, "params.name: must not be empty");
    if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos ||
        name.find("..") != std::string::npos || name.find('\0') != std::string::npos || name.front() == '.')
        throw RpcError(rpc::forbidden, "forbidden: '" + name + "' is not a plain file name inside the models folder");
    std::error_code ec;
    fs::path folder = fs::weakly_canonical(models_dir_, ec);
    fs::path path = fs::weakly_canonical(fs::path(models_dir_) / name, ec);
    if (ec || !inside(folder, path))
        throw RpcError(rpc::forbidden, "forbidden: '" + name + "' resolves outside the models folder");
    return path.string();
}

std::string FileStore::temporary_path(const std::string& name) const {
    return (fs::path(models_dir_) / ("." + name + ".upload")).string();
}

std::string FileStore::resolve_existing(const std::string& name) const {
    std::string path = checked_path(name);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw RpcError(rpc::not_found, "not found: no model '" + name + "' in " + models_dir_);
    return path;
}

rpc::json FileStore::list() const {
    rpc::json files = rpc::json::array();
    std::error_code ec;
    std::vector<fs::directory_entry> entries;
    for (const auto& entry : fs::directory_iterator(models_dir_, ec))
        if (entry.is_regular_file() && entry.path().filename().string().front() != '.') entries.push_back(entry);
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
    for (const auto& entry : entries)
        files.push_back({{"name", entry.path().filename().string()},
                         {"size", entry.file_size()},
                         {"modified", modified_time(entry.path())}});
    return files;
}

rpc::json FileStore::upload(const std::string& name, long long offset, const std::string& base64_data, bool final) {
    std::string target = checked_path(name);
    if (base64_data.size() > (max_chunk_bytes / 3 + 1) * 4)
        throw RpcError(rpc::too_large, "too large: a chunk may hold at most " + std::to_string(max_chunk_bytes) + " bytes");
    auto bytes = decode_base64(base64_data);
    if (!bytes) throw RpcError(rpc::invalid_params, "params.data: not valid base64");
    if (bytes->size() > max_chunk_bytes)
        throw RpcError(rpc::too_large, "too large: a chunk may hold at most " + std::to_string(max_chunk_bytes) + " bytes");
    std::string temporary = temporary_path(name);
    std::error_code ec;
    long long stored = fs::exists(temporary, ec) ? static_cast<long long>(fs::file_size(temporary, ec)) : 0;
    if (offset != 0 && offset != stored)
        throw RpcError(rpc::invalid_params, "params.offset: " + std::to_string(offset) + " but " +
                                                std::to_string(stored) + " bytes are stored (send from there, or 0 to start over)");
    {
        std::ofstream out(temporary, std::ios::binary | (offset == 0 ? std::ios::trunc : std::ios::app));
        if (!out) throw RpcError(rpc::forbidden, "cannot write into the models folder " + models_dir_);
        out.write(bytes->data(), static_cast<std::streamsize>(bytes->size()));
        if (!out.flush()) throw RpcError(-32603, "write failed in " + models_dir_);
    }
    stored = offset + static_cast<long long>(bytes->size());
    if (final) {
        fs::rename(temporary, target, ec);
        if (ec) throw RpcError(-32603, "cannot store '" + name + "': " + ec.message());
    }
    return {{"name", name}, {"stored", stored}, {"final", final}};
}

void FileStore::remove(const std::string& name) {
    std::string path = resolve_existing(name);
    std::error_code ec;
    fs::remove(path, ec);
    if (ec) throw RpcError(-32603, "cannot delete '" + name + "': " + ec.message());
}

}  // namespace lamina::control

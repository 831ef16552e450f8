// The models folder as the control socket sees it: list, chunked upload
// (into a hidden temporary name, renamed into place on the final chunk), delete,
// and resolving a `file` parameter to a path. Every name is checked: a `/`,
// a `..`, a leading dot or a path that resolves outside the folder (a symlink)
// is refused with −32005; a missing file is −32002. Event-loop thread.
#pragma once

#include <cstddef>
#include <string>

#include "daemon/control/json_rpc.hpp"

namespace lamina::control {

class FileStore {
public:
    static constexpr std::size_t max_chunk_bytes = 1 << 20;

    explicit FileStore(std::string models_dir);

    // [{"name": "sphere.json", "size": 1234, "modified": 1765650000.0}, …] by name.
    rpc::json list() const;
    // Stores one chunk; `offset` must equal the bytes stored so far (0 starts
    // over). Returns {"stored": bytes so far, "final": bool}.
    rpc::json upload(const std::string& name, long long offset, const std::string& base64_data, bool final);
    void remove(const std::string& name);
    // The path of an existing model file, after the checks above.
    std::string resolve_existing(const std::string& name) const;
    const std::string& folder() const { return models_dir_; }

private:
    std::string checked_path(const std::string& name) const;
    std::string temporary_path(const std::string& name) const;
    std::string models_dir_;
};

}  // namespace lamina::control

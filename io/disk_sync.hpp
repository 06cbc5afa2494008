// Making writes durable: what a crash or a power cut cannot take back.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace springbok {

// Flushes a file, or a folder's entries, to the disk; throws
// std::runtime_error naming `owner` (the file the caller is writing) and why.
void sync_to_disk(const std::filesystem::path& path, const std::string& owner);

// Replaces `path` whole or not at all: `write` writes the temporary file it is
// given (path + ".tmp"), which is flushed to the disk, `before_rename` runs
// (the previous file kept aside, say), the temporary is renamed into place
// and the folder's entries are flushed. On failure the temporary is removed,
// `path` is left as it was, and the error is thrown on.
void replace_durably(const std::string& path, const std::function<void(const std::string& temporary)>& write,
                     const std::function<void()>& before_rename = {});

}  // namespace springbok

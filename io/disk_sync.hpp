// Making writes durable: what a crash or a power cut cannot take back.
#pragma once

#include <filesystem>
#include <string>

namespace springbok {

// Flushes a file, or a folder's entries, to the disk; throws
// std::runtime_error naming `owner` (the file the caller is writing) and why.
void sync_to_disk(const std::filesystem::path& path, const std::string& owner);

}  // namespace springbok

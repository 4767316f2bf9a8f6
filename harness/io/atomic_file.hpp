#pragma once
#include <string>

namespace rgbd {

/// Writes `content` to a temporary file beside `path`, flushes it to disk and renames it over `path`,
/// so readers see the old file or the whole new one, never half of it. Creates parent folders.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace rgbd

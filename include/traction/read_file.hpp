#pragma once
// Reading the whole of a file a user named (a state file, a hash file) with
// the refusals every loader gives, so a folder, a device or a huge file is a
// clear error and never an endless read.
#include <string>

namespace traction {

/// The file's bytes. Throws LoadError naming the file when it is missing, a
/// folder, not a regular file (a device such as /dev/zero, a pipe) or larger
/// than limits::kMaxFileBytes.
std::string readFileBounded(const std::string& path);

}  // namespace traction

#pragma once
// Writing a file so that a reader sees the old one or the new one, never a
// part: a temporary file beside the target (so the rename stays on one file
// system), written, flushed to disk (fsync), given the old file's mode, and
// renamed over the target. On any failure the temporary is removed and the
// old file is untouched.
#include <string>

namespace traction {

/// Writes `text` to `path` atomically. False with `error` = "PATH: cannot
/// write: REASON (the old file is unchanged)" when it cannot (a folder, no
/// space, no permission).
bool writeFileAtomically(const std::string& path, const std::string& text, std::string& error);

}  // namespace traction

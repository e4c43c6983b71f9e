#pragma once
// Writing a file so that a reader sees the old one or the new one, never a
// part: a temporary file beside the target (so the rename stays on one file
// system), written, flushed to disk (fsync), given the old file's mode, and
// renamed over the target. On any failure the temporary is removed and the
// old file is untouched.
//
// The temporary is named ".NAME.PID.XXXXXX" (PID the writer's process id).
// A writer killed before its rename (SIGKILL, a power cut) leaves one behind;
// the next write of the same target removes every such temporary whose
// process no longer runs (a live writer's, another process's, is left alone).
// Process ids are this machine's: on a folder shared between machines a
// writer on another one could lose its temporary, and then fails with the
// old file unchanged.
//
// A target that is not a regular file (a device such as /dev/null or
// /dev/stdout, a pipe) is written straight into: there is no old file to
// keep, and renaming over it would replace the device itself.
#include <string>

namespace traction {

/// Writes `text` to `path` atomically. False with `error` = "PATH: cannot
/// write: REASON (the old file is unchanged)" when it cannot (a folder, no
/// space, no permission).
bool writeFileAtomically(const std::string& path, const std::string& text, std::string& error);

/// The same for a writer that streams (a CSV written tick by tick, a PNG
/// encoder): open(), write to writePath() with any stream or FILE*, close
/// that stream, then commit(). Not committed (an error, an exception): the
/// destructor removes the temporary and the old file stays as it was.
class AtomicFile {
public:
    AtomicFile() = default;
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Creates the temporary (and removes stale ones of `path`). False with
    /// `error` as writeFileAtomically's when it cannot. `flush_to_disk`
    /// false skips the fsync before the rename: still never a part under the
    /// final name when the writer fails or is killed, but after a power cut
    /// the new file may be empty. For outputs made again at will (a render's
    /// thousands of frames: the fsync tripled the time of writing them).
    bool open(const std::string& path, std::string& error, bool flush_to_disk = true);
    /// Where to write: the temporary, or the target itself when that is a
    /// device or a pipe.
    const std::string& writePath() const { return write_path_; }
    /// Flushes the temporary to disk, gives it the old file's mode and renames
    /// it over the target. False with `error` (and the temporary removed)
    /// when that fails, or when `written_ok` is false (the caller's stream
    /// failed: `why` is its reason).
    bool commit(std::string& error, bool written_ok = true, const std::string& why = "");

private:
    std::string path_, target_, write_path_;
    int fd_ = -1;
    unsigned mode_ = 0;
    bool straight_ = false;
    bool sync_ = true;
    void abandon();
};

/// Removes the temporaries of `path` (".NAME.PID.XXXXXX" beside it) whose
/// process was gone when this process first looked in that folder (each
/// folder is read once a process, so a render's thousands of frames do not
/// read it thousands of times); how many. AtomicFile::open calls it.
int removeStaleTemporaries(const std::string& path);

}  // namespace traction

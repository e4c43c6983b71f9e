// One atomic writer for every file the tools write (issue 24): the old file
// stays whole until the new one is complete on disk.
#include "traction/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace fs = std::filesystem;

namespace traction {

namespace {
// The process's umask (read by setting it and setting it back: POSIX has no
// query; nothing else here creates files meanwhile).
mode_t currentUmask() {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
}
}  // namespace

// Straight into what is not a regular file (a device such as /dev/null or
// /dev/stdout, a pipe): there is no old file to keep, and renaming a
// temporary over it would replace the device itself.
bool writeStraight(const std::string& path, const std::string& text, std::string& error) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int saved_errno = errno;
    if (f && std::fclose(f) != 0) ok = false;
    if (!ok) error = path + ": cannot write: " + std::strerror(saved_errno ? saved_errno : EIO);
    return ok;
}

bool writeFileAtomically(const std::string& path, const std::string& text, std::string& error) {
    std::error_code ec;
    if (fs::is_directory(fs::path(path), ec)) {
        error = path + ": cannot write: it is a folder";
        return false;
    }
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;  // follows a link to what it names
    if (exists && !S_ISREG(st.st_mode)) return writeStraight(path, text, error);
    // Through a link to a regular file: the file it names is replaced, the
    // link kept.
    fs::path target(path);
    if (exists && fs::is_symlink(fs::symlink_status(target, ec))) target = fs::canonical(target, ec);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~currentUmask());
    std::string tmp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
    const int fd = mkstemp(tmp.data());
    if (fd < 0) {
        error = path + ": cannot write: cannot create a file in " + dir.string() + ": " + std::strerror(errno) +
                " (the old file is unchanged)";
        return false;
    }
    const char* p = text.data();
    std::size_t left = text.size();
    bool ok = true;
    while (ok && left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) ok = false;
        else {
            p += n;
            left -= static_cast<std::size_t>(n);
        }
    }
    int saved_errno = ok ? 0 : errno;
    if (ok && ::fsync(fd) != 0) {
        ok = false;
        saved_errno = errno;
    }
    // mkstemp makes the file private (0600): the new file gets the old one's
    // mode (a private level stays private; issue 24: it was set to 0644
    // whatever it had), a file that was not there the mode a new file gets
    // (0666 less the umask).
    if (ok) ::fchmod(fd, mode);
    if (::close(fd) != 0 && ok) {
        ok = false;
        saved_errno = errno;
    }
    if (ok && std::rename(tmp.c_str(), target.c_str()) != 0) {
        ok = false;
        saved_errno = errno;
    }
    if (!ok) {
        std::remove(tmp.c_str());
        error = path + ": cannot write: " + std::strerror(saved_errno) + " (the old file is unchanged)";
    }
    return ok;
}

}  // namespace traction

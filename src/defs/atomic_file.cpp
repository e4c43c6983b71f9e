// One atomic writer for every file the tools write (issue 24): the old file
// stays whole until the new one is complete on disk.
#include "traction/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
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

// The target a write replaces: through a link to a regular file, the file it
// names (the link is kept).
fs::path targetOf(const std::string& path, bool exists) {
    std::error_code ec;
    fs::path target(path);
    if (exists && fs::is_symlink(fs::symlink_status(target, ec))) target = fs::canonical(target, ec);
    return target;
}

fs::path folderOf(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }

// Whether process `pid` still runs (EPERM: it does, as another user's).
bool alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

std::string unchanged(const std::string& path, const std::string& reason) {
    return path + ": cannot write: " + reason + " (the old file is unchanged)";
}
}  // namespace

int removeStaleTemporaries(const std::string& path) {
    struct stat st {};
    const fs::path target = targetOf(path, ::stat(path.c_str(), &st) == 0);
    const std::string prefix = "." + target.filename().string() + ".";
    std::error_code ec;
    int removed = 0;
    for (fs::directory_iterator it(folderOf(target), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        // ".NAME." then the pid's digits, ".", and mkstemp's six characters.
        if (name.size() < prefix.size() + 9 || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string rest = name.substr(prefix.size());
        const std::size_t dot = rest.size() - 7;
        if (rest[dot] != '.' || dot == 0 || dot > 10) continue;
        if (rest.find_first_not_of("0123456789") != dot) continue;
        const long pid = std::strtol(rest.substr(0, dot).c_str(), nullptr, 10);
        if (pid <= 0 || pid == static_cast<long>(::getpid()) || alive(pid)) continue;
        std::error_code rm;
        if (fs::is_regular_file(fs::symlink_status(it->path(), rm)) && fs::remove(it->path(), rm)) ++removed;
    }
    return removed;
}

AtomicFile::~AtomicFile() { abandon(); }

void AtomicFile::abandon() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!straight_ && !write_path_.empty()) std::remove(write_path_.c_str());
    write_path_.clear();
}

bool AtomicFile::open(const std::string& path, std::string& error) {
    abandon();
    path_ = path;
    std::error_code ec;
    if (fs::is_directory(fs::path(path), ec)) {
        error = path + ": cannot write: it is a folder";
        return false;
    }
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;  // follows a link to what it names
    straight_ = exists && !S_ISREG(st.st_mode);
    if (straight_) {
        write_path_ = path;
        return true;
    }
    const fs::path target = targetOf(path, exists);
    const fs::path dir = folderOf(target);
    target_ = target.string();
    mode_ = exists ? (st.st_mode & 07777) : (0666 & ~currentUmask());
    removeStaleTemporaries(path);
    std::string tmp =
        (dir / ("." + target.filename().string() + "." + std::to_string(::getpid()) + ".XXXXXX")).string();
    fd_ = mkstemp(tmp.data());
    if (fd_ < 0) {
        error = unchanged(path, "cannot create a file in " + dir.string() + ": " + std::strerror(errno));
        return false;
    }
    write_path_ = tmp;
    return true;
}

bool AtomicFile::commit(std::string& error, bool written_ok, const std::string& why) {
    if (write_path_.empty()) {
        error = path_ + ": cannot write: not open";
        return false;
    }
    if (straight_) {
        if (!written_ok) error = path_ + ": cannot write: " + why;
        write_path_.clear();
        return written_ok;
    }
    bool ok = written_ok;
    std::string reason = why;
    auto failed = [&](const char* what) {
        ok = false;
        reason = std::string(what) + std::strerror(errno);
    };
    if (ok && ::fsync(fd_) != 0) failed("");
    // mkstemp makes the file private (0600): the new file gets the old one's
    // mode (a private level stays private; issue 24: it was set to 0644
    // whatever it had), a file that was not there the mode a new file gets
    // (0666 less the umask).
    if (ok) ::fchmod(fd_, static_cast<mode_t>(mode_));
    if (::close(fd_) != 0 && ok) failed("");
    fd_ = -1;
    if (ok && std::rename(write_path_.c_str(), target_.c_str()) != 0) failed("");
    if (!ok) {
        abandon();
        error = unchanged(path_, reason);
        return false;
    }
    write_path_.clear();
    return true;
}

bool writeFileAtomically(const std::string& path, const std::string& text, std::string& error) {
    AtomicFile file;
    if (!file.open(path, error)) return false;
    std::FILE* f = std::fopen(file.writePath().c_str(), "wb");
    bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
    int saved_errno = ok ? 0 : (errno ? errno : EIO);
    if (f && std::fclose(f) != 0 && ok) {
        ok = false;
        saved_errno = errno ? errno : EIO;
    }
    return file.commit(error, ok, ok ? "" : std::strerror(saved_errno));
}

}  // namespace traction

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
#include <map>
#include <mutex>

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

namespace {
// ".NAME.PID.XXXXXX": NAME and PID when `file` is named so (mkstemp's six
// characters after the last dot, the pid's digits before it).
bool parseTemporary(const std::string& file, std::string& name, long& pid) {
    if (file.size() < 11 || file[0] != '.' || file[file.size() - 7] != '.') return false;
    const std::size_t end = file.size() - 7;
    const std::size_t dot = file.rfind('.', end - 1);
    if (dot == std::string::npos || dot < 2 || end - dot < 2 || end - dot > 11) return false;
    if (file.find_first_not_of("0123456789", dot + 1) != end) return false;
    name = file.substr(1, dot - 1);
    pid = std::strtol(file.substr(dot + 1, end - dot - 1).c_str(), nullptr, 10);
    return pid > 0;
}

// What a folder held when this process first wrote into it: the temporaries
// of processes that were gone then, by target name. A folder is read once
// (a render writing thousands of frames into one would otherwise read it
// for each); a temporary left later, by a writer killed while this one ran,
// is found by the next process.
struct Folders {
    std::mutex mutex;
    std::map<std::string, std::multimap<std::string, std::string>> stale;  // folder -> name -> file
};
Folders& folders() {
    static Folders f;
    return f;
}
}  // namespace

int removeStaleTemporaries(const std::string& path) {
    struct stat st {};
    const fs::path target = targetOf(path, ::stat(path.c_str(), &st) == 0);
    const fs::path dir = folderOf(target);
    std::error_code ec;
    const std::string key = fs::absolute(dir, ec).lexically_normal().string();
    Folders& f = folders();
    std::lock_guard<std::mutex> lock(f.mutex);
    auto it = f.stale.find(key);
    if (it == f.stale.end()) {
        it = f.stale.emplace(key, std::multimap<std::string, std::string>{}).first;
        for (fs::directory_iterator d(dir, ec), end; !ec && d != end; d.increment(ec)) {
            std::string name;
            long pid = 0;
            const std::string file = d->path().filename().string();
            if (!parseTemporary(file, name, pid) || pid == static_cast<long>(::getpid()) || alive(pid)) continue;
            it->second.emplace(name, d->path().string());
        }
    }
    int removed = 0;
    const auto range = it->second.equal_range(target.filename().string());
    for (auto k = range.first; k != range.second; ++k) {
        std::error_code rm;
        if (fs::is_regular_file(fs::symlink_status(k->second, rm)) && fs::remove(k->second, rm)) ++removed;
    }
    it->second.erase(range.first, range.second);
    return removed;
}

AtomicFile::~AtomicFile() { abandon(); }

void AtomicFile::abandon() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!straight_ && !write_path_.empty()) std::remove(write_path_.c_str());
    write_path_.clear();
}

bool AtomicFile::open(const std::string& path, std::string& error, bool flush_to_disk) {
    abandon();
    path_ = path;
    sync_ = flush_to_disk;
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
    if (ok && sync_ && ::fsync(fd_) != 0) failed("");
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

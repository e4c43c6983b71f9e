// The atomic writer every tool writes files with (issue 24).
#include "traction/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using traction::writeFileAtomically;

namespace {
struct TempDir {
    explicit TempDir(const std::string& tag = "")
        : path(fs::temp_directory_path() / ("traction_atomic_" + std::to_string(::getpid()) + tag)) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    fs::path path;
};
std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
std::size_t entries(const fs::path& dir) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
    return n;
}
}  // namespace

TEST(AtomicFile, WritesAndReplacesWholeAndLeavesNoTemporary) {
    TempDir d;
    const fs::path f = d.path / "level.json";
    std::string error;
    ASSERT_TRUE(writeFileAtomically(f.string(), "first", error)) << error;
    EXPECT_EQ(read(f), "first");
    ASSERT_TRUE(writeFileAtomically(f.string(), "second, longer", error)) << error;
    EXPECT_EQ(read(f), "second, longer");
    EXPECT_EQ(entries(d.path), 1u);  // no .level.json.XXXXXX left beside it
}

TEST(AtomicFile, KeepsTheOldFilesMode) {
    // A private level stays private (the editor's save made every file 0644).
    TempDir d;
    const fs::path f = d.path / "private.json";
    std::ofstream(f) << "old";
    ASSERT_EQ(::chmod(f.c_str(), 0600), 0);
    std::string error;
    ASSERT_TRUE(writeFileAtomically(f.string(), "new", error)) << error;
    struct stat st{};
    ASSERT_EQ(::stat(f.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    ASSERT_EQ(::chmod(f.c_str(), 0640), 0);
    ASSERT_TRUE(writeFileAtomically(f.string(), "newer", error)) << error;
    ASSERT_EQ(::stat(f.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(AtomicFile, AFailureLeavesTheOldFileAndSaysWhy) {
    TempDir d;
    // A folder where the file should be.
    const fs::path folder = d.path / "a_folder";
    fs::create_directories(folder);
    std::string error;
    EXPECT_FALSE(writeFileAtomically(folder.string(), "x", error));
    EXPECT_EQ(error, folder.string() + ": cannot write: it is a folder");
    // A folder that does not exist: nothing is created, the reason is named.
    const fs::path missing = d.path / "no_such_folder" / "level.json";
    EXPECT_FALSE(writeFileAtomically(missing.string(), "x", error));
    EXPECT_NE(error.find("cannot create a file in"), std::string::npos) << error;
    EXPECT_NE(error.find("(the old file is unchanged)"), std::string::npos) << error;
    // A "folder" that is a file.
    const fs::path f = d.path / "kept.json";
    std::ofstream(f) << "old and whole";
    EXPECT_FALSE(writeFileAtomically((f / "child").string(), "x", error));
    EXPECT_EQ(read(f), "old and whole");
}

TEST(AtomicFile, AFullDiskLeavesTheOldFileWhole) {
    // A full disk, injected: a child process whose file-size limit is 16
    // bytes (write then fails with EFBIG, as with ENOSPC) writes 4 KB over a
    // file (a plain stream left the old one truncated to what fitted).
    TempDir d;
    const fs::path f = d.path / "level.json";
    std::ofstream(f) << "the old level, whole";
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{16, 16};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        std::string error;
        const bool wrote = writeFileAtomically(f.string(), std::string(4096, 'x'), error);
        const bool named = error.find("(the old file is unchanged)") != std::string::npos;
        std::_Exit(!wrote && named ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    EXPECT_EQ(read(f), "the old level, whole");
    EXPECT_EQ(entries(d.path), 1u);  // the temporary was removed
}

TEST(AtomicFile, ADeviceIsWrittenStraightAndALinkKept) {
    // /dev/null as an output (`--summary /dev/null`): written into, never
    // replaced by a renamed file (as root that would remove the device).
    std::string error;
    ASSERT_TRUE(writeFileAtomically("/dev/null", "discarded", error)) << error;
    struct stat st{};
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    // A link to a regular file: the file it names gets the text, the link stays.
    TempDir d;
    const fs::path real = d.path / "real.json", link = d.path / "link.json";
    std::ofstream(real) << "old";
    fs::create_symlink(real, link);
    ASSERT_TRUE(writeFileAtomically(link.string(), "new", error)) << error;
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(read(real), "new");
}

namespace {
// Temporaries beside a target: ".NAME.*".
std::size_t temporaries(const fs::path& dir, const std::string& name) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind("." + name + ".", 0) == 0;
    return n;
}
// `fn` run in a child process: its result (0..255).
template <typename Fn>
int inChild(Fn fn) {
    const pid_t child = ::fork();
    if (child == 0) std::_Exit(fn());
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
// A process id that is not running: a child that has been reaped.
pid_t deadPid() {
    const pid_t child = ::fork();
    if (child == 0) std::_Exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}
}  // namespace

TEST(AtomicFile, AStreamedWriteIsWholeOrNothing) {
    TempDir d;
    const fs::path f = d.path / "telemetry.csv";
    std::ofstream(f) << "old,csv\n";
    std::string error;
    {
        traction::AtomicFile file;
        ASSERT_TRUE(file.open(f.string(), error)) << error;
        // The temporary carries this process's id.
        const std::string tmp = fs::path(file.writePath()).filename().string();
        EXPECT_EQ(tmp.rfind(".telemetry.csv." + std::to_string(::getpid()) + ".", 0), 0u) << tmp;
        std::ofstream(file.writePath()) << "half a";
        EXPECT_EQ(read(f), "old,csv\n");  // nothing under the final name yet
        // Not committed (an exception, an early return): the old file stays.
    }
    EXPECT_EQ(read(f), "old,csv\n");
    EXPECT_EQ(temporaries(d.path, "telemetry.csv"), 0u);
    {
        traction::AtomicFile file;
        ASSERT_TRUE(file.open(f.string(), error)) << error;
        std::ofstream(file.writePath()) << "broken";
        EXPECT_FALSE(file.commit(error, false, "error writing telemetry"));
        EXPECT_EQ(error, f.string() + ": cannot write: error writing telemetry (the old file is unchanged)");
    }
    EXPECT_EQ(read(f), "old,csv\n");
    EXPECT_EQ(temporaries(d.path, "telemetry.csv"), 0u);
    traction::AtomicFile file;
    ASSERT_TRUE(file.open(f.string(), error)) << error;
    std::ofstream(file.writePath()) << "new,csv\n";
    ASSERT_TRUE(file.commit(error)) << error;
    EXPECT_EQ(read(f), "new,csv\n");
    EXPECT_EQ(entries(d.path), 1u);
}

TEST(AtomicFile, AKilledWritersTemporaryIsRemovedByTheNextWrite) {
    // A writer killed before its rename leaves ".NAME.PID.XXXXXX" (the editor
    // killed mid-save did, issue 24). The next write of the same target
    // removes those of processes that are gone, and only those. (A folder of
    // its own: this process has not written into it.)
    TempDir d("_stale");
    const fs::path f = d.path / "level.json";
    std::ofstream(f) << "the old level";
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        traction::AtomicFile file;
        std::string error;
        if (!file.open(f.string(), error)) std::_Exit(1);
        std::ofstream(file.writePath()) << "half a lev";
        ::kill(::getpid(), SIGKILL);  // before the rename
        std::_Exit(2);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(read(f), "the old level");
    ASSERT_EQ(temporaries(d.path, "level.json"), 1u);
    // A live process's temporary (pid 1 runs), another target's, and names
    // that only look alike are kept.
    const std::string live = ".level.json.1.abcdef", other = ".other.json." + std::to_string(deadPid()) + ".abcdef";
    const std::string odd = ".level.json.12x.abcdef", short_suffix = ".level.json." + std::to_string(deadPid()) + ".abc";
    for (const std::string& name : {live, other, odd, short_suffix}) std::ofstream(d.path / name) << "x";
    // The next write is another process's (a process reads a folder once,
    // the first time it writes there).
    EXPECT_EQ(inChild([&] {
                  std::string error;
                  return writeFileAtomically(f.string(), "the new level", error) ? 0 : 1;
              }),
              0);
    EXPECT_EQ(read(f), "the new level");
    EXPECT_EQ(temporaries(d.path, "level.json"), 3u);  // live, odd, short_suffix
    for (const std::string& name : {live, other, odd, short_suffix}) EXPECT_TRUE(fs::exists(d.path / name)) << name;
    // A dead process's one made by hand goes the same way.
    std::ofstream(d.path / (".level.json." + std::to_string(deadPid()) + ".Zz9_-q")) << "x";
    EXPECT_EQ(inChild([&] { return traction::removeStaleTemporaries(f.string()); }), 1);
    EXPECT_EQ(temporaries(d.path, "level.json"), 3u);
}

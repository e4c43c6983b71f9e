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
    TempDir() : path(fs::temp_directory_path() / ("traction_atomic_" + std::to_string(::getpid()))) {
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

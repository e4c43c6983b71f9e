#include "traction/data_paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "json/json_reader.hpp"
#include "traction/load_error.hpp"

namespace fs = std::filesystem;

namespace traction {

namespace {

// The package data folders the program registered (data_paths.hpp, step 3).
struct PackageDirs {
    std::mutex mutex;
    std::vector<std::string> dirs;
};

PackageDirs& packageDirs() {
    static PackageDirs p;  // built on first use: safe from any static initialiser
    return p;
}

void addUnique(std::vector<std::string>& dirs, std::string dir) {
    if (!dir.empty() && std::find(dirs.begin(), dirs.end(), dir) == dirs.end())
        dirs.push_back(std::move(dir));
}

}  // namespace

namespace detail {

bool addPackageDataDir(const char* dir) {
    PackageDirs& p = packageDirs();
    const std::lock_guard<std::mutex> lock(p.mutex);
    if (dir) addUnique(p.dirs, dir);
    return true;
}

}  // namespace detail

std::vector<std::string> dataDirs() {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("TRACTION_DATA_DIR"); env && *env) addUnique(dirs, env);
    // The program's own prefix: <prefix>/bin/traction → <prefix>/share/traction.
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) addUnique(dirs, (exe.parent_path().parent_path() / "share" / "traction").string());
    {
        PackageDirs& p = packageDirs();
        const std::lock_guard<std::mutex> lock(p.mutex);
        for (const auto& d : p.dirs) addUnique(dirs, d);
    }
    // The prefix configured at build time (CMAKE_INSTALL_PREFIX, CMakeLists.txt).
    addUnique(dirs, TRACTION_CONFIGURED_DATA_DIR);
    return dirs;
}

bool isPathReference(const std::string& s) {
    // "." and ".." name folders, never a bundled file.
    return s == "." || s == ".." || s.find('/') != std::string::npos ||
           (s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0);
}

std::string resolveRelative(const std::string& base_dir, const std::string& path) {
    const fs::path p(path);
    return p.is_absolute() || base_dir.empty() ? path : (fs::path(base_dir) / p).string();
}

std::string fileFormat(const std::string& path) {
    const nlohmann::json doc = jsonio::parse(jsonio::readFile(path), path);
    if (!doc.is_object()) return "";
    const auto it = doc.find("format");
    return it != doc.end() && it->is_string() ? it->get<std::string>() : "";
}

std::string bundledPath(const std::string& relative, const std::string& what) {
    std::error_code ec;
    const std::vector<std::string> dirs = dataDirs();
    std::string searched;
    for (const auto& dir : dirs) {
        const fs::path p = fs::path(dir) / relative;
        if (fs::is_regular_file(p, ec)) return p.string();
        searched += (searched.empty() ? "" : ", ") + dir;
    }
    throw LoadError(relative, "", "no bundled " + what + " of that name (searched " + searched +
                                      "; set TRACTION_DATA_DIR to add a folder)");
}

}  // namespace traction

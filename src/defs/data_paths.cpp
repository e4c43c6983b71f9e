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

std::string bundledNameFor(const std::string& name_or_path, const std::string& folder, const std::string& base_dir) {
    if (!isPathReference(name_or_path)) return name_or_path;
    if (name_or_path.find('/') != std::string::npos) return "";
    std::error_code ec;
    if (fs::exists(resolveRelative(base_dir, name_or_path), ec)) return "";  // a file here wins
    const std::string name = fs::path(name_or_path).stem().string();
    for (const std::string& dir : dataDirs())
        if (fs::is_regular_file(fs::path(dir) / folder / name_or_path, ec)) return name;
    return "";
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
    // The names there are, so a slip shows what was meant.
    const fs::path rel(relative);
    const std::vector<std::string> names = bundledNames(rel.parent_path().generic_string());
    std::string listed;
    for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
    const std::string near = nearestName(rel.stem().string(), names);
    throw LoadError(relative, "", "no bundled " + what + " of that name" +
                                      (near.empty() ? "" : "; did you mean \"" + near + "\"?") + " (bundled: " +
                                      (listed.empty() ? "none" : listed) + "; searched " + searched +
                                      "; set TRACTION_DATA_DIR to add a folder)");
}

std::vector<std::string> bundledNames(const std::string& folder) {
    std::vector<std::string> names;
    for (const std::string& dir : dataDirs()) {
        std::error_code ec;
        fs::directory_iterator it(fs::path(dir) / folder, ec), end;
        for (; !ec && it != end; it.increment(ec)) {
            const fs::path& p = it->path();
            std::error_code file_ec;
            if (p.extension() == ".json" && fs::is_regular_file(p, file_ec)) names.push_back(p.stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions
// and swaps of two neighbours ("ctiy" is one from "city") each count one.
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

}  // namespace

std::string nearestName(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_distance = static_cast<std::size_t>(-1);
    for (const std::string& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    if (!best.empty() && best_distance <= std::max<std::size_t>(1, word.size() / 3)) return best;
    // The one name the word begins ("--vid" for "--video").
    std::string prefixed;
    if (word.size() >= 3)
        for (const std::string& c : candidates)
            if (c.size() > word.size() && c.compare(0, word.size(), word) == 0) {
                if (!prefixed.empty()) return "";
                prefixed = c;
            }
    return prefixed;
}

}  // namespace traction

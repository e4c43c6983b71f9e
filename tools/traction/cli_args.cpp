#include "cli_args.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "traction/data_paths.hpp"

namespace traction::cli {

bool ArgCursor::next() {
    if (inline_value_)
        throw UsageError(current_ + " takes no value, got \"" + current_ + "=" + *inline_value_ + "\"");
    if (++i_ >= args_.size()) return false;
    current_ = args_[i_];
    // "--opt=value": the option and its value in one argument.
    if (current_.size() > 2 && current_.compare(0, 2, "--") == 0) {
        const std::size_t eq = current_.find('=');
        if (eq != std::string::npos && eq > 2) {
            inline_value_ = current_.substr(eq + 1);
            current_.resize(eq);
        }
    }
    return true;
}

std::string ArgCursor::value() {
    if (inline_value_) {
        std::string v = std::move(*inline_value_);
        inline_value_.reset();
        return v;
    }
    if (i_ + 1 >= args_.size()) throw UsageError(current_ + " needs a value");
    return args_[++i_];
}

bool hasOption(const Args& args, const char* name) {
    const std::string n = name;
    return std::any_of(args.begin(), args.end(), [&](const std::string& a) {
        return a == n || (a.size() > n.size() && a.compare(0, n.size(), n) == 0 && a[n.size()] == '=');
    });
}

std::string replayReference(const std::string& name_or_path, const std::string& folder, const std::string& out_dir) {
    const std::string bundled = bundledNameFor(name_or_path, folder);
    if (!bundled.empty()) return bundled;
    namespace fs = std::filesystem;
    return fs::relative(fs::absolute(name_or_path), fs::absolute(out_dir)).generic_string();
}

std::vector<std::string> usageOptions(const std::string& usage) {
    std::vector<std::string> names;
    for (std::size_t i = usage.find("--"); i != std::string::npos; i = usage.find("--", i + 2)) {
        if (i > 0 && !std::isspace(static_cast<unsigned char>(usage[i - 1])) && usage[i - 1] != '[' &&
            usage[i - 1] != '|' && usage[i - 1] != '(')
            continue;  // inside a word ("a--b"), not an option
        std::size_t j = i + 2;
        while (j < usage.size() && (std::isalnum(static_cast<unsigned char>(usage[j])) || usage[j] == '-')) ++j;
        if (j == i + 2) continue;
        std::string name = usage.substr(i, j - i);
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(std::move(name));
    }
    return names;
}


long long parseInteger(const std::string& flag, const std::string& text, long long lo, long long hi) {
    char* end = nullptr;
    const long long n = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end || n < lo || n > hi)
        throw UsageError(flag + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                         ", got \"" + text + "\"");
    return n;
}

double parseNumber(const std::string& flag, const std::string& text, double lo, double hi) {
    char* end = nullptr;
    const double d = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || !(d >= lo && d <= hi))
        throw UsageError(flag + " must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "], got \"" + text + "\"");
    return d;
}

void parseSize(const std::string& flag, const std::string& text, int max_side, int& width, int& height) {
    const std::string shape = flag + " " + text + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720";
    const std::size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError(shape);
    auto side = [&](const std::string& s, const char* what) {
        char* end = nullptr;
        const long n = std::strtol(s.c_str(), &end, 10);
        if (s.empty() || *end) throw UsageError(shape);
        if (n < 1 || n > max_side)
            throw UsageError(flag + " " + text + ": " + what + " " + s + " is out of range; each side must be 1.." +
                             std::to_string(max_side) + " pixels");
        return static_cast<int>(n);
    };
    width = side(text.substr(0, x), "width");
    height = side(text.substr(x + 1), "height");
}

}  // namespace traction::cli

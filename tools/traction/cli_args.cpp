#include "cli_args.hpp"

#include <cstdlib>

namespace traction::cli {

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

#pragma once
// Strict, path-aware reading of JSON documents for every loader (vehicles,
// engines, levels, replays). Internal to the library: nlohmann::json does not
// appear in any public header.
//
// A JsonObject wraps one JSON object, remembers its JSON pointer and the file
// it came from, and throws traction::LoadError naming both for a wrong type, a
// value out of range, a missing required key, or (at finish()) a key nobody
// asked for. So unknown keys are errors, not silently ignored typos.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "traction/load_error.hpp"

namespace traction::jsonio {

using nlohmann::json;

/// Reads the whole file; throws LoadError when it is missing ("cannot open:
/// …"), a folder, not a regular file (a device such as /dev/zero, a pipe), or
/// larger than limits::kMaxFileBytes.
std::string readFile(const std::string& path);

/// Parses text; text that is not JSON throws LoadError with "line:column", and
/// so do a number out of a double's range (1e400), a key repeated in one
/// object (both positions given) and nesting deeper than limits::kMaxJsonDepth.
json parse(const std::string& text, const std::string& file_label);

/// Runs a reader; an nlohmann exception its own checks did not foresee still
/// becomes a LoadError naming the file, never an exception of another type.
template <typename F>
auto guarded(const std::string& file_label, F read) -> decltype(read()) {
    try {
        return read();
    } catch (const json::exception& e) {
        throw LoadError(file_label, "", std::string("unexpected value: ") + e.what());
    }
}

/// Text from a file as a message quotes it: in double quotes, cut after
/// limits::kMaxQuotedChars characters with "…".
std::string quote(const std::string& s);
/// The same without the quotes.
std::string truncated(const std::string& s);

/// Whether v is a JSON integer (signed or unsigned: 2^63 and above are unsigned).
bool isInteger(const json& v);
/// An integer as written (never wrapped: 18446744073709551615 stays that),
/// or a non-integer as a message names it.
std::string integerText(const json& v);
/// An integer within [min, max]; throws "expected <what>, got …" or "must be
/// within [min, max], got …" at `pointer`.
long long checkedInteger(const json& v, long long min, long long max, const std::string& file,
                         const std::string& pointer, const std::string& what);

/// Human name of a JSON value's type ("a number", "a string", …).
const char* typeName(const json& v);

/// Inclusive or exclusive bound checks for numbers.
/// The smallest value a number read in a range (0, x] may have: what is
/// smaller (a subnormal, 1e-320) means nothing as a physical value and turns
/// infinite where the model divides by it (issue 24). Ranges [0, x] keep 0
/// for "none" or "derived", and their callers check any minimum of their own.
inline constexpr double kMinMagnitude = 1e-9;

struct Range {
    double min = -1e300;
    double max = 1e300;
    bool min_exclusive = false;
    bool max_exclusive = false;
    static Range positive() { return {0.0, 1e300, true, false}; }
    static Range nonNegative() { return {0.0, 1e300, false, false}; }
    static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
    static Range any() { return {}; }
};

class JsonObject {
public:
    /// Throws LoadError when v is not an object.
    JsonObject(const json& v, std::string file, std::string pointer);

    const std::string& file() const { return file_; }
    const std::string& pointer() const { return pointer_; }
    /// JSON pointer of a member: pointer() + "/" + key (escaped per RFC 6901).
    std::string pointerOf(const std::string& key) const;

    bool has(const std::string& key) const;
    /// The raw value (marks it used); throws when missing.
    const json& raw(const std::string& key);

    // Optional members leave `out` (the default) alone when absent.
    void number(const std::string& key, double& out, Range r = Range::any());
    void integer(const std::string& key, int& out, int min, int max);
    void boolean(const std::string& key, bool& out);
    void string(const std::string& key, std::string& out);
    /// One of `choices`; returns its index, or -1 when absent.
    int choice(const std::string& key, const std::vector<std::string>& choices);

    // Required members throw when absent.
    double requireNumber(const std::string& key, Range r = Range::any());
    std::string requireString(const std::string& key);

    /// A nested object; throws when missing (required) or of the wrong type.
    JsonObject object(const std::string& key);
    /// Elements of an array member; throws when missing or not an array.
    const json& array(const std::string& key);

    /// Throws for the first key present but never read.
    void finish() const;

    /// Throws LoadError at this object's member `key`.
    [[noreturn]] void fail(const std::string& key, const std::string& detail) const;
    /// Throws LoadError at this object itself.
    [[noreturn]] void failHere(const std::string& detail) const;

private:
    const json& v_;
    std::string file_;
    std::string pointer_;
    std::vector<std::string> used_;
    void use(const std::string& key);
};

/// Checks a number against a range; throws at `pointer` in `file`.
double checkedNumber(const json& v, Range r, const std::string& file, const std::string& pointer);

/// A [x, y] pair of numbers.
struct XY {
    double x, y;
};
XY checkedXY(const json& v, const std::string& file, const std::string& pointer);

/// Formats a double for messages: shortest text that reads back the same.
std::string formatNumber(double v);

}  // namespace traction::jsonio

namespace traction::jsonio {
/// Checks "format" == expected_format and "version" == 1..max_version; returns
/// the version.
int requireFormat(JsonObject& o, const std::string& expected_format, int max_version);
}  // namespace traction::jsonio

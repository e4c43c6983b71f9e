#include "json/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace traction {

static std::string joinMessage(const std::string& file, const std::string& where,
                               const std::string& detail) {
    std::string m = file;
    if (!where.empty()) m += ": " + where;
    return m + ": " + detail;
}

LoadError::LoadError(std::string file, std::string where, std::string detail)
    : std::runtime_error(joinMessage(file, where, detail)),
      file_(std::move(file)),
      where_(std::move(where)),
      detail_(std::move(detail)) {}

}  // namespace traction

namespace traction::jsonio {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw LoadError(path, "", std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

json parse(const std::string& text, const std::string& file_label) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        // nlohmann counts bytes; turn the offset into a 1-based line and column.
        const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        std::size_t line = 1, col = 1;
        for (std::size_t i = 0; i < at; ++i) {
            if (text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        std::string why = e.what();
        // Keep nlohmann's reason, drop its "[json.exception…] parse error at …:" prefix.
        if (auto p = why.find(": "); p != std::string::npos) why = why.substr(p + 2);
        throw LoadError(file_label, std::to_string(line) + ":" + std::to_string(col),
                        "not valid JSON: " + why);
    }
}

const char* typeName(const json& v) {
    switch (v.type()) {
        case json::value_t::null: return "null";
        case json::value_t::object: return "an object";
        case json::value_t::array: return "an array";
        case json::value_t::string: return "a string";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float: return "a number";
        default: return "an unsupported value";
    }
}

std::string formatNumber(double v) {
    char buf[64];
    if (std::floor(v) == v && std::fabs(v) < 1e15) {
        std::snprintf(buf, sizeof buf, "%.0f", v);
        return buf;
    }
    for (int prec = 1; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

static std::string describeRange(const Range& r) {
    const bool has_min = r.min > -1e299, has_max = r.max < 1e299;
    if (has_min && has_max)
        return std::string("within ") + (r.min_exclusive ? "(" : "[") + formatNumber(r.min) +
               ", " + formatNumber(r.max) + (r.max_exclusive ? ")" : "]");
    if (has_min) return std::string(r.min_exclusive ? "> " : ">= ") + formatNumber(r.min);
    if (has_max) return std::string(r.max_exclusive ? "< " : "<= ") + formatNumber(r.max);
    return "finite";
}

double checkedNumber(const json& v, Range r, const std::string& file, const std::string& pointer) {
    if (!v.is_number())
        throw LoadError(file, pointer, std::string("expected a number, got ") + typeName(v));
    const double d = v.get<double>();
    const bool ok = std::isfinite(d) && (r.min_exclusive ? d > r.min : d >= r.min) &&
                    (r.max_exclusive ? d < r.max : d <= r.max);
    if (!ok)
        throw LoadError(file, pointer,
                        "must be " + describeRange(r) + ", got " + formatNumber(d));
    return d;
}

XY checkedXY(const json& v, const std::string& file, const std::string& pointer) {
    if (!v.is_array() || v.size() != 2)
        throw LoadError(file, pointer,
                        std::string("expected a point [x, y], got ") +
                            (v.is_array() ? "an array of " + std::to_string(v.size())
                                          : std::string(typeName(v))));
    return {checkedNumber(v[0], Range::any(), file, pointer + "/0"),
            checkedNumber(v[1], Range::any(), file, pointer + "/1")};
}

JsonObject::JsonObject(const json& v, std::string file, std::string pointer)
    : v_(v), file_(std::move(file)), pointer_(std::move(pointer)) {
    if (!v_.is_object())
        throw LoadError(file_, pointer_.empty() ? "/" : pointer_,
                        std::string("expected an object, got ") + typeName(v_));
}

std::string JsonObject::pointerOf(const std::string& key) const {
    std::string escaped;
    for (char c : key) {
        if (c == '~') escaped += "~0";
        else if (c == '/') escaped += "~1";
        else escaped += c;
    }
    return pointer_ + "/" + escaped;
}

void JsonObject::use(const std::string& key) {
    if (std::find(used_.begin(), used_.end(), key) == used_.end()) used_.push_back(key);
}

bool JsonObject::has(const std::string& key) const { return v_.contains(key); }

void JsonObject::fail(const std::string& key, const std::string& detail) const {
    throw LoadError(file_, pointerOf(key), detail);
}

void JsonObject::failHere(const std::string& detail) const {
    throw LoadError(file_, pointer_.empty() ? "/" : pointer_, detail);
}

const json& JsonObject::raw(const std::string& key) {
    use(key);
    auto it = v_.find(key);
    if (it == v_.end()) fail(key, "required key is missing");
    return *it;
}

void JsonObject::number(const std::string& key, double& out, Range r) {
    use(key);
    auto it = v_.find(key);
    if (it != v_.end()) out = checkedNumber(*it, r, file_, pointerOf(key));
}

void JsonObject::integer(const std::string& key, int& out, int min, int max) {
    use(key);
    auto it = v_.find(key);
    if (it == v_.end()) return;
    if (!it->is_number_integer() && !it->is_number_unsigned())
        fail(key, std::string("expected an integer, got ") +
                      (it->is_number() ? formatNumber(it->get<double>()) : typeName(*it)));
    const long long n = it->get<long long>();
    if (n < min || n > max)
        fail(key, "must be within [" + std::to_string(min) + ", " + std::to_string(max) +
                      "], got " + std::to_string(n));
    out = static_cast<int>(n);
}

void JsonObject::boolean(const std::string& key, bool& out) {
    use(key);
    auto it = v_.find(key);
    if (it == v_.end()) return;
    if (!it->is_boolean()) fail(key, std::string("expected true or false, got ") + typeName(*it));
    out = it->get<bool>();
}

void JsonObject::string(const std::string& key, std::string& out) {
    use(key);
    auto it = v_.find(key);
    if (it == v_.end()) return;
    if (!it->is_string()) fail(key, std::string("expected a string, got ") + typeName(*it));
    out = it->get<std::string>();
}

int JsonObject::choice(const std::string& key, const std::vector<std::string>& choices) {
    if (!has(key)) {
        use(key);
        return -1;
    }
    std::string s;
    string(key, s);
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (choices[i] == s) return static_cast<int>(i);
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
    fail(key, "must be one of " + list + ", got \"" + s + "\"");
}

double JsonObject::requireNumber(const std::string& key, Range r) {
    return checkedNumber(raw(key), r, file_, pointerOf(key));
}

std::string JsonObject::requireString(const std::string& key) {
    const json& v = raw(key);
    if (!v.is_string()) fail(key, std::string("expected a string, got ") + typeName(v));
    return v.get<std::string>();
}

JsonObject JsonObject::object(const std::string& key) {
    return JsonObject(raw(key), file_, pointerOf(key));
}

const json& JsonObject::array(const std::string& key) {
    const json& v = raw(key);
    if (!v.is_array()) fail(key, std::string("expected an array, got ") + typeName(v));
    return v;
}

void JsonObject::finish() const {
    for (auto it = v_.begin(); it != v_.end(); ++it)
        // Keys starting with "_" are comments for people ("_comment", "_source").
        if (it.key().rfind('_', 0) != 0 &&
            std::find(used_.begin(), used_.end(), it.key()) == used_.end())
            fail(it.key(), "unknown key \"" + it.key() + "\"");
}

}  // namespace traction::jsonio

namespace traction::jsonio {
int requireFormat(JsonObject& o, const std::string& expected_format, int max_version) {
    const std::string format = o.requireString("format");
    if (format != expected_format)
        o.fail("format", "expected \"" + expected_format + "\", got \"" + format + "\"");
    const json& v = o.raw("version");
    if (!v.is_number_integer() && !v.is_number_unsigned())
        o.fail("version", std::string("expected an integer, got ") + typeName(v));
    const long long version = v.get<long long>();
    if (version < 1 || version > max_version)
        o.fail("version", "unsupported version " + std::to_string(version) +
                              " (this build reads 1.." + std::to_string(max_version) + ")");
    return static_cast<int>(version);
}
}  // namespace traction::jsonio

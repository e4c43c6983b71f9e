#include "json/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <unordered_map>
#include <utility>

#include "traction/limits.hpp"

namespace traction::jsonio {

namespace {

std::string lineColumn(const std::string& text, std::size_t offset) {
    const std::size_t at = std::min(offset, text.size());
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < at; ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return std::to_string(line) + ":" + std::to_string(col);
}

// The byte offsets of the object keys in `text`, in document order (the
// order a SAX parser reports them). `text` is known to be JSON up to `end`.
// A string followed by ':' is a key; nothing else is.
std::vector<std::size_t> keyOffsets(const std::string& text, std::size_t end) {
    std::vector<std::size_t> keys;
    end = std::min(end, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] != '"') continue;
        const std::size_t start = i;
        for (++i; i < end && text[i] != '"'; ++i)
            if (text[i] == '\\') ++i;
        std::size_t j = i + 1;
        while (j < end && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r')) ++j;
        if (j < end && text[j] == ':') keys.push_back(start);
    }
    return keys;
}

// Builds the DOM as nlohmann's parser would, and also rejects what a strict
// reader must: duplicate keys (nlohmann keeps the last silently) and nesting
// deeper than kMaxJsonDepth. Errors are recorded, not thrown, with the key
// indices or byte offset needed to name their line:column.
class StrictBuilder : public nlohmann::json_sax<json> {
public:
    explicit StrictBuilder(json& root) : root_(root) {}

    bool null() override { return put(nullptr); }
    bool boolean(bool v) override { return put(v); }
    bool number_integer(number_integer_t v) override { return put(v); }
    bool number_unsigned(number_unsigned_t v) override { return put(v); }
    bool number_float(number_float_t v, const string_t&) override { return put(v); }
    bool string(string_t& v) override { return put(std::move(v)); }
    bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
    bool start_object(std::size_t) override { return open(json::value_t::object); }
    bool start_array(std::size_t) override { return open(json::value_t::array); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        const std::size_t index = key_count_++;
        auto& seen = keys_.back();
        if (auto [it, fresh] = seen.emplace(k, index); !fresh) {
            duplicate_ = {it->second, index};
            duplicate_key_ = k;
            return false;
        }
        member_ = &(*stack_.back())[k];
        return true;
    }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
        error_position_ = position;
        error_ = e.what();
        return false;
    }

    std::size_t error_position_ = 0;
    std::string error_;  ///< nlohmann's message, when it found the text wrong
    std::pair<std::size_t, std::size_t> duplicate_{0, 0};
    std::string duplicate_key_;  ///< the repeated key
    bool duplicate_found() const { return duplicate_.second != 0; }
    bool too_deep_ = false;

private:
    json& root_;
    std::vector<json*> stack_;
    std::vector<std::unordered_map<std::string, std::size_t>> keys_;
    json* member_ = nullptr;
    std::size_t key_count_ = 0;

    template <typename V>
    json* place(V&& v) {
        if (stack_.empty()) {
            root_ = json(std::forward<V>(v));
            return &root_;
        }
        json* top = stack_.back();
        if (top->is_array()) {
            top->emplace_back(std::forward<V>(v));
            return &top->back();
        }
        *member_ = json(std::forward<V>(v));
        return member_;
    }
    template <typename V>
    bool put(V&& v) {
        place(std::forward<V>(v));
        return true;
    }
    bool open(json::value_t t) {
        if (stack_.size() >= static_cast<std::size_t>(limits::kMaxJsonDepth)) {
            too_deep_ = true;
            return false;
        }
        stack_.push_back(place(t));
        if (t == json::value_t::object) keys_.emplace_back();
        return true;
    }
    bool close() {
        if (stack_.back()->is_object()) keys_.pop_back();
        stack_.pop_back();
        return true;
    }
};

}  // namespace

std::string readFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
        const int err = ec ? ec.value() : ENOENT;
        throw LoadError(path, "", std::string("cannot open: ") + std::strerror(err));
    }
    if (fs::is_directory(st)) throw LoadError(path, "", "is a folder, not a file");
    if (!fs::is_regular_file(st))
        throw LoadError(path, "", "is not a regular file (a device, a pipe or a socket); give a file");
    const std::uint64_t size = fs::file_size(path, ec);
    const std::string too_big = "files are limited to " +
                                std::to_string(limits::kMaxFileBytes >> 20) + " MiB";
    if (!ec && size > limits::kMaxFileBytes)
        throw LoadError(path, "", "is " + std::to_string(size) + " bytes; " + too_big);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw LoadError(path, "", std::string("cannot open: ") + std::strerror(errno));
    // Read at most one byte past the cap, in case the file grew meanwhile.
    std::string text;
    char buf[1 << 16];
    while (in && text.size() <= limits::kMaxFileBytes) {
        in.read(buf, sizeof buf);
        text.append(buf, static_cast<std::size_t>(in.gcount()));
    }
    if (text.size() > limits::kMaxFileBytes)
        throw LoadError(path, "", "is larger than " + std::to_string(limits::kMaxFileBytes) + " bytes; " + too_big);
    if (in.bad()) throw LoadError(path, "", "cannot read");
    return text;
}

namespace {
// An upper bound on the values a JSON text holds, without parsing it: each
// value but the first of its container follows a comma, and each container
// opens with a bracket, so values <= commas + opening brackets + 1 (strings'
// contents skipped). One pass, nothing allocated.
std::size_t valuesAtMost(const std::string& text) {
    std::size_t n = 1;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == ',' || c == '{' || c == '[') {
            ++n;
        }
    }
    return n;
}
}  // namespace

json parse(const std::string& text, const std::string& file_label) {
    // The budget before the work (issue 24): a document's size in values,
    // counted before a byte of it is built.
    if (const std::size_t n = valuesAtMost(text); n > limits::kMaxJsonValues)
        throw LoadError(file_label, "",
                        "holds up to " + std::to_string(n) + " values (objects, arrays, numbers, strings); a file may hold " +
                            std::to_string(limits::kMaxJsonValues));
    // A NUL byte is never JSON (in a string it is written \u0000), and
    // nlohmann's lexer takes one for the end of the input: what follows it
    // (garbage, a second document) would be ignored silently.
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
        throw LoadError(file_label, lineColumn(text, nul),
                        "a NUL byte (\\0), which JSON never holds: the file is not one JSON value");
    json root;
    StrictBuilder builder(root);
    bool ok = false;
    try {
        ok = json::sax_parse(text, &builder);
    } catch (const json::exception& e) {
        // The SAX parser reports its errors through parse_error; anything it
        // still throws (say, invalid UTF-8 in a later version) gets the file too.
        throw LoadError(file_label, "", std::string("not valid JSON: ") + e.what());
    }
    if (ok) return root;
    if (builder.duplicate_found()) {
        const std::vector<std::size_t> keys = keyOffsets(text, text.size());
        const auto [first, second] = builder.duplicate_;
        const auto where = [&](std::size_t k) {
            return k < keys.size() ? lineColumn(text, keys[k]) : std::string("?");
        };
        throw LoadError(file_label, where(second),
                        "duplicate key " + quote(builder.duplicate_key_) + " (first at " + where(first) +
                            "); each key may appear once in an object");
    }
    if (builder.too_deep_)
        throw LoadError(file_label, "",
                        "arrays and objects nested deeper than " + std::to_string(limits::kMaxJsonDepth) +
                            " levels");
    // nlohmann counts bytes; turn the offset into a 1-based line and column.
    const std::size_t at = builder.error_position_ > 0 ? builder.error_position_ - 1 : 0;
    std::string why = builder.error_;
    // Keep nlohmann's reason, drop its "[json.exception…] parse error at …:" prefix.
    if (why.rfind("[json.exception.parse_error", 0) == 0) {
        if (auto p = why.find(": "); p != std::string::npos) why = why.substr(p + 2);
    } else if (auto p = why.find("] "); p != std::string::npos) {
        why = why.substr(p + 2);  // "[json.exception.out_of_range.406] number overflow …"
    }
    throw LoadError(file_label, lineColumn(text, at), "not valid JSON: " + why);
}

std::string truncated(const std::string& text) {
    // (A NUL printed as \0: a terminal or a log would cut the message there.)
    std::string s;
    if (text.find('\0') == std::string::npos) {
        s = text;
    } else {
        for (char c : text) c == '\0' ? s += "\\0" : s += c;
    }
    if (s.size() <= limits::kMaxQuotedChars) return s;
    // Cut on a UTF-8 character boundary.
    std::size_t cut = limits::kMaxQuotedChars;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return s.substr(0, cut) + "…";
}

std::string quote(const std::string& s) { return "\"" + truncated(s) + "\""; }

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
    // Every number the reader takes is bounded so: a finite double beyond it
    // (1e308) is refused by its size, not for being infinite.
    return "within ±" + formatNumber(r.max);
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
    // A positive magnitude (a range (0, x]) means something: below
    // kMinMagnitude it is a denormal or next to one, and what the model
    // divides by it turns infinite (peak_slip_deg 1e-320 made a car
    // non-finite; a final drive of 1e-320 a top speed of "inf km/h").
    if (r.min == 0.0 && r.min_exclusive && d < kMinMagnitude)
        throw LoadError(file, pointer,
                        "must be at least " + formatNumber(kMinMagnitude) + " (smaller means nothing here), got " +
                            formatNumber(d));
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
    // A pointer naming a huge key is cut like any quoted text.
    return pointer_ + "/" + truncated(escaped);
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

bool isInteger(const json& v) { return v.is_number_integer() || v.is_number_unsigned(); }

std::string integerText(const json& v) {
    // Unsigned first: nlohmann keeps 2^63 .. 2^64-1 as unsigned, and
    // get<long long>() would wrap them.
    if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());
    if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
    return v.is_number() ? formatNumber(v.get<double>()) : typeName(v);
}

bool integerWithin(const json& v, long long min, long long max) {
    if (v.is_number_unsigned()) {
        const std::uint64_t u = v.get<std::uint64_t>();
        return max >= 0 && u <= static_cast<std::uint64_t>(max) && (min <= 0 || u >= static_cast<std::uint64_t>(min));
    }
    const std::int64_t n = v.get<std::int64_t>();
    return n >= min && n <= max;
}

long long checkedInteger(const json& v, long long min, long long max, const std::string& file,
                         const std::string& pointer, const std::string& what) {
    if (!isInteger(v))
        throw LoadError(file, pointer, "expected " + what + ", got " + integerText(v));
    if (!integerWithin(v, min, max))
        throw LoadError(file, pointer, "must be within [" + std::to_string(min) + ", " + std::to_string(max) +
                                           "], got " + integerText(v));
    return v.get<std::int64_t>();
}

void JsonObject::integer(const std::string& key, int& out, int min, int max) {
    use(key);
    auto it = v_.find(key);
    if (it == v_.end()) return;
    out = static_cast<int>(checkedInteger(*it, min, max, file_, pointerOf(key), "an integer"));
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
    fail(key, "must be one of " + list + ", got " + quote(s));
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
            fail(it.key(), "unknown key " + quote(it.key()));
}

}  // namespace traction::jsonio

namespace traction::jsonio {
int requireFormat(JsonObject& o, const std::string& expected_format, int max_version) {
    const std::string format = o.requireString("format");
    if (format != expected_format)
        o.fail("format", "expected \"" + expected_format + "\", got " + quote(format));
    const json& v = o.raw("version");
    if (!isInteger(v)) o.fail("version", std::string("expected an integer, got ") + typeName(v));
    if (!integerWithin(v, 1, max_version))
        o.fail("version", "unsupported version " + integerText(v) +
                              " (this build reads 1.." + std::to_string(max_version) + ")");
    return static_cast<int>(v.get<std::int64_t>());
}
}  // namespace traction::jsonio

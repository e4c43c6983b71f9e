#pragma once
// Little-endian bytes written and read field by field (private to the
// library): the World's state bytes (docs/state-format.md) and the AI
// drivers' (docs/ai.md, "Rollback") use the same writer and reader, so both
// formats spell a double, a count or a string alike. A reader refuses what
// the bytes cannot hold before it allocates for it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace traction::bytes {

/// A little-endian unsigned integer of sizeof(T) bytes at p.
template <class T>
T loadLE(const std::uint8_t* p) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    T v;  // one load (x86-64): the shifts below did not become one
    std::memcpy(&v, p, sizeof(T));
    return v;
#else
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= T(p[i]) << (8 * i);
    return v;
#endif
}
inline std::uint64_t le64(const std::uint8_t* p) { return loadLE<std::uint64_t>(p); }
inline std::uint32_t le32(const std::uint8_t* p) { return loadLE<std::uint32_t>(p); }

/// Little-endian whatever the host (x86-64 is; the shifts make it so elsewhere).
class Writer {
public:
    Writer() = default;
    /// Appends to `start` (its storage reused: no allocation while it has room).
    explicit Writer(std::vector<std::uint8_t> start) : bytes(std::move(start)), used_(bytes.size()) {}
    /// The bytes written, as long as they are (the storage kept).
    std::vector<std::uint8_t> finish() {
        bytes.resize(used_);
        return std::move(bytes);
    }
    /// Filled up to used(); grown by doubling (a vector's insert of a few
    /// bytes at a time cost as much as all the rest of a save).
    std::vector<std::uint8_t> bytes;
    std::size_t used() const { return used_; }
    void put(const void* p, std::size_t n) {
        if (used_ + n > bytes.size()) bytes.resize(std::max(2 * bytes.size(), used_ + n));
        std::memcpy(bytes.data() + used_, p, n);
        used_ += n;
    }
    void u64(std::uint64_t v) {
        std::uint8_t b[8];
        for (int i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
        put(b, 8);
    }
    void u32(std::uint32_t v) {
        std::uint8_t b[4];
        for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
        put(b, 4);
    }
    // The visitor's calls (io() below): each takes its value by reference.
    void f(std::uint64_t& v, const char*) { u64(v); }
    void f(std::uint32_t& v, const char*) { u32(v); }
    void f(int& v, const char*) { u32(static_cast<std::uint32_t>(v)); }
    void f(bool& v, const char*) {
        const std::uint8_t b = v ? 1 : 0;
        put(&b, 1);
    }
    void f(std::uint8_t& v, const char*) { put(&v, 1); }
    void f(double& v, const char*) {
        std::uint64_t b;
        std::memcpy(&b, &v, 8);
        u64(b);
    }
    void f(float& v, const char*) {
        std::uint32_t b;
        std::memcpy(&b, &v, 4);
        u32(b);
    }
    void f(std::string& s, const char*) {
        u64(s.size());
        put(s.data(), s.size());
    }
    /// (A writer never refuses: the shared field lists call this only when reading.)
    [[noreturn]] void refuse(const std::string& what) const { throw std::logic_error("bytes::Writer: " + what); }
    /// A count before a list: written as it is.
    std::size_t count(std::size_t n, std::size_t, const char*) {
        u64(n);
        return n;
    }
    /// The field lists' structure (a car, a tyre, a position), for a
    /// reader that names every field (the World's stateBytesFields); the
    /// writer needs none of it. `index`: an item of a list, or kNoIndex.
    void enter(const char*, std::size_t = 0) {}
    void leave() {}
    static constexpr bool reading = false;

private:
    std::size_t used_ = 0;
};

class Reader {
public:
    /// Errors throw std::invalid_argument beginning "`who`: " (who: a
    /// string literal, the call that reads).
    Reader(const std::uint8_t* p, std::size_t n, const char* who) : p_(p), n_(n), who_(who) {}
    /// Refuses as this reader's errors do.
    [[noreturn]] void refuse(const std::string& what) const {
        throw std::invalid_argument(std::string(who_) + ": " + what);
    }
    std::uint64_t u64(const char* what) {
        need(8, what);
        const std::uint64_t v = le64(p_ + at_);
        at_ += 8;
        return v;
    }
    std::uint32_t u32(const char* what) {
        need(4, what);
        const std::uint32_t v = le32(p_ + at_);
        at_ += 4;
        return v;
    }
    void f(std::uint64_t& v, const char* what) { v = u64(what); }
    void f(std::uint32_t& v, const char* what) { v = u32(what); }
    void f(int& v, const char* what) { v = static_cast<int>(u32(what)); }
    void f(bool& v, const char* what) {
        need(1, what);
        const std::uint8_t b = p_[at_++];
        if (b > 1) refuse(std::string(what) + " is " + std::to_string(b) + ", not 0 or 1 (corrupted)");
        v = b == 1;
    }
    void f(std::uint8_t& v, const char* what) {
        need(1, what);
        v = p_[at_++];
    }
    void f(double& v, const char* what) {
        const std::uint64_t b = u64(what);
        std::memcpy(&v, &b, 8);
    }
    void f(float& v, const char* what) {
        const std::uint32_t b = u32(what);
        std::memcpy(&v, &b, 4);
    }
    void f(std::string& s, const char* what) {
        const std::uint64_t n = u64(what);
        if (n > n_ - at_) refuse(std::string("truncated: ") + what + " of " + std::to_string(n) + " bytes, " +
                                 std::to_string(n_ - at_) + " left");
        s.assign(reinterpret_cast<const char*>(p_ + at_), static_cast<std::size_t>(n));
        at_ += static_cast<std::size_t>(n);
    }
    /// A count before a list whose items take at least `min_item` bytes:
    /// one the rest of the bytes cannot hold is refused before anything is
    /// allocated for it.
    std::size_t count(std::size_t, std::size_t min_item, const char* what) {
        const std::uint64_t n = u64(what);
        if (min_item > 0 && n > (n_ - at_) / min_item)
            refuse(std::string("truncated: ") + std::to_string(n) + " " + what + " do not fit in the " +
                   std::to_string(n_ - at_) + " bytes left");
        return static_cast<std::size_t>(n);
    }
    std::size_t left() const { return n_ - at_; }
    /// As the writer's: the innermost scope's name goes into the messages.
    void enter(const char* name, std::size_t = 0) { scope_ = name; }
    void leave() { scope_ = ""; }
    static constexpr bool reading = true;

private:
    void need(std::size_t k, const char* what) {
        if (n_ - at_ < k) truncated(what);
    }
    // Out of line, so that need() is a compare where it is called.
    [[noreturn]] __attribute__((noinline, cold)) void truncated(const char* what) const {
        refuse(std::string("truncated: ") + (*scope_ ? std::string(scope_) + " " : std::string()) + what + " at byte " +
               std::to_string(at_));
    }
    const std::uint8_t* p_;
    std::size_t n_, at_ = 0;
    const char* who_;
    const char* scope_ = "";
};

}  // namespace traction::bytes

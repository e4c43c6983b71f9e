#pragma once
// Reading a command line: the options' values and their checks, shared by the
// subcommands so every one words its errors the same way. Each throws
// UsageError (exit 2 with usage).
#include <string>

#include "commands.hpp"

namespace traction::cli {

/// Walks the arguments; `value()` takes the one after the current option.
class ArgCursor {
public:
    explicit ArgCursor(const Args& args) : args_(args) {}
    /// The next argument, or false at the end.
    bool next() {
        if (++i_ >= args_.size()) return false;
        current_ = args_[i_];
        return true;
    }
    const std::string& current() const { return current_; }
    /// The value of the current option ("--out DIR": DIR).
    std::string value() {
        if (i_ + 1 >= args_.size()) throw UsageError(current_ + " needs a value");
        return args_[++i_];
    }
    bool isOption() const { return !current_.empty() && current_[0] == '-'; }

private:
    const Args& args_;
    std::size_t i_ = static_cast<std::size_t>(-1);
    std::string current_;
};

/// A whole number in [lo, hi] (a decimal integer, nothing after it).
long long parseInteger(const std::string& flag, const std::string& text, long long lo, long long hi);

/// A number in [lo, hi].
double parseNumber(const std::string& flag, const std::string& text, double lo, double hi);

/// "WxH" with each side in [1, max_side] pixels.
void parseSize(const std::string& flag, const std::string& text, int max_side, int& width, int& height);

}  // namespace traction::cli

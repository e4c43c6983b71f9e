#pragma once
// Reading a command line: the options' values and their checks, shared by the
// subcommands so every one words its errors the same way. Each throws
// UsageError (exit 2 with usage).
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"

namespace traction::cli {

/// Walks the arguments; `value()` takes the one after the current option.
/// Every option may also be given as one argument, "--opt=value": current()
/// is then "--opt" and value() "value", for every command alike, and a
/// "--flag=value" whose flag takes no value is refused ("--quiet takes no
/// value") when the command moves on without taking it.
class ArgCursor {
public:
    explicit ArgCursor(const Args& args) : args_(args) {}
    /// The next argument, or false at the end.
    bool next();
    const std::string& current() const { return current_; }
    /// The value of the current option ("--out DIR" or "--out=DIR": DIR).
    std::string value();
    bool isOption() const { return !current_.empty() && current_[0] == '-'; }

private:
    const Args& args_;
    std::size_t i_ = static_cast<std::size_t>(-1);
    std::string current_;
    std::optional<std::string> inline_value_;  // "--opt=value"'s value, until taken
};

/// How a replay written into `out_dir` names a level or vehicle given on the
/// command line: a bundled one by its name ("city", for "city.json" too when
/// that is the bundled one: bundledNameFor), a file by its path relative to
/// `out_dir` (paths in a replay are relative to the replay).
std::string replayReference(const std::string& name_or_path, const std::string& folder, const std::string& out_dir);

/// The "--name" options a usage text describes, in order, each once (the
/// names "did you mean" chooses from).
std::vector<std::string> usageOptions(const std::string& usage);

/// A whole number in [lo, hi] (a decimal integer, nothing after it).
long long parseInteger(const std::string& flag, const std::string& text, long long lo, long long hi);

/// A number in [lo, hi].
double parseNumber(const std::string& flag, const std::string& text, double lo, double hi);

/// "WxH" with each side in [1, max_side] pixels.
void parseSize(const std::string& flag, const std::string& text, int max_side, int& width, int& height);

}  // namespace traction::cli

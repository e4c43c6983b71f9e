#pragma once
// The one error type every loader throws for bad input: it names the file and
// the place in it (a JSON pointer such as /body/mass_kg, or line:column for
// text that is not JSON), so a tool can print it and exit non-zero.
#include <stdexcept>
#include <string>

namespace traction {

class LoadError : public std::runtime_error {
public:
    /// file: the file as the user named it; where: a JSON pointer ("/a/0/b"),
    /// "line:column", or empty when the whole file is meant; detail: what is wrong.
    LoadError(std::string file, std::string where, std::string detail);

    const std::string& file() const { return file_; }
    const std::string& where() const { return where_; }
    const std::string& detail() const { return detail_; }

private:
    std::string file_, where_, detail_;
};

}  // namespace traction

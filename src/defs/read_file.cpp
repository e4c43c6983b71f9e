#include "traction/read_file.hpp"

#include "json/json_reader.hpp"

namespace traction {

std::string readFileBounded(const std::string& path) { return jsonio::readFile(path); }

}  // namespace traction

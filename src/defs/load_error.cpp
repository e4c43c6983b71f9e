#include "traction/load_error.hpp"

#include <utility>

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

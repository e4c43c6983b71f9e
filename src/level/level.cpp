#include "traction/level.hpp"

namespace traction {

int LevelDef::findSurface(const std::string& surface_name) const {
    for (std::size_t i = 0; i < surfaces.size(); ++i)
        if (surfaces[i].name == surface_name) return static_cast<int>(i);
    return -1;
}

}  // namespace traction

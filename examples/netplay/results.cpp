#include "results.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "traction/replay.hpp"

namespace netplay {

void writeHashes(const std::string& path, std::uint32_t first_frame, const std::vector<std::uint64_t>& hashes) {
    std::ofstream out(path, std::ios::trunc);
    for (std::size_t i = 0; i < hashes.size(); ++i) out << first_frame + i << ' ' << traction::hashToHex(hashes[i]) << '\n';
    if (!out) throw std::runtime_error("cannot write " + path);
}

std::map<std::uint32_t, std::uint64_t> readHashes(const std::string& path) {
    std::ifstream in(path);
    std::map<std::uint32_t, std::uint64_t> out;
    std::uint32_t frame = 0;
    std::string hex;
    while (in >> frame >> hex) out[frame] = std::stoull(hex, nullptr, 16);
    return out;
}

void writeFigures(const std::string& path, const Figures& figures) {
    std::ofstream out(path, std::ios::trunc);
    for (const auto& [k, v] : figures) out << k << ' ' << v << '\n';
    if (!out) throw std::runtime_error("cannot write " + path);
}

Figures readFigures(const std::string& path) {
    std::ifstream in(path);
    Figures out;
    std::string line;
    while (std::getline(in, line)) {
        const auto sp = line.find(' ');
        if (sp != std::string::npos) out[line.substr(0, sp)] = line.substr(sp + 1);
    }
    return out;
}

}  // namespace netplay

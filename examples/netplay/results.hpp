#pragma once
// What each child process leaves for the parent to check: its confirmed
// hashes, one a frame ("frame hash" lines, the hash as traction::hashToHex
// writes it), and its figures ("key value" lines).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace netplay {

using Figures = std::map<std::string, std::string>;

void writeHashes(const std::string& path, std::uint32_t first_frame, const std::vector<std::uint64_t>& hashes);
/// frame → hash.
std::map<std::uint32_t, std::uint64_t> readHashes(const std::string& path);
void writeFigures(const std::string& path, const Figures& figures);
Figures readFigures(const std::string& path);

}  // namespace netplay

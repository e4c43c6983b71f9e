#pragma once
// The built-in bitmap font: 5×7 glyphs drawn for this project (digits,
// upper-case letters, punctuation, ° and μ). Private to src/render/.
#include <array>
#include <cstdint>
#include <string>

namespace traction::render::font {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kAdvance = 6;      ///< glyph width plus one column of space
constexpr int kLineAdvance = 9;  ///< glyph height plus two rows of space

/// Rows top to bottom; bit 4 is the leftmost column.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

/// The glyph of a character code (ASCII, 0xB0 for °, 0x3BC for μ); lower case
/// gives upper case; anything without a glyph gives '?'.
const Glyph& glyph(std::uint32_t code);

/// Character codes of UTF-8 text: ASCII and the few two-byte sequences the
/// font has (°, µ, μ); any other byte gives '?'.
template <typename F>
void forEachCode(const std::string& s, F&& f) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            f(static_cast<std::uint32_t>(c));
            continue;
        }
        const auto next = i + 1 < s.size() ? static_cast<unsigned char>(s[i + 1]) : 0u;
        if (c == 0xC2 && (next == 0xB0 || next == 0xB5)) {
            f(next == 0xB0 ? 0xB0u : 0x3BCu);
            ++i;
        } else if (c == 0xCE && next == 0xBC) {
            f(0x3BCu);
            ++i;
        } else {
            f(static_cast<std::uint32_t>('?'));
        }
    }
}

}  // namespace traction::render::font

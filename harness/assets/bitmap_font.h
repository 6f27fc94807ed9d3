#pragma once
// Private to assets/: a tiny hand-made 5 x 7 bitmap font for the debug cube's
// face labels. Only the characters the labels need: + - X Y Z.
namespace sheen::builtin {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;

// Whether the glyph of `c` has ink at (column, row), row 0 at the top.
// Unknown characters and out-of-range cells have none.
bool glyph_ink(char c, int column, int row);

}  // namespace sheen::builtin

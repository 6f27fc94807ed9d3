#include "assets/bitmap_font.h"

namespace sheen::builtin {
namespace {

struct Glyph {
  char c;
  const char* rows[kGlyphHeight];  // '#' = ink
};

constexpr Glyph kGlyphs[] = {
    {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
    {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
    {'X', {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"}},
    {'Y', {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."}},
    {'Z', {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"}},
};

}  // namespace

bool glyph_ink(char c, int column, int row) {
  if (column < 0 || column >= kGlyphWidth || row < 0 || row >= kGlyphHeight) return false;
  for (const Glyph& g : kGlyphs) {
    if (g.c == c) return g.rows[row][column] == '#';
  }
  return false;
}

}  // namespace sheen::builtin

#pragma once
// The common PNG, decoded fast: 8-bit grey, grey + alpha, RGB or RGBA, not
// interlaced, with no palette or tRNS chunk (what sheen, OpenImageIO and
// most tools write). Its zlib stream is inflated in one call by libdeflate,
// which measured 2 to 2.5 times faster than stb_image's and zlib's inflate
// (docs/benchmarks.md, "PNG decoding"); the rows are unfiltered as PNG 1.2
// section 6 says. Everything else, and any file this path finds anything
// odd in (a bad filter byte, a short or long stream, a checksum), is left
// to stb_image, whose pixels and errors are then the answer: for the files
// this path decodes, its pixels are stb_image's (tests/unit/test_png_decode.cpp).
#include <cstddef>
#include <optional>

#include "image/image_buf.h"

namespace sheen::image_detail {

// The file's pixels with its own channel count, if it is the common PNG
// above and decodes cleanly; nullopt otherwise (then stb_image decides). The
// header's size must have been checked against util/input_limits.h.
std::optional<Image8> decode_common_png(const unsigned char* data, std::size_t size);

}  // namespace sheen::image_detail

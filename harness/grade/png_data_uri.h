#pragma once
// Pictures embedded in a self-contained HTML page: PNG bytes as a base64
// data URI (RFC 2397, RFC 4648 section 4), no file beside the page.
#include <string>
#include <string_view>

#include "image/image_buf.h"

namespace sheen {

std::string base64_encode(std::string_view bytes);
// PNG encoded in memory (stb_image_write, the same encoder as write_png).
std::string png_bytes(const Image8& image);
// "data:image/png;base64,..." for PNG file bytes.
std::string png_data_uri(std::string_view png);

}  // namespace sheen

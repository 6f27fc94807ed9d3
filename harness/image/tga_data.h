#pragma once
// Whether a TGA file holds all the pixel data its header promises. stb_image
// decodes a TGA whose data ends early as if the missing bytes were zeros
// (its byte reader returns 0 at the end of the file), so a truncated texture
// would load, and a 24-byte file whose header says 8192 x 4096 would be
// decoded pixel by pixel. Found by tests/fuzz/fuzz_image.
#include <cstddef>
#include <optional>
#include <string>

namespace sheen::image_detail {

// For a file stb_image would decode as TGA (colour-map type 0 or 1, image type
// 1, 2, 3, 9, 10 or 11: what stbi__tga_test requires, and what no other
// format stb reads starts with), what is missing, e.g. "truncated: the
// header's 4 x 4 pixels need 64 bytes of pixel data, the file has 12";
// nullopt if the data is complete or the file is not such a TGA. Walks the
// run-length packets without decoding them: linear in the file's size.
std::optional<std::string> tga_data_missing(const unsigned char* data, std::size_t size);

// Whether the bytes can be a TGA file: an 18-byte header whose colour-map
// type (0 or 1) and image type (1, 2, 3, 9, 10, 11) are the specification's.
// TGA has no signature; this is what tells it from the other formats
// stb_image would sniff (docs/images.md, "Formats").
bool could_be_tga(const unsigned char* data, std::size_t size);

}  // namespace sheen::image_detail

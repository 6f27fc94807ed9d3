#pragma once
// Whether the length fields inside a PNG or an OpenEXR file fit in the file.
// Both decoders allocate what a length field says before they read the bytes
// it promises: stb_image grows its buffer to an IDAT chunk's length (PNG 1.2,
// section 3.2: a chunk is length, type, data, CRC), and OpenEXR's
// Header::readFrom allocates an attribute of unknown type at its size field
// (OpenEXR file layout, "Header": name, type, size, value). So a 69-byte PNG
// or a 322-byte EXR could make either allocate gigabytes. Checked on the
// file's bytes first; found by tests/fuzz/fuzz_image.
#include <cstddef>
#include <optional>
#include <string>

namespace sheen::image_detail {

// For a file with PNG's signature: the first chunk whose length runs past the
// end of the file, e.g. "truncated: chunk IDAT at byte 33 says 1390000000
// bytes, 20 are left"; nullopt if every chunk up to IEND fits or the file is
// not a PNG.
std::optional<std::string> png_chunk_overrun(const unsigned char* data, std::size_t size);

// For a file with JPEG's SOI marker: the first Huffman table (a DHT segment,
// ITU T.81 B.2.4.2) that declares more than 256 codes or more values than its
// segment holds, e.g. "bad Huffman table at byte 4: 257 codes", or whose 17
// bytes of class and counts do not fit; nullopt if
// every table before the scan fits, or the file is not a JPEG. stb_image
// writes one byte per declared code into a 257-byte table without checking
// (found by tests/fuzz/fuzz_image).
std::optional<std::string> jpeg_huffman_overrun(const unsigned char* data, std::size_t size);

// For a file with OpenEXR's magic number: the first header attribute whose
// size field is negative or runs past the end of the file (every header of a
// multi-part file); nullopt if all fit, or the file is not OpenEXR.
std::optional<std::string> exr_attribute_overrun(const unsigned char* data, std::size_t size);

}  // namespace sheen::image_detail

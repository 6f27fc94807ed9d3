// libFuzzer harness: the image readers (image/image_io.h). The input is one
// file; its first bytes pick the reader sheen would use on it:
//   EXR magic (76 2f 31 01)  -> read_image on a .exr (OpenEXR, as `sheen diff`)
//   PNG signature            -> read_image on a .png (stb, as `sheen diff`)
//   anything else            -> read_image8(file, 4) on a .tga (stb, as the
//                               textures are read; stb sniffs the content, so
//                               this reaches every stb decoder)
// A finding: a crash, a sanitizer report, an allocation over -malloc_limit_mb
// (a size taken from a header unchecked), an image that does not match its
// own size, or any exception but sheen::Error (exit 70 in sheen).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "image/image_io.h"
#include "finding.h"
#include "scratch_dir.h"
#include "util/error.h"

namespace {

bool starts_with(const std::uint8_t* data, std::size_t size, const char* magic, std::size_t length) {
  return size >= length && std::memcmp(data, magic, length) == 0;
}

template <class T>
void require_consistent(const sheen::ImageBuf<T>& image, int channels) {
  const bool consistent = image.width > 0 && image.height > 0 && image.channels == channels &&
                          image.pixels.size() == image.index(0, image.height);
  if (!consistent) {
    sheen::fuzz::finding("an image of " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                         " x " + std::to_string(image.channels) + " with " + std::to_string(image.pixels.size()) +
                         " values");
  }
}

void read_as_sheen_does(const std::uint8_t* data, std::size_t size) {
  if (starts_with(data, size, "\x76\x2f\x31\x01", 4)) {
    const sheen::ImageF image = sheen::read_image(sheen::fuzz::write_scratch_file("input.exr", data, size));
    require_consistent(image, image.channels >= 1 && image.channels <= 4 ? image.channels : -1);
  } else if (starts_with(data, size, "\x89PNG\r\n\x1a\n", 8)) {
    const sheen::ImageF image = sheen::read_image(sheen::fuzz::write_scratch_file("input.png", data, size));
    require_consistent(image, image.channels >= 1 && image.channels <= 4 ? image.channels : -1);
  } else {
    const sheen::Image8 image = sheen::read_image8(sheen::fuzz::write_scratch_file("input.tga", data, size), 4);
    require_consistent(image, 4);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    read_as_sheen_does(data, size);
  } catch (const sheen::Error&) {
    // A refused file: the documented outcome (exit 3, or 4 from `sheen diff`).
  } catch (const std::exception& e) {
    sheen::fuzz::finding(std::string("the image reader threw ") + e.what() + " (exit 70 in sheen)");
  }
  return 0;
}

#include "assets/builtin_cube_cache.h"

#include <algorithm>

#include "assets/procedural.h"
#include "util/output_dir.h"
#include "image/image_io.h"
#include "util/binary_identity.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

Image8 stacked(const CubeFaces& faces) {
  Image8 out(faces[0].width, faces[0].height * 6, 4);
  auto at = out.pixels.begin();
  for (const Image8& face : faces) at = std::copy(face.pixels.begin(), face.pixels.end(), at);
  return out;
}

// The six faces of a stacked image; false if it is not one.
bool unstack(const Image8& image, CubeFaces& faces) {
  const int side = image.width;
  if (side <= 0 || image.channels != 4 || image.height != side * 6) return false;
  const auto face_size = static_cast<std::ptrdiff_t>(side) * side * 4;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    faces[i] = Image8(side, side, 4);
    const auto from = image.pixels.begin() + static_cast<std::ptrdiff_t>(i) * face_size;
    std::copy(from, from + face_size, faces[i].pixels.begin());
  }
  return true;
}

}  // namespace

CubeFaces builtin_cube_map_cached(const std::string& name, const fs::path& dir) {
  const fs::path file = dir / (name + "-" + running_binary_identity() + ".png");
  CubeFaces faces;
  try {
    if (fs::exists(file) && unstack(read_image8(file, 4), faces)) return faces;
  } catch (const Error&) {
    // unreadable or truncated: made again below
  }
  faces = make_builtin_cube_map(name);
  try {
    make_output_dir(dir);
    write_png(file, stacked(faces));
  } catch (const Error&) {
    // Not kept (a full disk, a file-size limit): only made again next time.
    // Nothing a grade says depends on it, so it is no grader failure.
  }
  return faces;
}

}  // namespace sheen

#pragma once
// Built-in cube maps kept on disk between processes. Each texel of one is
// Perlin noise (assets/perlin_sky.h): about 0.1 s of CPU for a 256 x 256 x 6
// map, which every grading child that shows an environment would otherwise
// spend again. One PNG per map and sheen binary (util/binary_identity.h),
// the six faces stacked top to bottom (exact: the faces are RGBA8), renamed
// into place, so concurrent readers are safe; a file that does not decode to
// six square faces is made again.
#include <filesystem>
#include <string>

#include "assets/texture_data.h"

namespace sheen {

// make_builtin_cube_map(name), read from or written to DIR/NAME-IDENTITY.png
// (a file that cannot be written is skipped: the faces are returned).
CubeFaces builtin_cube_map_cached(const std::string& name, const std::filesystem::path& dir);

}  // namespace sheen

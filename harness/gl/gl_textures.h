#pragma once
// Uploads the CPU-built mip chains level by level (no glGenerateMipmap), so
// that the GL texture holds exactly the texels the CPU reference samples.
// Filters and wraps as the course set them (original-harness.md, "Textures").
#include <epoxy/gl.h>

#include "assets/texture_data.h"

namespace sheen {

// LINEAR_MIPMAP_LINEAR / LINEAR, REPEAT on S and T. 1 channel uploads as
// LUMINANCE8 (the height field), 3 as RGB8, 4 as RGBA8.
GLuint upload_texture_2d(const MipChain& mips);

// LINEAR_MIPMAP_LINEAR / LINEAR, CLAMP_TO_EDGE; faces +x, -x, +y, -y, +z, -z.
GLuint upload_cube_map(const CubeMips& faces);

}  // namespace sheen

#include "gl/gl_textures.h"

#include "util/error.h"

namespace sheen {
namespace {

struct PixelFormat {
  GLint internal_format;
  GLenum format;
};

PixelFormat pixel_format(int channels) {
  switch (channels) {
    case 1: return {GL_LUMINANCE8, GL_LUMINANCE};
    case 3: return {GL_RGB8, GL_RGB};
    case 4: return {GL_RGBA8, GL_RGBA};
    default: throw Error(ExitCode::input, "texture with unsupported channel count " + std::to_string(channels));
  }
}

void upload_levels(GLenum target, const MipChain& mips) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows are tightly packed, any width
  for (std::size_t level = 0; level < mips.levels.size(); ++level) {
    const Image8& image = mips.levels[level];
    const PixelFormat f = pixel_format(image.channels);
    glTexImage2D(target, static_cast<GLint>(level), f.internal_format, image.width, image.height, 0, f.format,
                 GL_UNSIGNED_BYTE, image.pixels.data());
  }
}

void set_sampling(GLenum target, GLint wrap, std::size_t level_count) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap);
  glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(level_count) - 1);
}

}  // namespace

GLuint upload_texture_2d(const MipChain& mips) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  upload_levels(GL_TEXTURE_2D, mips);
  set_sampling(GL_TEXTURE_2D, GL_REPEAT, mips.levels.size());
  return texture;
}

GLuint upload_cube_map(const CubeMips& faces) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
  for (int face = 0; face < 6; ++face)
    upload_levels(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), faces[static_cast<std::size_t>(face)]);
  set_sampling(GL_TEXTURE_CUBE_MAP, GL_CLAMP_TO_EDGE, faces[0].levels.size());
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  return texture;
}

}  // namespace sheen

// The CPU reference's texture sampler (harness/cpu/texture_sampler.h).
#include <gtest/gtest.h>

#include <cmath>

#include <epoxy/gl.h>

#include <algorithm>
#include <vector>

#include "assets/cube_map_faces.h"
#include "assets/mip_chain.h"
#include "cpu/texture_sampler.h"
#include "gl/egl_context.h"
#include "gl/gl_program.h"
#include "gl/gl_textures.h"

namespace sheen::cpu {
namespace {

// 4 x 2 RGBA texels with distinct values: texel (i, j) = (10 i + 1, 50 j + 3, 7, 255).
Image8 small_image() {
  Image8 image(4, 2, 4);
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 4; ++i) {
      image.at(i, j, 0) = static_cast<std::uint8_t>(10 * i + 1);
      image.at(i, j, 1) = static_cast<std::uint8_t>(50 * j + 3);
      image.at(i, j, 2) = 7;
      image.at(i, j, 3) = 255;
    }
  }
  return image;
}

glm::dvec2 centre(int i, int j, const Image8& image) {
  return {(i + 0.5) / image.width, (j + 0.5) / image.height};
}

TEST(CpuSampling, BilinearAtTexelCentresReturnsTexels) {
  const Image8 image = small_image();
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(sample_bilinear(image, Wrap::repeat, centre(i, j, image)), fetch_texel(image, i, j));
    }
  }
  EXPECT_DOUBLE_EQ(fetch_texel(image, 2, 1).r, 21.0 / 255.0);
  EXPECT_DOUBLE_EQ(fetch_texel(image, 2, 1).g, 53.0 / 255.0);
}

TEST(CpuSampling, BilinearHalfwayIsTheAverage) {
  const Image8 image = small_image();
  const glm::dvec4 mid = sample_bilinear(image, Wrap::repeat, {2.0 / 4.0, 0.5 / 2.0});  // between i = 1, 2
  const glm::dvec4 avg = 0.5 * (fetch_texel(image, 1, 0) + fetch_texel(image, 2, 0));
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(mid[c], avg[c], 1e-15);
  const glm::dvec4 quad = sample_bilinear(image, Wrap::repeat, {1.0 / 4.0, 1.0 / 2.0});  // four texels
  const glm::dvec4 avg4 = 0.25 * (fetch_texel(image, 0, 0) + fetch_texel(image, 1, 0) + fetch_texel(image, 0, 1) +
                                  fetch_texel(image, 1, 1));
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(quad[c], avg4[c], 1e-15);
}

TEST(CpuSampling, RepeatWrapsAndClampToEdgeClamps) {
  const Image8 image = small_image();
  // s = 0: u - 1/2 = -1/2, halfway between texel -1 and texel 0.
  const glm::dvec4 repeat = sample_bilinear(image, Wrap::repeat, {0.0, 0.25});
  const glm::dvec4 expected = 0.5 * (fetch_texel(image, 3, 0) + fetch_texel(image, 0, 0));
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(repeat[c], expected[c], 1e-15);
  EXPECT_EQ(sample_bilinear(image, Wrap::clamp_to_edge, {0.0, 0.25}), fetch_texel(image, 0, 0));
  EXPECT_EQ(sample_bilinear(image, Wrap::clamp_to_edge, {7.0, -3.0}), fetch_texel(image, 3, 0));
  // REPEAT: a whole number of periods away reads the same texel.
  EXPECT_EQ(sample_bilinear(image, Wrap::repeat, centre(1, 1, image) + glm::dvec2(-6.0, 2.0)),
            fetch_texel(image, 1, 1));
}

TEST(CpuSampling, RgbTexturesReadAlphaOne) {
  Image8 rgb(1, 1, 3, 200);
  EXPECT_EQ(fetch_texel(rgb, 0, 0), glm::dvec4(200.0 / 255.0, 200.0 / 255.0, 200.0 / 255.0, 1.0));
}

// 8 x 8 down to 1 x 1, level n filled with grey 10 + 60 n.
MipChain levels_by_grey() {
  MipChain mips;
  for (int n = 0, size = 8; size >= 1; ++n, size /= 2) {
    mips.levels.emplace_back(size, size, 4, static_cast<std::uint8_t>(10 + 60 * n));
  }
  return mips;
}

double grey(int level) { return (10.0 + 60.0 * level) / 255.0; }

TEST(CpuSampling, LevelOfDetailSelectsAndBlendsLevels) {
  const MipChain mips = levels_by_grey();
  const glm::dvec2 st{0.3, 0.6};
  auto sample_rho = [&](glm::dvec2 dx) { return sample_2d(mips, Wrap::repeat, st, dx / 8.0, {0.0, 0.0}).r; };
  EXPECT_DOUBLE_EQ(sample_rho({1.0, 0.0}), grey(0));  // rho 1: lambda 0, magnification
  EXPECT_DOUBLE_EQ(sample_rho({0.5, 0.0}), grey(0));
  EXPECT_DOUBLE_EQ(sample_rho({2.0, 0.0}), grey(1));
  EXPECT_DOUBLE_EQ(sample_rho({0.0, 4.0}), grey(2));
  EXPECT_NEAR(sample_rho({2.0, 2.0}), 0.5 * (grey(1) + grey(2)), 1e-12);  // rho 2.83, lambda 1.5
  EXPECT_DOUBLE_EQ(sample_rho({100.0, 0.0}), grey(3));                    // beyond the last level
  // rho is the larger of the two derivative lengths (8.14.1).
  EXPECT_DOUBLE_EQ(sample_2d(mips, Wrap::repeat, st, {1.0 / 8.0, 0.0}, {0.0, 4.0 / 8.0}).r, grey(2));
  EXPECT_DOUBLE_EQ(lod_lambda({8.0, 8.0}, {0.25, 0.25}, {0.0, 0.0}), 1.5);
}

// Six 2 x 2 faces; face f texel (i, j) = (40 f + 10, 100 i + 20, 100 j + 30, 255).
CubeMips distinct_cube() {
  CubeMips cube;
  for (int f = 0; f < 6; ++f) {
    Image8 face(2, 2, 4);
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        face.at(i, j, 0) = static_cast<std::uint8_t>(40 * f + 10);
        face.at(i, j, 1) = static_cast<std::uint8_t>(100 * i + 20);
        face.at(i, j, 2) = static_cast<std::uint8_t>(100 * j + 30);
        face.at(i, j, 3) = 255;
      }
    }
    cube[f].levels.push_back(face);
    cube[f].levels.emplace_back(1, 1, 4, std::uint8_t{0});
  }
  return cube;
}

glm::dvec4 sample_direction(const CubeMips& cube, const glm::dvec3& d) {
  return sample_cube(cube, d, {d, d, d, d});  // no derivatives: level 0
}

TEST(CpuSampling, CubeFacesAndTheirOrientation) {
  const CubeMips cube = distinct_cube();
  // Table 8.19: direction -> face, and the texel (i, j) at s, t = 1/4 or 3/4.
  struct Case {
    glm::dvec3 direction;
    int face, i, j;
  };
  const Case cases[] = {
      {{1, 0.5, 0.5}, 0, 0, 0},    // +x: sc = -rz, tc = -ry
      {{-1, 0.5, 0.5}, 1, 1, 0},   // -x: sc = +rz, tc = -ry
      {{0.5, 1, 0.5}, 2, 1, 1},    // +y: sc = +rx, tc = +rz
      {{0.5, -1, 0.5}, 3, 1, 0},   // -y: sc = +rx, tc = -rz
      {{0.5, 0.5, 1}, 4, 1, 0},    // +z: sc = +rx, tc = -ry
      {{0.5, 0.5, -1}, 5, 0, 0},   // -z: sc = -rx, tc = -ry
  };
  for (const Case& c : cases) {
    EXPECT_EQ(select_cube_face(c.direction).face, c.face);
    EXPECT_EQ(sample_direction(cube, c.direction), fetch_texel(cube[c.face].levels[0], c.i, c.j))
        << "face " << c.face;
  }
  // The six axes hit the face centres: the average of the face's four texels.
  const glm::dvec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    EXPECT_NEAR(sample_direction(cube, 3.0 * axes[f]).r, (40.0 * f + 10.0) / 255.0, 1e-15);
    EXPECT_NEAR(sample_direction(cube, axes[f]).g, 70.0 / 255.0, 1e-15);
  }
}

TEST(CpuSampling, CubeFaceDerivativeIsTheQuotientRule) {
  const glm::dvec3 r{0.4, -0.7, 1.3}, dr{0.01, 0.02, -0.015};
  for (int face : {4, 2, 1}) {
    const FaceAxes a = face_axes(face, r), b = face_axes(face, r + 1e-6 * dr);
    const glm::dvec2 s0{(a.sc / a.ma + 1) / 2, (a.tc / a.ma + 1) / 2};
    const glm::dvec2 s1{(b.sc / b.ma + 1) / 2, (b.tc / b.ma + 1) / 2};
    const glm::dvec2 numeric = (s1 - s0) / 1e-6;
    const glm::dvec2 d = face_coord_derivative(face, r, dr);
    EXPECT_NEAR(d.x, numeric.x, 1e-7);
    EXPECT_NEAR(d.y, numeric.y, 1e-7);
  }
  // The selected face's ma is positive, and s, t agree with select_cube_face.
  const CubeFaceCoord c = select_cube_face(r);
  const FaceAxes a = face_axes(c.face, r);
  EXPECT_GT(a.ma, 0.0);
  EXPECT_NEAR((a.sc / a.ma + 1) / 2, c.s, 1e-15);
  EXPECT_NEAR((a.tc / a.ma + 1) / 2, c.t, 1e-15);
}

// --- The sampler against llvmpipe's, on quads textured at several scales.

constexpr int kQuad = 64;  // framebuffer and texture size

// Smooth colour waves plus a few sharp stripes: mip levels differ visibly.
Image8 test_pattern() {
  Image8 image(kQuad, kQuad, 4);
  for (int j = 0; j < kQuad; ++j) {
    for (int i = 0; i < kQuad; ++i) {
      image.at(i, j, 0) = static_cast<std::uint8_t>(128 + 100 * std::sin(i * 0.7));
      image.at(i, j, 1) = static_cast<std::uint8_t>(128 + 100 * std::cos(j * 0.45 + i * 0.1));
      image.at(i, j, 2) = static_cast<std::uint8_t>(((i / 3 + j / 5) % 2) * 200 + 20);
      image.at(i, j, 3) = 255;
    }
  }
  return image;
}

const char* kQuadVert = R"(
attribute vec2 position;
uniform vec2 scale;
varying vec2 st;
void main()
{
  st = (position * 0.5 + 0.5) * scale;
  gl_Position = vec4(position, 0.0, 1.0);
}
)";
const char* kQuadFrag = R"(
uniform sampler2D image;
varying vec2 st;
void main()
{
  gl_FragColor = texture2D(image, st);
}
)";

// Draws the full-viewport quad with st = window position / kQuad * scale and
// reads it back (row 0 = window y 0).
std::vector<std::uint8_t> draw_quad(const GlProgram& program, const glm::vec2& scale) {
  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glUseProgram(program.id());
  glUniform2f(program.location("scale"), scale.x, scale.y);
  glUniform1i(program.location("image"), 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, corners);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glDisableVertexAttribArray(0);
  std::vector<std::uint8_t> pixels(kQuad * kQuad * 4);
  glReadPixels(0, 0, kQuad, kQuad, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

struct Agreement {
  int max_diff = 0;      // in 1/255
  double mean_diff = 0;  // in 1/255
  int max_from_level0 = 0;  // how far the CPU result is from unfiltered level 0
};

Agreement compare_quad(const MipChain& mips, const std::vector<std::uint8_t>& gpu, const glm::dvec2& scale) {
  Agreement a;
  const glm::dvec2 dx{scale.x / kQuad, 0.0}, dy{0.0, scale.y / kQuad};
  for (int y = 0; y < kQuad; ++y) {
    for (int x = 0; x < kQuad; ++x) {
      const glm::dvec2 st = glm::dvec2((x + 0.5) / kQuad, (y + 0.5) / kQuad) * scale;
      const glm::dvec4 cpu = sample_2d(mips, Wrap::repeat, st, dx, dy);
      const glm::dvec4 level0 = sample_bilinear(mips.levels[0], Wrap::repeat, st);
      for (int c = 0; c < 4; ++c) {
        const int k = static_cast<int>(std::lround(cpu[c] * 255.0));
        const int d = std::abs(k - gpu[(y * kQuad + x) * 4 + c]);
        a.max_diff = std::max(a.max_diff, d);
        a.mean_diff += d / (kQuad * kQuad * 4.0);
        a.max_from_level0 = std::max(a.max_from_level0, static_cast<int>(std::lround(std::abs(cpu[c] - level0[c]) * 255.0)));
      }
    }
  }
  return a;
}

// 64 x 64 RGBA, a smooth ramp: texel (i, j) = (2 i + j, 3 j, 255 - 2 i, 255).
Image8 smooth_image() {
  Image8 image(64, 64, 4);
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 64; ++i) {
      image.at(i, j, 0) = static_cast<std::uint8_t>(2 * i + j);
      image.at(i, j, 1) = static_cast<std::uint8_t>(3 * j);
      image.at(i, j, 2) = static_cast<std::uint8_t>(255 - 2 * i);
      image.at(i, j, 3) = 255;
    }
  }
  return image;
}

TEST(CpuSamplingModels, FilterUnorm8ReturnsBytesWithinOneStepOfExact) {
  const MipChain mips = build_mip_chain(smooth_image());
  int differing = 0;
  for (int n = 0; n < 200; ++n) {
    const glm::dvec2 st{0.1 + 0.0037 * n, 0.2 + 0.0029 * n};
    const glm::dvec2 dx{0.013 * (n % 7) / 64.0, 0.0}, dy{0.0, 0.011 * (n % 5) / 64.0 * 9.0};
    const glm::dvec4 exact = sample_2d(mips, Wrap::repeat, st, dx, dy);
    const glm::dvec4 v1 = sample_2d(mips, Wrap::repeat, st, dx, dy, TextureModel::filter_unorm8);
    for (int c = 0; c < 4; ++c) {
      const double k = v1[c] * 255.0;
      EXPECT_NEAR(k, std::round(k), 1e-9) << n << " ch " << c;  // a k/255 value
      EXPECT_LT(std::abs(v1[c] - exact[c]), 1.0 / 255.0) << n << " ch " << c;
      differing += v1[c] != exact[c] ? 1 : 0;
    }
  }
  EXPECT_GT(differing, 100);  // the model does change results
}

TEST(CpuSamplingModels, LodBoundsBracketTheExactLod) {
  // An anisotropic footprint in texels: (ux, vx) = (3, 1), (uy, vy) = (0.5, 2).
  const glm::dvec2 size{64.0, 32.0};
  const glm::dvec2 dx{3.0 / 64.0, 1.0 / 32.0}, dy{0.5 / 64.0, 2.0 / 32.0};
  const double exact = lod_lambda(size, dx, dy);
  const double lower = lod_lambda(size, dx, dy, TextureModel::lod_lower_bound);
  const double upper = lod_lambda(size, dx, dy, TextureModel::lod_upper_bound);
  EXPECT_DOUBLE_EQ(exact, 0.5 * std::log2(10.0));  // rho = sqrt(3^2 + 1^2)
  EXPECT_DOUBLE_EQ(lower, std::log2(3.0));         // max{m_u, m_v} = max{3, 2}
  EXPECT_DOUBLE_EQ(upper, std::log2(5.0));         // m_u + m_v = 3 + 2, not |ux| + |vx| = 4
  EXPECT_LT(lower, exact);
  EXPECT_LT(exact, upper);
  EXPECT_EQ(lod_lambda(size, dx, dy, TextureModel::filter_unorm8), exact);
  // A footprint along u alone: all three agree (m_v = 0).
  const glm::dvec2 ax{2.0 / 64.0, 0.0}, ay{1.0 / 64.0, 0.0};
  EXPECT_DOUBLE_EQ(lod_lambda(size, ax, ay), 1.0);
  EXPECT_DOUBLE_EQ(lod_lambda(size, ax, ay, TextureModel::lod_lower_bound), 1.0);
  EXPECT_DOUBLE_EQ(lod_lambda(size, ax, ay, TextureModel::lod_upper_bound), 1.0);
}

TEST(CpuSamplingModels, CubeLodBoundsApplyToFaceCoordinates) {
  CubeMips cube;
  for (MipChain& face : cube) face = levels_by_grey();
  const glm::dvec3 d{0.1, 0.2, 1.0};  // face +z
  const glm::dvec3 ddx{0.5, 0.5, 0.0}, ddy{0.0, 0.0, 0.0};
  const std::array<glm::dvec3, 4> quad{d, d + ddx, d + ddy, d + ddx + ddy};
  const double e = sample_cube(cube, d, quad).r, lo = sample_cube(cube, d, quad, TextureModel::lod_lower_bound).r,
               hi = sample_cube(cube, d, quad, TextureModel::lod_upper_bound).r;
  EXPECT_LT(lo, e);  // grey rises with the level: a lower LOD reads darker
  EXPECT_LT(e, hi);
}

TEST(CpuSamplingVsLlvmpipe, TexturedQuadsAtSeveralMinificationsAgree) {
  EglContext context(GpuSelection{});
  context.make_current();
  GLuint fbo = 0, colour = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kQuad, kQuad);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, kQuad, kQuad);
  glDisable(GL_DITHER);
  const MipChain mips = build_mip_chain(test_pattern());
  glActiveTexture(GL_TEXTURE0);
  const GLuint texture = upload_texture_2d(mips);
  glBindTexture(GL_TEXTURE_2D, texture);
  {
    const GlProgram program({{"quad.vert", kQuadVert}, {"quad.frag", kQuadFrag}}, "position");
    // Magnification-free 1x, 2.5x, 6x and an anisotropic 1.5 x 5 footprint.
    for (const glm::dvec2& scale : {glm::dvec2(1.0, 1.0), glm::dvec2(2.5, 2.5), glm::dvec2(6.0, 6.0),
                                   glm::dvec2(1.5, 5.0)}) {
      const Agreement a = compare_quad(mips, draw_quad(program, glm::vec2(scale)), scale);
      // llvmpipe filters in 8-bit fixed point and approximates log2 for the
      // level of detail (docs/reference.md): measured 0, 5, 3 and 4 steps.
      EXPECT_LE(a.max_diff, scale.x == 1.0 && scale.y == 1.0 ? 0 : 6) << "scale " << scale.x << " x " << scale.y;
      EXPECT_LT(a.mean_diff, 1.0) << "scale " << scale.x << " x " << scale.y;
      if (scale.y > 2.0) {
        EXPECT_GT(a.max_from_level0, 40) << "the mip levels must matter at this scale";
      }
    }
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDeleteTextures(1, &texture);
  glDeleteRenderbuffers(1, &colour);
  glDeleteFramebuffers(1, &fbo);
}

}  // namespace
}  // namespace sheen::cpu

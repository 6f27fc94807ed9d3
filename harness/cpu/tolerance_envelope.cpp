#include "cpu/tolerance_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cpu/twins/twin_registry.h"

namespace sheen {
namespace {

constexpr TextureModel kVariants[] = {TextureModel::filter_unorm8, TextureModel::lod_lower_bound,
                                      TextureModel::lod_upper_bound};

int colour_channels(const ImageF& image) { return std::min(image.channels, 3); }

// max over variants and colour channels of |V_v(p) - V_0(p)|, before dilation.
ImageF variant_spread(const ImageF& exact, const std::vector<ImageF>& variants) {
  ImageF spread(exact.width, exact.height, 1, 0.0f);
  const int channels = colour_channels(exact);
  for (const ImageF& v : variants) {
    if (v.width != exact.width || v.height != exact.height || v.channels != exact.channels)
      throw std::invalid_argument("tolerance envelope: variant renders differ in size");
    for (int y = 0; y < exact.height; ++y) {
      for (int x = 0; x < exact.width; ++x) {
        float& s = spread.at(x, y);
        for (int c = 0; c < channels; ++c) s = std::max(s, std::abs(v.at(x, y, c) - exact.at(x, y, c)));
      }
    }
  }
  return spread;
}

// 3x3 maximum filter, clipped at the border.
ImageF dilate3x3(const ImageF& in) {
  ImageF out(in.width, in.height, 1, 0.0f);
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      float m = 0.0f;
      for (int qy = std::max(0, y - 1); qy <= std::min(in.height - 1, y + 1); ++qy) {
        for (int qx = std::max(0, x - 1); qx <= std::min(in.width - 1, x + 1); ++qx) m = std::max(m, in.at(qx, qy));
      }
      out.at(x, y) = m;
    }
  }
  return out;
}

// Whether any draw samples a texture: the backdrop's cube map, or the
// torus's fragment twin (an unknown shader counts: render_cpu reports it).
// The marker samples none. Without textures the models cannot differ.
bool samples_textures(const Scene& scene) {
  const cpu::FragmentTwin* twin = cpu::find_fragment_twin(scene.fragment_shader);
  return scene.backdrop || twin == nullptr || twin->samplers != 0;
}

}  // namespace

ImageF envelope_of(const ImageF& exact, const std::vector<ImageF>& variants) {
  return dilate3x3(variant_spread(exact, variants));
}

ImageF render_tolerance_envelope(const Scene& scene, AssetLibrary& assets, const ImageF& exact,
                                 const CpuRenderOptions& options) {
  // The variants would equal `exact`: a zero envelope, without three renders.
  if (!samples_textures(scene)) return ImageF(exact.width, exact.height, 1, 0.0f);
  std::vector<ImageF> variants;
  for (const TextureModel model : kVariants) {
    CpuRenderOptions o = options;
    o.texture_model = model;
    variants.push_back(render_cpu(scene, assets, o));
  }
  return envelope_of(exact, variants);
}

ImageF render_tolerance_envelope(const Scene& scene, AssetLibrary& assets, const CpuRenderOptions& options) {
  CpuRenderOptions o = options;
  o.texture_model = TextureModel::exact;
  return render_tolerance_envelope(scene, assets, render_cpu(scene, assets, o), o);
}

}  // namespace sheen

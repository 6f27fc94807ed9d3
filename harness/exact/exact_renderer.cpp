#include "exact/exact_renderer.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cpu/quad_textures.h"
#include "exact/exact_scene.h"
#include "exact/exact_shading.h"
#include "util/error.h"

namespace sheen {
namespace {

constexpr int kMaxSize = 16384;  // as the CPU reference

void check(const Scene& scene, const ExactRenderOptions& options) {
  const std::string where = scene.file.empty() ? std::string("SCENE") : scene.file.string();
  if (scene.width < 1 || scene.height < 1 || scene.width > kMaxSize || scene.height > kMaxSize) {
    throw Error(ExitCode::input, where + ": width and height must be 1.." + std::to_string(kMaxSize) +
                                     " for the exact renderer");
  }
  if (options.samples_per_axis < 1 || options.samples_per_axis > kMaxExactSamplesPerAxis) {
    throw Error(ExitCode::usage, "--samples " + std::to_string(options.samples_per_axis) + ": must be 1.." +
                                     std::to_string(kMaxExactSamplesPerAxis));
  }
  if (!(options.derivative_step > 0.0 && options.derivative_step <= 1.0)) {
    throw Error(ExitCode::usage, "derivative_step: must be in (0, 1] pixels");
  }
}

int thread_count(const ExactRenderOptions& options, int rows) {
  const int wanted = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(wanted, 1, rows);
}

// Image row `row` (0 = top, window y = height - 1 - row): each pixel the mean
// of N x N samples at the centres of an N x N grid of sub-pixels, summed in a
// fixed order, so the result does not depend on which thread renders the row.
void render_row(const exact::ExactScene& scene, const ExactRenderOptions& options, int row, ImageF& image,
                cpu::QuadTextures& textures) {
  const int n = options.samples_per_axis;
  const int window_y = image.height - 1 - row;
  for (int x = 0; x < image.width; ++x) {
    glm::dvec4 sum(0.0);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        sum += exact::shade_sample(scene, x + (i + 0.5) / n, window_y + (j + 0.5) / n, options.derivative_step,
                                   textures);
      }
    }
    const glm::dvec4 mean = sum / static_cast<double>(n * n);
    for (int c = 0; c < 4; ++c) image.at(x, row, c) = static_cast<float>(mean[c]);
  }
}

}  // namespace

ImageF render_exact(const Scene& scene, AssetLibrary& assets, const ExactRenderOptions& options) {
  check(scene, options);
  const exact::ExactScene exact_scene(scene, assets, options.variant);
  ImageF image(scene.width, scene.height, 4);
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    // TextureModel::exact, as the goldens, through the plain sampler: the
    // fast path's lanes (quad_sampler.h) are not used, so a bug there shows
    // as raster-vs-exact disagreement.
    cpu::QuadTextures textures(TextureModel::exact, cpu::QuadTextures::Sampler::plain);
    try {
      for (int row = next++; row < image.height; row = next++) render_row(exact_scene, options, row, image, textures);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = image.height;  // the others stop at their next row
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < thread_count(options, image.height); ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return image;
}

}  // namespace sheen

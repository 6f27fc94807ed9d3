#include "golden/golden_store.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "image/image_io.h"
#include "util/output_dir.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

constexpr double kCeilSlack = 1e-4;

std::optional<std::string> read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

ImageF stored_form(const ImageF& render, OutputFormat format) {
  const ImageF rgb = keep_channels(render, std::min(render.channels, 3));
  return format == OutputFormat::png ? to_float(to_image8(rgb)) : rgb;
}

ImageF stored_envelope(const ImageF& envelope) {
  ImageF out(envelope.width, envelope.height, 1);
  for (int y = 0; y < envelope.height; ++y) {
    for (int x = 0; x < envelope.width; ++x) {
      const double k = std::ceil(static_cast<double>(envelope.at(x, y)) * 255.0 - kCeilSlack);
      out.at(x, y) = static_cast<float>(std::clamp(k, 0.0, 255.0) / 255.0);
    }
  }
  return to_float(to_image8(out));  // exactly what the PNG reads back as
}

StoredGolden read_golden(const GoldenPaths& paths) {
  StoredGolden golden;
  if (fs::exists(paths.image)) golden.image = read_image(paths.image);
  golden.sidecar_text = read_text(paths.sidecar);
  if (fs::exists(paths.envelope)) golden.envelope = keep_channels(read_image(paths.envelope), 1);
  return golden;
}

void write_golden(const GoldenPaths& paths, const ImageF& stored, const std::string& sidecar_text,
                  const ImageF* envelope) {
  make_output_dir(paths.image.parent_path());
  write_file_atomic(paths.sidecar, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << sidecar_text;
    out.close();
    if (!out) throw Error(ExitCode::output, paths.sidecar.string() + ": cannot write");
    if (envelope != nullptr) write_image(paths.envelope, *envelope);
    write_image(paths.image, stored);
  });
}

bool same_pixels(const ImageF& a, const ImageF& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels && a.pixels == b.pixels;
}

}  // namespace sheen

#include "stress/nonfinite.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace sheen {

std::optional<NonFinite> find_nonfinite(const ImageF& image, int channels) {
  const int used = channels <= 0 ? image.channels : std::min(channels, image.channels);
  std::optional<NonFinite> first;
  std::int64_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < used; ++c) {
        const float v = image.at(x, y, c);
        if (std::isfinite(v)) continue;
        ++count;
        if (!first) first = NonFinite{x, y, c, v, 0};
      }
  if (first) first->count = count;
  return first;
}

std::string describe_nonfinite(const std::string& renderer, const NonFinite& bad) {
  const char* what = std::isnan(bad.value) ? "NaN" : (bad.value > 0 ? "+inf" : "-inf");
  return fmt::format("{}: {} at ({},{}) ch {} ({} non-finite values)", renderer, what, bad.x, bad.y, bad.channel,
                     bad.count);
}

}  // namespace sheen

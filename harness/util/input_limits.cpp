#include "util/input_limits.h"

#include <fmt/format.h>

namespace sheen {

std::string image_size_problem(std::int64_t width, std::int64_t height) {
  const std::string size = fmt::format("{} x {} pixels", width, height);
  if (width < 1 || height < 1) return size + ": empty";
  if (width > kMaxImageSide) return fmt::format("{}: wider than the limit of {}", size, kMaxImageSide);
  if (height > kMaxImageSide) return fmt::format("{}: taller than the limit of {}", size, kMaxImageSide);
  if (width * height > kMaxImagePixels)
    return fmt::format("{}: more than the limit of {} pixels", size, kMaxImagePixels);
  return "";
}

}  // namespace sheen

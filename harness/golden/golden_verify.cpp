#include "golden/golden_verify.h"

#include <fmt/format.h>

#include "compare/compare.h"
#include "golden/golden_change.h"
#include "golden/golden_hash.h"
#include "util/error.h"

namespace sheen {
namespace {

using Problems = std::vector<std::string>;

void verify_pixels(const GoldenPaths& paths, const ImageF& stored, const ImageF& fresh, Problems& problems) {
  if (stored.width != fresh.width || stored.height != fresh.height || stored.channels != fresh.channels) {
    problems.push_back(fmt::format("{}: stored {}x{}x{}, a fresh render is {}x{}x{}", paths.image.string(),
                                   stored.width, stored.height, stored.channels, fresh.width, fresh.height,
                                   fresh.channels));
  } else if (!same_pixels(stored, fresh)) {
    const CompareResult r = compare_images(stored, fresh, exact_tolerances(), fresh.channels);
    problems.push_back(fmt::format("{}: {} pixels differ from a fresh render (max {:.4f} at ({},{}) ch {})",
                                   paths.image.string(), r.pixels_over_threshold, r.max_error, r.max_x, r.max_y,
                                   r.max_channel));
  }
}

nlohmann::json parse_sidecar(const GoldenPaths& paths, const std::optional<std::string>& text, Problems& problems) {
  if (!text) {
    problems.push_back(fmt::format("{}: no sidecar", paths.sidecar.string()));
    return nullptr;
  }
  nlohmann::json sidecar = nlohmann::json::parse(*text, nullptr, false);
  if (!sidecar.is_object()) {
    problems.push_back(fmt::format("{}: not a JSON object", paths.sidecar.string()));
    return nullptr;
  }
  return sidecar;
}

void verify_fields(const GoldenPaths& paths, const nlohmann::json& stored, const nlohmann::json& fresh,
                   Problems& problems) {
  for (const auto& [key, expected] : fresh.items()) {
    if (key == "sheen_version") continue;
    const nlohmann::json found = stored.contains(key) ? stored[key] : nlohmann::json();
    if (found != expected)
      problems.push_back(fmt::format("{}: {} is {}, expected {}", paths.sidecar.string(), key, found.dump(),
                                     expected.dump()));
  }
}

// The pair belongs together: the stored image is the one its sidecar hashed.
void verify_pair(const GoldenPaths& paths, const ImageF& stored, const nlohmann::json& sidecar, Problems& problems) {
  const std::string actual = hash_hex(content_hash(stored));
  const auto it = sidecar.find("image_hash");
  const std::string recorded = it != sidecar.end() && it->is_string() ? it->get<std::string>() : "(none)";
  if (recorded != actual)
    problems.push_back(fmt::format("{}: image_hash {} does not match the stored image's {}", paths.sidecar.string(),
                                   recorded, actual));
}

}  // namespace

std::vector<std::string> verify_golden(const GoldenPaths& paths, const ImageF& fresh,
                                       const nlohmann::json& fresh_sidecar) {
  Problems problems;
  StoredGolden stored;
  try {
    stored = read_golden(paths);
  } catch (const Error& e) {
    return {fmt::format("image unreadable: {}", e.what())};
  }
  if (!stored.image) problems.push_back(fmt::format("{}: no golden image", paths.image.string()));
  else verify_pixels(paths, *stored.image, fresh, problems);
  const nlohmann::json sidecar = parse_sidecar(paths, stored.sidecar_text, problems);
  if (sidecar.is_null()) return problems;
  verify_fields(paths, sidecar, fresh_sidecar, problems);
  if (stored.image) verify_pair(paths, *stored.image, sidecar, problems);
  return problems;
}

}  // namespace sheen

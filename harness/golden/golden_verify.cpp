#include "golden/golden_verify.h"

#include <fmt/format.h>

#include "compare/compare.h"
#include "golden/golden_change.h"
#include "golden/golden_hash.h"
#include "util/error.h"

namespace sheen {
namespace {

using Problems = std::vector<std::string>;

void verify_pixels(const std::filesystem::path& file, const ImageF& stored, const ImageF& fresh,
                   Problems& problems) {
  if (stored.width != fresh.width || stored.height != fresh.height || stored.channels != fresh.channels) {
    problems.push_back(fmt::format("{}: stored {}x{}x{}, a fresh render is {}x{}x{}", file.string(), stored.width,
                                   stored.height, stored.channels, fresh.width, fresh.height, fresh.channels));
  } else if (!same_pixels(stored, fresh)) {
    const CompareResult r = compare_images(stored, fresh, exact_tolerances(), fresh.channels);
    problems.push_back(fmt::format("{}: {} pixels differ from a fresh render (max {:.4f} at ({},{}) ch {})",
                                   file.string(), r.pixels_over_threshold, r.max_error, r.max_x, r.max_y,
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

// The set belongs together: the stored image (or envelope) is the one its
// sidecar hashed under `key`.
void verify_pair(const GoldenPaths& paths, const char* key, const ImageF& stored, const nlohmann::json& sidecar,
                 Problems& problems) {
  const std::string actual = hash_hex(content_hash(stored));
  const auto it = sidecar.find(key);
  const std::string recorded = it != sidecar.end() && it->is_string() ? it->get<std::string>() : "(none)";
  if (recorded != actual)
    problems.push_back(fmt::format("{}: {} {} does not match the stored file's {}", paths.sidecar.string(), key,
                                   recorded, actual));
}

void verify_envelope(const GoldenPaths& paths, const StoredGolden& stored, const ImageF& fresh, Problems& problems) {
  if (!stored.envelope) problems.push_back(fmt::format("{}: no tolerance envelope", paths.envelope.string()));
  else verify_pixels(paths.envelope, *stored.envelope, fresh, problems);
}

}  // namespace

std::vector<std::string> verify_golden(const GoldenPaths& paths, const ImageF& fresh,
                                       const nlohmann::json& fresh_sidecar, const ImageF* fresh_envelope) {
  Problems problems;
  StoredGolden stored;
  try {
    stored = read_golden(paths);
  } catch (const Error& e) {
    return {fmt::format("image unreadable: {}", e.what())};
  }
  if (!stored.image) problems.push_back(fmt::format("{}: no golden image", paths.image.string()));
  else verify_pixels(paths.image, *stored.image, fresh, problems);
  if (fresh_envelope != nullptr) verify_envelope(paths, stored, *fresh_envelope, problems);
  const nlohmann::json sidecar = parse_sidecar(paths, stored.sidecar_text, problems);
  if (sidecar.is_null()) return problems;
  verify_fields(paths, sidecar, fresh_sidecar, problems);
  if (stored.image) verify_pair(paths, "image_hash", *stored.image, sidecar, problems);
  if (fresh_envelope != nullptr && stored.envelope)
    verify_pair(paths, "envelope_hash", *stored.envelope, sidecar, problems);
  return problems;
}

}  // namespace sheen

#pragma once
// `sheen golden --verify`: the stored golden must be what a fresh render
// would write, pixel for pixel, and its sidecar's recorded facts must match.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/golden_store.h"

namespace sheen {

// Every mismatch, one line each; empty when the golden verifies. The sidecar
// is compared field by field except sheen_version (a release bump alone does
// not invalidate a golden whose pixels and inputs are the same).
// With `fresh_envelope` (stored_envelope form) the envelope file must match
// it pixel for pixel too, and the sidecar's envelope_hash must be its hash.
std::vector<std::string> verify_golden(const GoldenPaths& paths, const ImageF& fresh,
                                       const nlohmann::json& fresh_sidecar, const ImageF* fresh_envelope = nullptr);

}  // namespace sheen

#pragma once
// CompareResult as JSON, for `sheen diff --json` and reports. nlohmann-json
// finds to_json by argument-dependent lookup: `nlohmann::json j = result;`.
// JSON has no infinity: an infinite psnr (identical images) is null.
#include <nlohmann/json.hpp>

#include "compare/compare.h"

namespace sheen {

void to_json(nlohmann::json& j, const CompareResult& result);
// Not to_json: Tolerances belongs to scene/, which may want its own.
nlohmann::json tolerances_json(const Tolerances& tol);

}  // namespace sheen

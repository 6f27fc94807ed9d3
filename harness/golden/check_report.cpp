#include "golden/check_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "compare/compare_json.h"
#include "image/image_io.h"
#include "util/output_dir.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_text.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

constexpr const char* kArtefacts[] = {"gpu.png", "gpu.exr", "golden.png", "golden.exr",
                                      "mask.png", "diff.png", "envelope.png", "result.json"};

}  // namespace

nlohmann::json driver_json(const DriverInfo& d) {
  return {{"egl_platform", d.egl_platform}, {"egl_vendor", d.egl_vendor}, {"vendor", d.vendor},
          {"renderer", d.renderer},         {"version", d.version},       {"glsl_version", d.glsl_version}};
}

std::string driver_line(const DriverInfo& d) {
  return fmt::format("driver: {} | {} | {}", d.vendor, d.renderer, d.version);
}

nlohmann::json scene_check_json(const SceneCheck& c) {
  return {{"scene", c.scene_file},
          {"relative", c.relative},
          {"verdict", verdict_name(c.verdict)},
          {"status", c.status},
          {"metrics", c.metrics ? nlohmann::json(*c.metrics) : nlohmann::json()},
          {"tolerances", tolerances_json(c.tolerances)},
          {"envelope", c.envelope},
          {"ms", c.ms}};
}

std::string check_table_header() {
  return fmt::format("{:<44} {:<7} {:>9} {:>9} {:>9} {:>8}", "scene", "verdict", "max_err", "rmse", "failing",
                     "ms");
}

std::string check_table_row(const SceneCheck& c) {
  if (!c.metrics)
    return fmt::format("{:<44} {:<7} {:>9} {:>9} {:>9} {:>8.1f}", c.relative, verdict_name(c.verdict), "-", "-",
                       "-", c.ms);
  const CompareResult& m = *c.metrics;
  return fmt::format("{:<44} {:<7} {:>9.4f} {:>9.5f} {:>9} {:>8.1f}", c.relative, verdict_name(c.verdict),
                     m.max_error, m.rmse, m.pixels_failing, c.ms);
}

std::string check_detail(const SceneCheck& c) { return c.metrics ? c.metrics->summary() : c.status; }

void write_json_file(const fs::path& file, const nlohmann::json& doc) {
  if (!file.parent_path().empty()) make_output_dir(file.parent_path());
  write_text_file(file, json_text(doc, 2) + "\n");
}

void write_check_images(const fs::path& dir, OutputFormat format, const ImageF& gpu, const ImageF* golden,
                        const Tolerances& tol, const ImageF* envelope) {
  make_output_dir(dir);
  const std::string ext = format == OutputFormat::exr ? ".exr" : ".png";
  write_image(dir / ("gpu" + ext), keep_channels(gpu, std::min(gpu.channels, 3)));
  if (!golden) return;
  write_image(dir / ("golden" + ext), *golden);
  write_image(dir / "mask.png", error_mask_image(*golden, gpu, tol, 3, 0, envelope));
  write_image(dir / "diff.png", difference_image(*golden, gpu));
  if (envelope != nullptr) write_image(dir / "envelope.png", *envelope);
}

void clear_check_artefacts(const fs::path& dir) {
  std::error_code ignored;
  for (const char* name : kArtefacts) fs::remove(dir / name, ignored);
  fs::remove(dir, ignored);  // only if now empty
}

}  // namespace sheen

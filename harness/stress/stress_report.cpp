#include "stress/stress_report.h"

#include <fmt/format.h>

#include "compare/compare_json.h"
#include "golden/check_report.h"
#include "util/output_dir.h"
#include "image/image_io.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

constexpr const char* kArtefacts[] = {"gpu.exr",
                                      "raster.exr",
                                      "exact.exr",
                                      "envelope.exr",
                                      "mask_gpu_raster.png",
                                      "diff_gpu_raster.png",
                                      "mask_raster_exact.png",
                                      "diff_raster_exact.png",
                                      "result.json"};

const StressCheck* find_check(const SceneStress& s, const std::string& name) {
  for (const auto& c : s.checks)
    if (c.name == name) return &c;
  return nullptr;
}

std::string cell(const StressCheck* c) {
  if (c == nullptr) return "-";
  if (!c->metrics) return verdict_name(c->verdict);
  return fmt::format("{} {:.4f}", verdict_name(c->verdict), c->max);
}

// "gpu~raster" -> "gpu_raster" for file names.
std::string file_tag(const std::string& check) {
  std::string tag = check;
  for (char& ch : tag)
    if (ch == '~') ch = '_';
  return tag;
}

void write_comparison_images(const fs::path& dir, const StressCheck& c, const ImageF* reference,
                             const ImageF* result, const ImageF* envelope) {
  if (!c.metrics || c.verdict == Verdict::pass || reference == nullptr || result == nullptr) return;
  write_image(dir / ("mask_" + file_tag(c.name) + ".png"), error_mask_image(*reference, *result, c.tolerances, 3, 0, envelope));
  write_image(dir / ("diff_" + file_tag(c.name) + ".png"), difference_image(*reference, *result));
}

void write_if(const fs::path& file, const std::optional<ImageF>& image) {
  if (image) write_image(file, *image);
}

const ImageF* ptr(const std::optional<ImageF>& image) { return image ? &*image : nullptr; }

nlohmann::json predicted_json(const PredictedError& p) {
  return {{"sagitta", p.sagitta},           {"cell", p.cell},
          {"frame_turn", p.frame_turn},     {"eye_distance", p.eye_distance},
          {"light_distance", p.light_distance}, {"pixels_per_unit", p.pixels_per_unit},
          {"direction_error", p.direction_error}, {"position_px", p.position_px},
          {"deviation_px", p.deviation_px}, {"colour", p.colour}};
}

}  // namespace

std::string stress_table_header() {
  return fmt::format("{:<34} {:<11} {:<16} {:<16} {:<7} {:>9}", "scene", "finite", "gpu~raster", "raster~exact",
                     "verdict", "ms");
}

std::string stress_table_row(const SceneStress& s) {
  const char* verdict = s.passed() ? "PASS" : "FAIL";
  return fmt::format("{:<34} {:<11} {:<16} {:<16} {:<7} {:>9.1f}", s.name, cell(find_check(s, "finite")),
                     cell(find_check(s, "gpu~raster")), cell(find_check(s, "raster~exact")), verdict, s.ms);
}

std::string stress_failure_lines(const SceneStress& s) {
  if (!s.status.empty()) return fmt::format("  {}: {}\n", s.name, s.status);
  std::string lines;
  for (const auto& c : s.checks)
    if (c.verdict != Verdict::pass) lines += fmt::format("  {}: {}: {}\n", s.name, c.name, c.detail);
  return lines;
}

nlohmann::json stress_json(const SceneStress& s) {
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : s.checks)
    checks.push_back({{"name", c.name},
                      {"verdict", verdict_name(c.verdict)},
                      {"detail", c.detail},
                      {"metrics", c.metrics ? nlohmann::json(*c.metrics) : nlohmann::json()},
                      {"tolerances", tolerances_json(c.tolerances)}});
  return {{"scene", s.scene_file}, {"name", s.name},   {"passed", s.passed()},
          {"status", s.status},    {"checks", checks}, {"predicted", predicted_json(s.predicted)},
          {"ms", s.ms}};
}

void clear_stress_artefacts(const fs::path& dir) {
  std::error_code ignored;
  for (const char* name : kArtefacts) fs::remove(dir / name, ignored);
  fs::remove(dir, ignored);  // only if now empty
}

void write_stress_artefacts(const fs::path& dir, const SceneStress& s) {
  make_output_dir(dir);
  const StressImages& im = s.images;
  write_if(dir / "gpu.exr", im.gpu);
  write_if(dir / "raster.exr", im.raster);
  write_if(dir / "exact.exr", im.exact);
  write_if(dir / "envelope.exr", im.envelope);
  for (const auto& c : s.checks) {
    if (c.name == "gpu~raster") write_comparison_images(dir, c, ptr(im.raster), ptr(im.gpu), ptr(im.envelope));
    if (c.name == "raster~exact") write_comparison_images(dir, c, ptr(im.exact), ptr(im.raster), ptr(im.envelope));
  }
  write_json_file(dir / "result.json", stress_json(s));
}

}  // namespace sheen

// sheen diff A B : compare a result B against a reference A with the
// two-tier tolerance model (docs/tolerances.md). Exit codes are idiff's:
// 0 pass, 1 warn, 2 fail, 3 size mismatch, 4 file error.
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "compare/compare.h"
#include "compare/compare_json.h"
#include "compare/parallel_rows.h"
#include "image/image_io.h"
#include "scene/scene_file.h"
#include "util/json_text.h"

namespace sheen::cli {
namespace {

constexpr int kFileErrorExit = 4;

struct DiffOptions {
  std::string reference, result, scene, mask, diff, envelope;
  double threshold = 0.0, threshold8 = 0.0, allow_percent = 0.0, hard_cap = 0.0;
  double warn_threshold = 0.0, warn_percent = 0.0, edge_threshold = 0.0, bias_threshold = 0.0;
  int deviation = 0, bias_tile = 0;
  int threads = 0;
  bool json = false;
  // Set only when given: they override the scene file's (or default) values.
  CLI::Option *threshold_opt = nullptr, *threshold8_opt = nullptr, *allow_opt = nullptr,
              *cap_opt = nullptr, *warn_opt = nullptr, *warn_percent_opt = nullptr,
              *deviation_opt = nullptr, *edge_opt = nullptr, *bias_opt = nullptr, *bias_tile_opt = nullptr;
};

int verdict_exit_code(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass: return 0;
    case Verdict::warn: return 1;
    case Verdict::fail: return 2;
  }
  return 2;
}

template <class T>
void override_if_given(const CLI::Option* option, T value, T& target) {
  if (option->count() > 0) target = value;
}

// Defaults, then the scene file's "tolerance" section, then the options.
Tolerances resolve_tolerances(const DiffOptions& o) {
  Tolerances tol = o.scene.empty() ? Tolerances{} : load_scene(o.scene).tolerances;
  override_if_given(o.threshold_opt, o.threshold, tol.threshold);
  override_if_given(o.threshold8_opt, o.threshold8 / 255.0, tol.threshold);
  override_if_given(o.deviation_opt, o.deviation, tol.position_deviation_px);
  override_if_given(o.allow_opt, o.allow_percent, tol.allowed_failing_percent);
  override_if_given(o.cap_opt, o.hard_cap, tol.hard_cap);
  override_if_given(o.warn_opt, o.warn_threshold, tol.warn_threshold);
  override_if_given(o.warn_percent_opt, o.warn_percent, tol.warn_failing_percent);
  override_if_given(o.edge_opt, o.edge_threshold, tol.edge_threshold);
  override_if_given(o.bias_opt, o.bias_threshold, tol.bias_threshold);
  override_if_given(o.bias_tile_opt, o.bias_tile, tol.bias_tile_px);
  return tol;
}

// RGB(A) images compare 3 channels, grey(+alpha) images 1: alpha is not
// visible in the course harness. Mixed kinds compare 3, a size mismatch.
int colour_channels(const ImageF& a, const ImageF& b) {
  auto colour = [](const ImageF& image) { return image.channels >= 3 ? 3 : 1; };
  return colour(a) == colour(b) ? colour(a) : 3;
}

void print_result(const DiffOptions& o, const Tolerances& tol, const CompareResult& result) {
  if (!o.json) {
    std::cout << result.summary() << '\n';
    return;
  }
  nlohmann::json j = result;
  j["reference"] = o.reference;
  j["result"] = o.result;
  j["tolerance"] = tolerances_json(tol);
  j["envelope"] = o.envelope;  // "" without --envelope
  j["exit_code"] = verdict_exit_code(result.verdict);
  std::cout << json_text(j) << '\n';
}

// Names the file behind an error that compare_images cannot name: a NaN or
// infinity in the reference, or an invalid tolerance from --scene.
CompareResult compare_naming_files(const DiffOptions& o, const ImageF& reference, const ImageF& result,
                                   const Tolerances& tol, int channels, const ImageF* envelope) {
  try {
    return compare_images(reference, result, tol, channels, o.threads, envelope);
  } catch (const SizeMismatch&) {
    throw;
  } catch (const Error& e) {
    const bool bad_envelope = std::string(e.what()).rfind("envelope", 0) == 0;
    std::string file = bad_envelope ? o.envelope : e.code() == ExitCode::input ? o.reference : o.scene;
    if (file.empty()) file = "options";
    throw Error(e.code(), file + ": " + e.what());
  }
}

// --envelope: a one-channel PNG (8-bit k means k/255) or EXR; a PNG or EXR
// with more channels is a size mismatch (compare_images says so).
ImageF read_envelope(const DiffOptions& o) { return o.envelope.empty() ? ImageF() : read_image(o.envelope); }

// Decoding the two images is most of diff's time (docs/benchmarks.md), so
// with two threads or more the result is read on a second thread meanwhile.
// The reference's error, if any, is the one reported, as when read in turn.
std::pair<ImageF, ImageF> read_reference_and_result(const DiffOptions& o) {
  if (resolve_thread_count(o.threads, 2) < 2) {
    ImageF reference = read_image(o.reference);
    return {std::move(reference), read_image(o.result)};
  }
  std::future<ImageF> result = std::async(std::launch::async, [&o] { return read_image(o.result); });
  ImageF reference = read_image(o.reference);  // on a throw, result's destructor waits for its thread
  return {std::move(reference), result.get()};
}

int run_diff(const DiffOptions& o) {
  const Tolerances tol = resolve_tolerances(o);
  const auto [reference, result] = read_reference_and_result(o);
  const ImageF envelope = read_envelope(o);
  const int channels = colour_channels(reference, result);
  const CompareResult compared = compare_naming_files(o, reference, result, tol, channels, &envelope);
  if (!o.mask.empty())
    write_image(o.mask, error_mask_image(reference, result, tol, channels, o.threads, &envelope));
  if (!o.diff.empty()) write_image(o.diff, difference_image(reference, result, 10.0, channels));
  print_result(o, tol, compared);
  return verdict_exit_code(compared.verdict);
}

// Every sheen::Error here is about an input or output file (the images, the
// scene, a non-finite reference, --mask/--diff): idiff's "file error", 4.
int run_diff_reporting_errors(const DiffOptions& o) {
  try {
    return run_diff(o);
  } catch (const SizeMismatch& e) {
    std::fprintf(stderr, "sheen diff: %s vs %s: %s\n", o.reference.c_str(), o.result.c_str(), e.what());
    return SizeMismatch::kDiffExitCode;
  } catch (const Error& e) {
    std::fprintf(stderr, "sheen diff: %s\n", e.what());
    return kFileErrorExit;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the system refuses (ENAMETOOLONG, ELOOP) while --mask or
    // --diff is written: a file error too; e.what() names the path.
    std::fprintf(stderr, "sheen diff: %s\n", e.what());
    return kFileErrorExit;
  } catch (const std::bad_alloc&) {
    // idiff's codes have no "out of memory": the images could not be loaded.
    std::fprintf(stderr, "sheen diff: %s vs %s: out of memory\n", o.reference.c_str(), o.result.c_str());
    return kFileErrorExit;
  }
}

void add_tolerance_options(CLI::App& cmd, DiffOptions& o) {
  o.threshold_opt = cmd.add_option("--threshold", o.threshold, "Tier-1 per-channel threshold, colour units [0,1]")
                        ->check(CLI::NonNegativeNumber);
  o.threshold8_opt = cmd.add_option("--threshold8", o.threshold8, "Tier-1 threshold in 8-bit steps (N means N/255)")
                         ->check(CLI::Range(0.0, 255.0))
                         ->excludes(o.threshold_opt);
  o.deviation_opt = cmd.add_option("--deviation", o.deviation, "Tier-2 position search radius in pixels")
                        ->check(CLI::Range(0, Tolerances::kMaxPositionDeviationPx));
  o.allow_opt = cmd.add_option("--allow-percent", o.allow_percent, "Percent of pixels allowed to fail")
                    ->check(CLI::Range(0.0, 100.0));
  o.cap_opt = cmd.add_option("--hard-cap", o.hard_cap, "No failing pixel's residual may exceed this")
                  ->check(CLI::NonNegativeNumber);
  o.warn_opt = cmd.add_option("--warn-threshold", o.warn_threshold, "Threshold of the WARN tier")
                   ->check(CLI::NonNegativeNumber);
  o.warn_percent_opt = cmd.add_option("--warn-percent", o.warn_percent, "Percent allowed to fail the WARN tier")
                           ->check(CLI::Range(0.0, 100.0));
  o.edge_opt = cmd.add_option("--edge-threshold", o.edge_threshold,
                              "Tier 2 rescues only pixels whose window varies this much (0: every pixel)")
                   ->check(CLI::NonNegativeNumber);
  o.bias_opt = cmd.add_option("--bias-threshold", o.bias_threshold, "Largest |mean signed error| of a tile's smooth pixels")
                   ->check(CLI::NonNegativeNumber);
  o.bias_tile_opt = cmd.add_option("--bias-tile", o.bias_tile, "Side of the bias tier's tiles in pixels")
                        ->check(CLI::Range(1, Tolerances::kMaxBiasTilePx));
}

}  // namespace

void add_diff_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DiffOptions>();
  CLI::App* cmd = app.add_subcommand(
      "diff", "Compare result B against reference A (exit 0 pass, 1 warn, 2 fail, 3 size mismatch, 4 file error)");
  cmd->add_option("A", o->reference, "Reference image (.png or .exr)")->required();
  cmd->add_option("B", o->result, "Result image (.png or .exr)")->required();
  add_tolerance_options(*cmd, *o);
  cmd->add_option("--scene", o->scene, "Take the tolerances from this scene file's \"tolerance\" section");
  cmd->add_option("--envelope", o->envelope,
                  "Per-pixel tolerance envelope E (one channel, .png k = k/255 or .exr): thresholds become "
                  "threshold + E(p)");
  cmd->add_option("--mask", o->mask, "Write the error mask (red fail, yellow rescued) here (.png or .exr)");
  cmd->add_option("--diff", o->diff, "Write |A - B| * 10 here (.png or .exr)");
  cmd->add_flag("--json", o->json, "Print the result as one JSON object");
  cmd->add_option("--threads", o->threads, "Worker threads (0: one per core)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_diff_reporting_errors(*o); });
}

}  // namespace sheen::cli

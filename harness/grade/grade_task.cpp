#include "grade/grade_task.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "compare/compare.h"
#include "gl/gl_renderer.h"
#include "gl/unorm8_target.h"
#include "golden/check_report.h"
#include "util/output_dir.h"
#include "golden/golden_store.h"
#include "image/image_io.h"
#include "grade/compiler_log.h"
#include "grade/grading_tolerances.h"
#include "grade/leniency.h"
#include "grade/loop_counter.h"
#include "grade/object_mask.h"
#include "grade/submission_files.h"
#include "grade/submitted_source.h"
#include "grade/task_blame.h"
#include "grade/variant_search.h"
#include "scene/scene_file.h"
#include "util/atomic_file.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

struct TaskContext {
  const TaskInput& input;
  GlRenderer& renderer;
  ShaderPair shaders;
  VariantSearch& variants;
  ShaderPair counted;         // shaders with their loops counted (grade/loop_counter.h)
  bool saved_a_pass = false;  // one passing scene's pictures are kept per task
  bool loop_capped = false;   // a scene reached llvmpipe's loop cap: later ones are not rendered
};

// What a scene is judged against: the committed golden, or the variant
// golden the student matched.
struct Judged {
  CompareResult result;
  const ImageF* golden;
  const ImageF* envelope;
};

// SCENE + this is a saved picture's file name.
std::string picture_suffix(const std::string& kind) { return "." + kind + ".png"; }

long long count_nonfinite(const ImageF& image) {
  long long count = 0;
  const int channels = std::min(image.channels, 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < channels; ++c)
        if (!std::isfinite(image.at(x, y, c))) {
          ++count;
          break;
        }
  return count;
}

// A NUL outside comments: Mesa would end the source there (it reads a C
// string), so nothing after it would be compiled.
TaskGrade nul_byte_task(int task, const ShaderSource& source, int line) {
  TaskGrade grade = failed_task(task, TaskStatus::compile_error,
                                fmt::format("{}:{}: NUL byte outside a comment", source.path.string(), line));
  grade.file = source.path.string();
  grade.line = line;
  return grade;
}

void record_shader_error(TaskGrade& grade, const ShaderError& e) {
  const std::string what = e.what();
  grade.status = what.find(": link error:") != std::string::npos ? TaskStatus::link_error : TaskStatus::compile_error;
  grade.reason = what;
  grade.log = e.log();
  grade.file = e.file().filename().string();
  grade.line = first_log_line(e.log());
}

// Only failing scenes and one passing scene keep pictures: reports stay small.
void save_pictures(TaskContext& ctx, const SceneGrade& s, const ImageF& golden, const ImageF& render,
                   const Scene& scene, const ImageF* envelope) {
  if (ctx.input.save_dir.empty()) return;
  if (scene_passes(s)) {
    if (ctx.saved_a_pass) return;
    ctx.saved_a_pass = true;
  }
  make_output_dir(ctx.input.save_dir);
  write_image(saved_picture(ctx.input.save_dir, s.scene, "render"), keep_channels(render, 3));
  write_image(saved_picture(ctx.input.save_dir, s.scene, "mask"),
              error_mask_image(golden, render, scene.tolerances, 3, 0, envelope));
}

// No accepted variant explains a failing scene: its severity is how it
// looks. If the mask cannot be drawn the scene keeps its verdict, without a
// measure (the score rule then counts it wrong) and with the reason.
void measure_severity(TaskContext& ctx, const Scene& scene, const ImageF& golden, const ImageF& render,
                      const ImageF* envelope, SceneGrade& s) {
  try {
    s.deviation = measure_deviation(golden, render, object_mask(ctx.renderer, scene), scene.tolerances, envelope);
  } catch (const Error& e) {
    if (e.code() == ExitCode::no_context) throw;
    s.reason = std::string("severity not measured: ") + e.what();
  }
}

// The scene's float picture with the loops counted; as written if the
// counted pair does not compile (nothing is detected then).
ImageF counted_render(TaskContext& ctx, const Scene& scene) {
  Scene float_scene = scene;
  float_scene.format = OutputFormat::exr;
  try {
    return ctx.renderer.render(float_scene, ctx.counted).image;
  } catch (const ShaderError&) {
    ctx.counted = ctx.shaders;
  }
  return ctx.renderer.render(float_scene, ctx.shaders).image;
}

std::string loop_reason() { return fmt::format("loop does not end (reached {} iterations)", kLoopIterationCap); }

// The picture a PNG scene is judged by: what `sheen check`'s RGBA8 target
// holds. Derived from the float render when that drew the same shaders
// single-sampled (gl/unorm8_target.h: the same bits, one render fewer);
// rendered to RGBA8 when the float render had the loop counters or the
// scene is multisampled (the resolve averages 8-bit samples).
ImageF judged_render(TaskContext& ctx, const Scene& scene, const std::optional<ImageF>& counted) {
  if (counted && same_sources(ctx.counted, ctx.shaders) && scene.msaa_samples <= 1)
    return unorm8_target_colours(*counted);
  return ctx.renderer.render(scene, ctx.shaders).image;
}

// A PNG scene also renders to a float target, for counting NaN/Inf, which
// an 8-bit target cannot show, and loops that reach llvmpipe's cap (a
// sentinel colour). It comes first: a scene whose loops do not end is not
// compared.
SceneGrade grade_scene(TaskContext& ctx, const fs::path& file, const Scene& scene) {
  SceneGrade s;
  s.scene = scene.name;
  const StoredGolden golden = read_golden(golden_paths(file, scene.format, ctx.input.roots));
  if (!golden.image) {
    s.reason = "no golden for " + file.string();
    return s;
  }
  std::optional<ImageF> counted;
  if (scene.format != OutputFormat::exr || !same_sources(ctx.counted, ctx.shaders)) counted = counted_render(ctx, scene);
  if (const long long capped = counted ? count_loop_capped_pixels(*counted) : 0; capped > 0) {
    ctx.loop_capped = true;
    s.reason = fmt::format("{}: {} pixels", loop_reason(), capped);
    return s;
  }
  const ImageF render = judged_render(ctx, scene, counted);
  const ImageF* envelope = golden.envelope ? &*golden.envelope : nullptr;
  Judged j{compare_images(*golden.image, render, scene.tolerances, 3, 0, envelope), &*golden.image, envelope};
  s.variant = "reference";
  if (j.result.verdict == Verdict::fail) {
    s.variant = "none";
    // Only a failing scene searches (docs/grading.md, "Accepted variants").
    if (const auto m = ctx.variants.match({file, scene, ctx.input.task}, render)) {
      s.variant = m->name;
      j = {m->result, m->golden, m->envelope};
    }
  }
  const CompareResult& r = j.result;
  s.verdict = verdict_name(r.verdict);
  s.max_error = r.max_error;
  s.failing = r.pixels_failing;
  s.nonfinite = counted ? count_nonfinite(*counted) : r.nonfinite_count;
  if (s.nonfinite > 0) {
    s.verdict = verdict_name(Verdict::fail);
    s.variant = "none";
    s.reason = fmt::format("NaN output: {} pixels", s.nonfinite);
  } else if (!scene_passes(s) && s.variant == "none") {
    // Still FAIL against the golden; a named fault decides what it costs.
    s.fault = ctx.variants.match_fault({file, scene, ctx.input.task}, render).value_or("");
    measure_severity(ctx, scene, *golden.image, render, envelope, s);
  }
  save_pictures(ctx, s, *j.golden, render, scene, j.envelope);
  return s;
}

SceneGrade grade_scene_file(TaskContext& ctx, const fs::path& file) {
  SceneGrade s;
  s.scene = file.stem().string();
  if (ctx.loop_capped) {
    s.reason = "not judged: " + loop_reason();
    return s;
  }
  try {
    Scene scene = load_scene(file);
    scene.tolerances = grading_tolerances(scene.tolerances);
    return grade_scene(ctx, file, scene);
  } catch (const Error& e) {
    // No context, or a picture or cached variant that could not be saved:
    // the grader's failure, never the scene's (docs/grading.md, "Isolation").
    if (e.code() == ExitCode::no_context || e.code() == ExitCode::output) throw;
    s.reason = e.what();
  }
  return s;
}

// Tries the leniency variants; the first that compiles and links is kept in
// ctx.shaders. false: none did (grade holds the original's error).
bool choose_variant(TaskContext& ctx, const ShaderPair& original, TaskGrade& grade) {
  const LeniencyOutcome outcome = first_accepted_variant(
      original, ctx.input.strict, [&](const ShaderPair& shaders) { ctx.renderer.compile(shaders); });
  if (!outcome.accepted) {
    record_shader_error(grade, *outcome.original_error);
    return false;
  }
  ctx.shaders = outcome.accepted->shaders;
  ctx.counted = with_loop_counters(ctx.shaders);
  grade.leniency = outcome.accepted->leniency;
  if (outcome.original_error) grade.log = outcome.original_error->log();
  return true;
}

void judge_scenes(TaskContext& ctx, TaskGrade& grade) {
  for (const auto& file : ctx.input.scenes) grade.scenes.push_back(grade_scene_file(ctx, file));
  status_from_scenes(grade);
  if (ctx.loop_capped) {
    // It would hang the course's GPU: no result, as if the time ran out.
    grade.status = TaskStatus::timeout;
    grade.reason = loop_reason();
    return;
  }
  const auto nan_scenes = std::count_if(grade.scenes.begin(), grade.scenes.end(),
                                        [](const SceneGrade& s) { return s.nonfinite > 0; });
  if (nan_scenes > 0) {
    grade.status = TaskStatus::fail;
    grade.reason = fmt::format("NaN output in {} of {} scenes", nan_scenes, grade.scenes.size());
  } else if (grade.status != TaskStatus::pass) {
    grade.reason = fmt::format("{} of {} scenes fail", grade.scenes.size() - scenes_passing(grade),
                               grade.scenes.size());
  }
}

}  // namespace

fs::path saved_picture(const fs::path& save_dir, const std::string& scene, const std::string& kind) {
  return save_dir / (scene + picture_suffix(kind));
}

bool is_saved_picture_name(const std::string& file_name) {
  const std::string name = temporary_file_target(file_name).value_or(file_name);
  for (const char* kind : {"render", "mask"}) {
    const std::string suffix = picture_suffix(kind);
    if (name.size() > suffix.size() && name.ends_with(suffix)) return true;
  }
  return false;
}

std::vector<fs::path> grading_scenes(const GoldenRoots& roots, int task) {
  const std::string prefix = fmt::format("{:02}_", task);
  std::vector<fs::path> scenes;
  for (const auto& file : collect_scene_files({(roots.scenes / "grading").string()}, roots.scenes))
    if (file.filename().string().starts_with(prefix)) scenes.push_back(file);
  return scenes;
}

namespace {

// What the gradings of one process share: the GL context (made when the
// first shader is compiled), the assets and the variant goldens in memory.
class TaskTools {
 public:
  explicit TaskTools(const TaskInput& input)
      : input_(input), assets_(grading_asset_options(input.variant_cache)), variant_cache_(input.variant_cache, assets_) {}
  GlRenderer& renderer() {
    if (!renderer_) renderer_.emplace(parse_gpu_selection(input_.gpu), assets_);
    return *renderer_;
  }
  VariantCache& variant_cache() { return variant_cache_; }

 private:
  const TaskInput& input_;
  AssetLibrary assets_;
  VariantCache variant_cache_;
  std::optional<GlRenderer> renderer_;
};

// input's two files over its scenes.
TaskGrade grade_files(const TaskInput& input, TaskTools& tools) {
  TaskGrade grade;
  grade.task = input.task;
  if (input.scenes.empty()) {
    grade.reason = "no grading scenes";
    return grade;
  }
  ShaderPair original;
  try {
    original = {read_shader_file(input.vertex_file), read_shader_file(input.fragment_file)};
  } catch (const Error& e) {
    return failed_task(input.task, TaskStatus::missing_file, e.what());
  }
  // Messages name the submission's file, not where the grader found it.
  original.vertex.path = input.vertex_file.filename();
  original.fragment.path = input.fragment_file.filename();
  for (ShaderSource* source : {&original.vertex, &original.fragment}) {
    source->text = course_compiler_input(source->text);
    if (const auto line = first_nul_line(source->text)) return nul_byte_task(input.task, *source, *line);
  }
  GlRenderer& renderer = tools.renderer();
  grade.driver = driver_json(renderer.driver());
  VariantSearch variants(input.task, tools.variant_cache());
  TaskContext ctx{input, renderer, original, variants, original};
  if (!choose_variant(ctx, original, grade)) return grade;
  if (!writes_fragment_output(ctx.shaders.fragment.text)) {
    grade.status = TaskStatus::fail;
    grade.reason = original.fragment.path.string() + " never writes gl_FragColor (nor gl_FragData)";
    grade.file = original.fragment.path.string();
    return grade;
  }
  judge_scenes(ctx, grade);
  return grade;
}

// One of blame's gradings: input with its files replaced, no pictures kept.
TaskGrade grade_blame_pair(const TaskInput& input, TaskTools& tools, const fs::path& vertex_file,
                           const fs::path& fragment_file) {
  TaskInput pair = input;
  pair.vertex_file = vertex_file;
  pair.fragment_file = fragment_file;
  pair.save_dir.clear();
  return grade_files(pair, tools);
}

// A and B of docs/grading.md, "Blame", with this process's context.
TaskBlame blame_in_process(const TaskInput& input, TaskTools& tools) {
  const TaskGrade a = grade_blame_pair(input, tools, input.reference_vertex_file, input.fragment_file);
  const TaskGrade b = grade_blame_pair(input, tools, input.vertex_file, input.reference_fragment_file);
  return task_blame(a, b, fragment_file_names()[static_cast<std::size_t>(input.task)]);
}

}  // namespace

TaskGrade grade_task(const TaskInput& input) {
  TaskTools tools(input);
  TaskGrade grade = grade_files(input, tools);
  if (input.reference_vertex_file.empty() || !needs_blame(grade)) return grade;
  if (input.before_blame) input.before_blame(grade);
  grade.blame = blame_in_process(input, tools);
  return grade;
}

}  // namespace sheen

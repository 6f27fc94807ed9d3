#include "grade/grade_html.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>

#include <fmt/format.h>

#include "golden/golden_store.h"
#include "grade/grade_task.h"
#include "grade/png_data_uri.h"
#include "grade/submission_files.h"
#include "grade/task_score.h"
#include "image/image_io.h"
#include "scene/scene_file.h"
#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;
namespace {

constexpr const char* kHead = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{}</title>
<script>
window.sheenErrors = 0;
window.onerror = function () {{ document.body.dataset.errors = String(++window.sheenErrors); }};
</script>
<style>
body {{ font-family: sans-serif; margin: 1em; }}
section {{ border-top: 1px solid #888; padding: 0.5em 0; }}
.pass {{ color: #070; }} .fail {{ color: #b00; }}
table {{ border-collapse: collapse; }} td, th {{ padding: 2px 8px; text-align: left; }}
pre {{ background: #eee; padding: 0.5em; overflow-x: auto; }}
figure {{ display: inline-block; margin: 4px; }} img {{ border: 1px solid #888; }}
</style></head>
<body data-errors="0" data-images="pending">
)";

// After every picture's decode() settles: how many decoded, of how many.
// Headless Chromium's --virtual-time-budget runs ahead of image decoding
// (real time, other threads) and would end the page first: until the
// decodes settle, a timer tick spends about a millisecond of real time.
constexpr const char* kTail = R"(<script>
(function () {
  var images = Array.prototype.slice.call(document.images);
  var decoded = 0, settled = false, spin = 0;
  Promise.all(images.map(function (img) {
    return img.decode().then(function () { decoded++; }, function () {});
  })).then(function () { document.body.dataset.images = decoded + "/" + images.length; settled = true; });
  (function wait(ticks) {
    for (var k = 0; k < 300000; k++) spin += k % 7;
    if (!settled && ticks < 1000) setTimeout(function () { wait(ticks + 1); }, 10);
  })(0);
})();
</script>
</body></html>
)";

std::optional<std::string> file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The golden of a grading scene as PNG bytes; nullopt if there is none.
std::optional<std::string> golden_png(const HtmlSources& src, int task, const std::string& scene) {
  try {
    for (const auto& file : grading_scenes(src.roots, task)) {
      if (file.stem() != scene) continue;
      const StoredGolden g = read_golden(golden_paths(file, load_scene(file).format, src.roots));
      if (g.image) return png_bytes(to_image8(*g.image));
    }
  } catch (const Error&) {
  }
  return std::nullopt;
}

std::string figure(const std::optional<std::string>& png, const std::string& caption) {
  if (!png) return "";
  return fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>", png_data_uri(*png),
                     caption, caption);
}

std::string scene_pictures(const HtmlSources& src, int task, const std::string& scene, bool expected_only) {
  const auto render = file_bytes(saved_picture(src.images, scene, "render"));
  if (!render && !expected_only) return "";
  std::string html = "<div>" + figure(golden_png(src, task, scene), "expected: " + html_escape(scene));
  if (render) {
    html += figure(render, "yours");
    html += figure(file_bytes(saved_picture(src.images, scene, "mask")), "error mask (red: fails)");
  }
  return html + "</div>\n";
}

std::string scene_table(const TaskGrade& t) {
  std::string html = "<table><tr><th>scene</th><th>verdict</th><th>max error</th><th>failing px</th>"
                     "<th>non-finite px</th><th>variant</th><th>deviation</th><th>reason</th></tr>\n";
  for (const auto& s : t.scenes)
    html += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{:.4f}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td></tr>\n",
        scene_passes(s) ? "pass" : "fail", html_escape(s.scene), s.verdict, s.max_error, s.failing, s.nonfinite,
        html_escape(s.variant), s.deviation ? html_escape(deviation_text(*s.deviation)) : "",
        html_escape(s.reason));
  return html + "</table>\n";
}

std::string task_section(const TaskGrade& t, const HtmlSources& src) {
  const std::string& file = fragment_file_names()[static_cast<std::size_t>(t.task)];
  std::string html = fmt::format(
      "<section id=\"task{}\"><h2 class=\"{}\">Task {}: {} &mdash; {}, {:.1f} / 10</h2>\n"
      "<p>leniency: {}; variant: {}</p>\n",
      t.task, t.status == TaskStatus::pass ? "pass" : "fail", t.task, file, task_status_name(t.status), t.score,
      html_escape(t.leniency), html_escape(t.variant));
  if (!t.reason.empty()) html += "<p>" + html_escape(t.reason) + "</p>\n";
  if (t.blame) html += "<p>" + html_escape(blame_text(t)) + "</p>\n";
  if (t.deduction) html += "<p>" + html_escape(deduction_text(t)) + "</p>\n";
  if (!t.log.empty()) html += "<p>compiler log:</p><pre>" + html_escape(t.log) + "</pre>\n";
  html += scene_table(t);
  bool any = false;
  for (const auto& s : t.scenes) {
    const std::string pictures = scene_pictures(src, t.task, s.scene, false);
    any = any || !pictures.empty();
    html += pictures;
  }
  if (!any && !t.scenes.empty()) html += scene_pictures(src, t.task, t.scenes.front().scene, true);
  return html + "</section>\n";
}

}  // namespace


std::string scene_pictures_html(const HtmlSources& src, int task, const std::string& scene) {
  return scene_pictures(src, task, scene, false);
}

std::string grade_html(const GradeReport& report, const HtmlSources& src) {
  const std::string name = html_escape(report.submission);
  std::string html = fmt::format(fmt::runtime(kHead), "sheen grade: " + name);
  html += fmt::format("<h1>{}: {:.1f} / 100</h1>\n<p>{}tasks that did not pass come first.</p>\n", name,
                      total_score(report), report.strict ? "strict (no leniency); " : "");
  html += "<p>Score rule: " + html_escape(report.score_rule) + "</p>\n";
  for (const auto& f : submission_faults(report)) html += "<p>" + html_escape(fault_text(f, report)) + "</p>\n";
  std::vector<const TaskGrade*> order;
  for (const auto& t : report.tasks) order.push_back(&t);
  std::stable_partition(order.begin(), order.end(), [](const TaskGrade* t) { return t->status != TaskStatus::pass; });
  for (const TaskGrade* t : order) html += task_section(*t, src);
  return html + kTail;
}

}  // namespace sheen

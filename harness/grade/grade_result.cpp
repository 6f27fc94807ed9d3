#include "grade/grade_result.h"

#include <algorithm>
#include <array>
#include <utility>

#include "util/error.h"

namespace sheen {
namespace {

constexpr std::array<std::pair<TaskStatus, const char*>, 8> kStatusNames{{
    {TaskStatus::pass, "pass"},
    {TaskStatus::partial, "partial"},
    {TaskStatus::fail, "fail"},
    {TaskStatus::compile_error, "compile-error"},
    {TaskStatus::link_error, "link-error"},
    {TaskStatus::missing_file, "missing-file"},
    {TaskStatus::timeout, "timeout"},
    {TaskStatus::crash, "crash"},
}};

nlohmann::json deviation_json(const SceneDeviation& d) {
  nlohmann::json j = {{"object_pixels", d.object_pixels}, {"failing_pixels", d.failing_pixels},
                      {"failing_fraction", d.failing_fraction()}, {"mean_error", d.mean_error},
                      {"max_error", d.max_error}, {"structure", nullptr}};
  if (d.structure) j["structure"] = *d.structure;
  return j;
}

SceneDeviation deviation_from_json(const nlohmann::json& j) {
  SceneDeviation d{j.at("object_pixels").get<std::int64_t>(), j.at("failing_pixels").get<std::int64_t>(),
                   j.at("mean_error").get<double>(), j.at("max_error").get<double>(), std::nullopt};
  if (j.at("structure").is_number()) d.structure = j.at("structure").get<double>();
  return d;
}

nlohmann::json deduction_json(const Deduction& d) {
  return {{"points", d.points}, {"severity", d.severity}, {"fault", d.fault}, {"reason", d.reason}};
}

Deduction deduction_from_json(const nlohmann::json& j) {
  return {j.at("points").get<double>(), j.at("severity").get<std::string>(), j.at("fault").get<std::string>(),
          j.at("reason").get<std::string>()};
}

nlohmann::json scene_json(const SceneGrade& s) {
  nlohmann::json j = {{"scene", s.scene}, {"verdict", s.verdict}, {"max_error", s.max_error},
                      {"failing", s.failing}, {"nonfinite", s.nonfinite}, {"variant", s.variant}};
  if (!s.reason.empty()) j["reason"] = s.reason;
  if (!s.fault.empty()) j["fault"] = s.fault;
  if (s.deviation) j["deviation"] = deviation_json(*s.deviation);
  return j;
}

SceneGrade scene_from_json(const nlohmann::json& j) {
  SceneGrade s;
  s.scene = j.at("scene").get<std::string>();
  s.verdict = j.at("verdict").get<std::string>();
  s.max_error = j.at("max_error").get<double>();
  s.failing = j.at("failing").get<long long>();
  s.nonfinite = j.value("nonfinite", 0LL);
  s.reason = j.value("reason", std::string());
  s.variant = j.value("variant", std::string("none"));
  s.fault = j.value("fault", std::string());
  if (j.contains("deviation")) s.deviation = deviation_from_json(j.at("deviation"));
  return s;
}

// "reference" unless a passing scene needed a variant; "none" if none passed.
std::string task_variant(const std::vector<SceneGrade>& scenes) {
  std::vector<std::string> names;
  bool any_pass = false;
  for (const auto& s : scenes) {
    if (!scene_passes(s)) continue;
    any_pass = true;
    if (s.variant != "reference" && std::find(names.begin(), names.end(), s.variant) == names.end())
      names.push_back(s.variant);
  }
  if (!any_pass) return "none";
  std::string joined;
  for (const auto& n : names) joined += (joined.empty() ? "" : " + ") + n;
  return joined.empty() ? "reference" : joined;
}

nlohmann::json blame_run_json(const BlameRun& r) {
  return {{"status", r.status}, {"passing", r.passing}, {"scenes", r.scenes}};
}

BlameRun blame_run_from_json(const nlohmann::json& j) {
  return {j.at("status").get<std::string>(), j.at("passing").get<std::size_t>(), j.at("scenes").get<std::size_t>()};
}

nlohmann::json blame_json(const TaskBlame& b) {
  return {{"file", b.file},
          {"with_reference_vert", blame_run_json(b.with_reference_vert)},
          {"with_reference_frag", blame_run_json(b.with_reference_frag)}};
}

TaskBlame blame_from_json(const nlohmann::json& j) {
  return {j.at("file").get<std::string>(), blame_run_from_json(j.at("with_reference_vert")),
          blame_run_from_json(j.at("with_reference_frag"))};
}

}  // namespace

const char* task_status_name(TaskStatus status) {
  for (const auto& [value, name] : kStatusNames)
    if (value == status) return name;
  return "crash";
}

TaskStatus task_status_from_name(const std::string& name) {
  for (const auto& [value, text] : kStatusNames)
    if (name == text) return value;
  throw Error(ExitCode::input, "grade-task result: status: unknown status '" + name + "'");
}

bool scene_passes(const SceneGrade& scene) { return scene.verdict == "PASS" || scene.verdict == "WARN"; }

std::size_t scenes_passing(const TaskGrade& grade) {
  std::size_t passing = 0;
  for (const auto& s : grade.scenes) passing += scene_passes(s) ? 1 : 0;
  return passing;
}

void status_from_scenes(TaskGrade& grade) {
  const std::size_t passing = scenes_passing(grade);
  const std::size_t total = grade.scenes.size();
  if (total > 0 && passing == total) grade.status = TaskStatus::pass;
  else if (passing == 0) grade.status = TaskStatus::fail;
  else grade.status = TaskStatus::partial;
  grade.variant = task_variant(grade.scenes);
}

TaskGrade failed_task(int task, TaskStatus status, std::string reason) {
  TaskGrade grade;
  grade.task = task;
  grade.status = status;
  grade.reason = std::move(reason);
  return grade;
}

nlohmann::json task_json(const TaskGrade& g) {
  nlohmann::json scenes = nlohmann::json::array();
  for (const auto& s : g.scenes) scenes.push_back(scene_json(s));
  nlohmann::json j = {{"task", g.task},           {"status", task_status_name(g.status)},
                      {"score", g.score},         {"scenes", scenes},
                      {"leniency", g.leniency},   {"variant", g.variant},
                      {"reason", g.reason},
                      {"log", g.log},             {"file", g.file},
                      {"line", nullptr},          {"driver", g.driver}};
  if (g.line) j["line"] = *g.line;
  if (g.blame) j["blame"] = blame_json(*g.blame);
  if (g.deduction) j["deduction"] = deduction_json(*g.deduction);
  return j;
}

TaskGrade task_from_json(const nlohmann::json& j) {
  try {
    TaskGrade g;
    g.task = j.at("task").get<int>();
    g.status = task_status_from_name(j.at("status").get<std::string>());
    g.score = j.at("score").get<double>();
    for (const auto& s : j.at("scenes")) g.scenes.push_back(scene_from_json(s));
    g.leniency = j.at("leniency").get<std::string>();
    g.variant = j.value("variant", std::string("none"));
    g.reason = j.at("reason").get<std::string>();
    g.log = j.at("log").get<std::string>();
    g.file = j.at("file").get<std::string>();
    if (j.at("line").is_number_integer()) g.line = j.at("line").get<int>();
    g.driver = j.at("driver");
    if (j.contains("blame")) g.blame = blame_from_json(j.at("blame"));
    if (j.contains("deduction")) g.deduction = deduction_from_json(j.at("deduction"));
    return g;
  } catch (const nlohmann::json::exception& e) {
    throw Error(ExitCode::input, std::string("grade-task result: ") + e.what());
  }
}

}  // namespace sheen

#include "grade/rubric.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "grade/fault_space.h"
#include "util/error.h"
#include "util/data_dir.h"

namespace sheen {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr std::uintmax_t kMaxRubricBytes = 1u << 20;

class RubricReader {
 public:
  explicit RubricReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(ExitCode::input, fmt::format("{}: rubric: {}: {}", file_.string(), key, what));
  }

  json parse() const {
    std::ifstream in(file_, std::ios::binary);
    std::error_code ec;
    if (!in || fs::is_directory(file_, ec))
      throw Error(ExitCode::input, fmt::format("{}: rubric: cannot read the file", file_.string()));
    // A rubric is a page of numbers; anything larger is not one (bounded input).
    if (fs::file_size(file_, ec) > kMaxRubricBytes)
      throw Error(ExitCode::input, fmt::format("{}: rubric: over 1 MiB", file_.string()));
    std::ostringstream text;
    text << in.rdbuf();
    try {
      return json::parse(text.str(), nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
    } catch (const json::exception& e) {
      throw Error(ExitCode::input, fmt::format("{}: rubric: invalid JSON: {}", file_.string(), e.what()));
    }
  }

  // The object at `key` with exactly the keys `allowed`, all present.
  const json& object(const json& parent, const std::string& key, const std::string& path,
                     const std::set<std::string>& allowed) const {
    if (!parent.contains(key)) fail(path, "missing");
    const json& j = parent.at(key);
    if (!j.is_object()) fail(path, "not an object");
    for (const auto& [name, value] : j.items())
      if (!allowed.contains(name)) fail(path + "." + name, "unknown key");
    for (const auto& name : allowed)
      if (!j.contains(name)) fail(path + "." + name, "missing");
    return j;
  }

  double number(const json& parent, const std::string& key, const std::string& path, double lo, double hi) const {
    const json& j = parent.at(key);
    if (!j.is_number()) fail(path, "not a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) fail(path, fmt::format("{} is outside {} to {}", v, lo, hi));
    return v;
  }

  SeverityDeductions deductions(const json& parent, const std::string& key, const std::string& path) const {
    const json& j = object(parent, key, path, {"minor", "major"});
    // The classes: a minor fault costs 1 to 4, a major one 5 to 9.
    return {number(j, "minor", path + ".minor", 1, 4), number(j, "major", path + ".major", 5, 9)};
  }

 private:
  fs::path file_;
};

}  // namespace

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::minor: return "minor";
    case Severity::major: return "major";
    case Severity::wrong: return "wrong";
  }
  return "wrong";
}

double SeverityDeductions::of(Severity severity) const {
  if (severity == Severity::minor) return minor;
  if (severity == Severity::major) return major;
  return kTaskPoints;
}

fs::path default_rubric_file() { return data_path("rubric/cs354.json"); }

Rubric load_rubric(const fs::path& file) {
  const RubricReader r(file);
  const json root = json{{"rubric", r.parse()}};
  const json& doc = r.object(root, "rubric", "(top level)", {"deductions", "severity", "faults"});
  Rubric rubric;
  rubric.file = file;
  rubric.deductions = r.deductions(doc, "deductions", "deductions");
  const json& cuts = r.object(doc, "severity", "severity",
                              {"minor_max_torus_error", "wrong_min_torus_error", "wrong_max_structure"});
  rubric.minor_max_torus_error = r.number(cuts, "minor_max_torus_error", "severity.minor_max_torus_error", 0, 1);
  rubric.wrong_min_torus_error = r.number(cuts, "wrong_min_torus_error", "severity.wrong_min_torus_error", 0, 1);
  rubric.wrong_max_structure = r.number(cuts, "wrong_max_structure", "severity.wrong_max_structure", -1, 1);
  if (rubric.wrong_min_torus_error <= rubric.minor_max_torus_error)
    r.fail("severity.wrong_min_torus_error", "must be above severity.minor_max_torus_error");
  std::set<std::string> fault_keys{"torus.vert"};
  for (const FaultModel& f : fault_models())
    if (!f.in_torus_vert) fault_keys.insert(cpu::twin_fault_key(f.fault));
  const json& faults = r.object(doc, "faults", "faults", fault_keys);
  rubric.torus_vert = r.deductions(faults, "torus.vert", "faults.torus.vert");
  for (const std::string& key : fault_keys)
    if (key != "torus.vert") rubric.named_faults[key] = r.number(faults, key, "faults." + key, 1, 9);
  // Fixing the fragment shader can turn blame "both" into "torus.vert": the
  // score must not drop for it.
  if (rubric.torus_vert.minor > rubric.deductions.minor)
    r.fail("faults.torus.vert.minor", "must not exceed deductions.minor");
  if (rubric.torus_vert.major > rubric.deductions.major)
    r.fail("faults.torus.vert.major", "must not exceed deductions.major");
  return rubric;
}

Severity named_fault_severity(double points) { return points <= 4 ? Severity::minor : Severity::major; }

double torus_error(const SceneDeviation& d) { return d.failing_fraction() * d.mean_error; }

Severity classify_deviation(const SceneDeviation& d, const Rubric& rubric) {
  const double e = torus_error(d);
  // A picture that does not follow the expected shading is wrong however
  // little of it fails.
  if (e >= rubric.wrong_min_torus_error || (d.structure && *d.structure < rubric.wrong_max_structure))
    return Severity::wrong;
  return e <= rubric.minor_max_torus_error ? Severity::minor : Severity::major;
}

}  // namespace sheen

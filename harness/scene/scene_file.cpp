#include "scene/scene_file.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "util/input_limits.h"
#include "scene/materials.h"
#include "scene/scene_name.h"
#include "util/bounded_file.h"
#include "util/error.h"

namespace sheen {
namespace {

using nlohmann::json;

// materials.h has no way to list the light colours, so the names (for messages
// and the canonical spelling of Light::color_name) are repeated here.
constexpr std::string_view kLightColorNames[] = {"White", "Yellow white", "Bright white", "Red",
                                                 "Green", "Blue", "Yellow"};

constexpr double kOrthonormalTolerance = 1e-6;

// Text from the file, as a message quotes it: at most 40 bytes, cut at a
// UTF-8 character boundary, so that a huge key or value never floods stderr.
std::string shorten(std::string_view text, std::size_t limit = 40) {
  if (text.size() <= limit) return std::string(text);
  std::size_t cut = limit - 3;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "...";
}

// JSON text for messages: bytes that are not UTF-8 (a document built in
// code may hold them) become U+FFFD instead of making dump() throw.
std::string dump_for_message(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

// A value for messages: scalars with their text (shortened), containers by type.
std::string describe(const json& value) {
  if (value.is_object() || value.is_array() || value.is_null()) return value.type_name();
  const std::string text = shorten(dump_for_message(value));
  const char* type = value.is_number_integer() ? "integer" : value.type_name();
  return fmt::format("{} {}", type, text);
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

// One JSON value and where it sits, so that every message can say
// "FILE: key.path: what is wrong".
class Field {
 public:
  Field(const json& value, std::string path, const std::string& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  const json& value() const { return *value_; }

  [[noreturn]] void fail(std::string_view what) const { throw_at(path_, what); }
  [[noreturn]] void fail_at(std::string_view key, std::string_view what) const {
    throw_at(child_path(key), what);
  }
  [[noreturn]] void fail_type(std::string_view expected) const {
    fail(fmt::format("expected {}, got {}", expected, describe(value())));
  }

  void expect_object() const {
    if (!value().is_object()) fail_type("an object");
  }
  // An object whose keys are all in `allowed`.
  void expect_keys(std::initializer_list<std::string_view> allowed) const {
    expect_object();
    for (const auto& item : value().items()) {
      bool known = false;
      for (std::string_view a : allowed) known = known || item.key() == a;
      if (!known)
        fail_at(item.key(), fmt::format("unknown key; allowed: {}", join({allowed.begin(), allowed.size()})));
    }
  }
  bool has(std::string_view key) const { return value().contains(key); }
  std::optional<Field> get(std::string_view key) const {
    auto it = value().find(key);
    if (it == value().end()) return std::nullopt;
    return Field(*it, child_path(key), *file_);
  }
  Field element(std::size_t i) const { return Field(value()[i], fmt::format("{}[{}]", path_, i), *file_); }

  double number() const {
    if (!value().is_number()) fail_type("a number");
    const double v = value().get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
  }
  double non_negative() const {
    const double v = number();
    if (v < 0.0) fail(fmt::format("{} is negative; expected >= 0", v));
    return v;
  }
  double percent() const {
    const double v = non_negative();
    if (v > 100.0) fail(fmt::format("{} is over 100; expected a percentage", v));
    return v;
  }
  double positive() const {
    const double v = number();
    if (!(v > 0.0)) fail(fmt::format("{} is not > 0", v));
    return v;
  }
  int integer(int lo, int hi) const {
    if (!value().is_number_integer()) fail_type("an integer");
    const double v = value().get<double>();  // exact inside any int range
    if (v < lo || v > hi) fail(fmt::format("{} is outside {}..{}", dump_for_message(value()), lo, hi));
    return static_cast<int>(v);
  }
  bool boolean() const {
    if (!value().is_boolean()) fail_type("true or false");
    return value().get<bool>();
  }
  // A non-empty string of at most max_bytes.
  std::string text(std::size_t max_bytes = kMaxSceneTextBytes) const {
    if (!value().is_string()) fail_type("a string");
    const std::string& s = value().get_ref<const std::string&>();
    if (s.empty()) fail("must not be empty");
    if (s.size() > max_bytes) fail(fmt::format("{} bytes; the limit is {}", s.size(), max_bytes));
    return s;
  }
  glm::dvec3 vec3() const {
    if (!value().is_array()) fail_type("an array of 3 numbers");
    if (value().size() != 3) fail(fmt::format("expected 3 numbers, got {}", value().size()));
    return {element(0).number(), element(1).number(), element(2).number()};
  }

 private:
  std::string child_path(std::string_view key) const {
    return path_.empty() ? shorten(key) : fmt::format("{}.{}", path_, shorten(key));
  }
  [[noreturn]] void throw_at(const std::string& path, std::string_view what) const {
    if (path.empty()) throw Error(ExitCode::input, fmt::format("{}: {}", *file_, what));
    throw Error(ExitCode::input, fmt::format("{}: {}: {}", *file_, path, what));
  }

  const json* value_;
  std::string path_;
  const std::string* file_;
};

std::string label_of(const std::filesystem::path& file) {
  return file.empty() ? "(default scene)" : file.string();
}

// The original viewer's cylinder (eye) and the light's circle:
// center + (radius*sin(angle), height, radius*cos(angle)).
glm::dvec3 cylinder_point(const glm::dvec3& center, double radius, double angle_degrees, double height) {
  const double a = glm::radians(angle_degrees);
  return center + glm::dvec3(radius * std::sin(a), height, radius * std::cos(a));
}

// {center, angle, height, radius}; `center_key` is absent for the eye, whose
// centre is camera.at.
glm::dvec3 read_cylinder(const Field& f, glm::dvec3 center, double radius, double angle,
                         std::optional<std::string_view> center_key) {
  if (center_key) {
    f.expect_keys({*center_key, "radius", "angle", "height"});
    if (auto v = f.get(*center_key)) center = v->vec3();
  } else {
    f.expect_keys({"radius", "angle", "height"});
  }
  double height = 0.0;
  if (auto v = f.get("radius")) radius = v->positive();
  if (auto v = f.get("angle")) angle = v->number();
  if (auto v = f.get("height")) height = v->number();
  return cylinder_point(center, radius, angle, height);
}

void read_shaders(const Field& f, Scene& s) {
  f.expect_keys({"vertex", "fragment"});
  if (auto v = f.get("vertex")) s.vertex_shader = v->text();
  if (auto v = f.get("fragment")) s.fragment_shader = v->text();
}

// util/input_limits.h: checked here, before any renderer allocates a framebuffer.
void check_image_limits(const Field& f, const Scene& s) {
  const std::string problem = image_size_problem(s.width, s.height);
  if (!problem.empty()) f.fail(problem);
  const std::int64_t samples = std::int64_t{s.width} * s.height * s.msaa_samples;
  if (samples > kMaxImageSamples)
    f.fail_at("msaa_samples", fmt::format("{} x {} pixels x {} samples: more than the limit of {} samples", s.width,
                                          s.height, s.msaa_samples, kMaxImageSamples));
}

void read_image(const Field& f, Scene& s) {
  f.expect_keys({"width", "height", "format", "msaa_samples"});
  if (auto v = f.get("width")) s.width = v->integer(1, kMaxImageSide);
  if (auto v = f.get("height")) s.height = v->integer(1, kMaxImageSide);
  if (auto v = f.get("msaa_samples")) s.msaa_samples = v->integer(1, 64);
  check_image_limits(f, s);
  if (auto v = f.get("format")) {
    const std::string format = v->text();
    if (format == "png")
      s.format = OutputFormat::png;
    else if (format == "exr")
      s.format = OutputFormat::exr;
    else
      v->fail(fmt::format("unknown format '{}'; expected png or exr", shorten(format)));
  }
}

void read_torus(const Field& f, Scene& s) {
  f.expect_keys({"major_radius", "minor_radius", "steps_u", "steps_v"});
  if (auto v = f.get("major_radius")) s.major_radius = v->positive();
  if (auto v = f.get("minor_radius")) s.minor_radius = v->positive();
  if (auto v = f.get("steps_u")) s.steps_u = v->integer(1, 4096);
  if (auto v = f.get("steps_v")) s.steps_v = v->integer(1, 2048);
}

glm::dvec3 read_eye(const Field& f, const glm::dvec3& at) {
  if (f.value().is_array()) return f.vec3();
  if (!f.value().is_object()) f.fail_type("[x,y,z] or {angle, height, radius}");
  return read_cylinder(f, at, 5.0, 0.0, std::nullopt);
}

// gluLookAt needs a view direction and an up vector that is not parallel to it.
void check_view(const Field& f, const Camera& c) {
  const glm::dvec3 view = c.at - c.eye;
  if (view == glm::dvec3(0.0)) f.fail_at("eye", "the eye is equal to camera.at");
  const double sine = glm::length(glm::cross(view, c.up)) / (glm::length(view) * glm::length(c.up));
  if (!(sine > 1e-9))
    f.fail_at("up",
              fmt::format("({}, {}, {}) is zero or parallel to the view direction", c.up.x, c.up.y, c.up.z));
}

void read_camera(const Field& f, Camera& c) {
  f.expect_keys({"eye", "at", "up", "fov_y", "near", "far"});
  if (auto v = f.get("at")) c.at = v->vec3();
  if (auto v = f.get("eye")) c.eye = read_eye(*v, c.at);
  if (auto v = f.get("up")) c.up = v->vec3();
  if (auto v = f.get("fov_y")) {
    c.fov_y_degrees = v->number();
    if (!(c.fov_y_degrees > 0.0 && c.fov_y_degrees < 180.0))
      v->fail(fmt::format("{} is outside (0, 180) degrees", c.fov_y_degrees));
  }
  if (auto v = f.get("near")) c.near_plane = v->positive();
  if (auto v = f.get("far")) c.far_plane = v->number();
  if (!(c.far_plane > c.near_plane))
    f.fail_at("far", fmt::format("{} is not greater than near ({})", c.far_plane, c.near_plane));
  check_view(f, c);
}

glm::dmat3 read_axis_angle(const Field& f) {
  f.expect_keys({"axis", "angle"});
  glm::dvec3 axis{0.0, 1.0, 0.0};
  double angle = 0.0;
  if (auto v = f.get("axis")) {
    axis = v->vec3();
    if (!(glm::length(axis) > 1e-12)) v->fail("the rotation axis has zero length");
  }
  if (auto v = f.get("angle")) angle = v->number();
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(angle), glm::normalize(axis)));
}

// Three rows, as written; glm is column-major.
glm::dmat3 read_matrix(const Field& f) {
  if (f.value().size() != 3) f.fail(fmt::format("expected 3 rows, got {}", f.value().size()));
  glm::dmat3 m{1.0};
  for (int r = 0; r < 3; ++r) {
    const glm::dvec3 row = f.element(static_cast<std::size_t>(r)).vec3();
    for (int c = 0; c < 3; ++c) m[c][r] = row[c];
  }
  const glm::dmat3 gram = glm::transpose(m) * m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (std::abs(gram[c][r] - (r == c ? 1.0 : 0.0)) > kOrthonormalTolerance)
        f.fail("the rotation matrix is not orthonormal (tolerance 1e-6)");
  if (glm::determinant(m) < 0.0) f.fail("the matrix is a reflection (determinant -1), not a rotation");
  return m;
}

void read_object(const Field& f, Scene& s) {
  f.expect_keys({"rotation", "translation"});
  if (auto v = f.get("rotation")) {
    if (v->value().is_object())
      s.object_to_world = read_axis_angle(*v);
    else if (v->value().is_array())
      s.object_to_world = read_matrix(*v);
    else
      v->fail_type("{axis, angle} or [[row], [row], [row]]");
  }
  if (auto v = f.get("translation")) s.object_translation = v->vec3();
}

// The table's spelling of a colour found case-insensitively.
std::string canonical_light_name(const glm::dvec3& color) {
  for (std::string_view known : kLightColorNames)
    if (find_light_color(known) == color) return std::string(known);
  return "custom";
}

void read_light_color(const Field& f, Light& light) {
  if (f.value().is_array()) {
    light.color = f.vec3();
    light.color_name = "custom";
    return;
  }
  if (!f.value().is_string()) f.fail_type("a light colour name or [r,g,b]");
  const std::string name = f.text();
  const std::optional<glm::dvec3> color = find_light_color(name);
  if (!color) f.fail(fmt::format("unknown light colour '{}'; valid: {}", shorten(name), join(kLightColorNames)));
  light.color = *color;
  light.color_name = canonical_light_name(*color);
}

void read_light(const Field& f, Light& light) {
  f.expect_keys({"position", "circle", "color", "marker"});
  if (f.has("position") && f.has("circle")) f.fail("give either position or circle, not both");
  if (auto v = f.get("position")) light.position = v->vec3();
  if (auto v = f.get("circle")) light.position = read_cylinder(*v, glm::dvec3(0.0), 3.5, 60.0, "center");
  if (auto v = f.get("color")) read_light_color(*v, light);
  if (auto v = f.get("marker")) light.marker = v->boolean();
}

Material read_material_name(const Field& f) {
  const std::string name = f.text();
  if (auto m = find_material(name)) return *m;
  f.fail(
      fmt::format("unknown material '{}'; valid: Matte white, Emerald, Gold, Chrome, Red plastic, "
                  "Green rubber ({} in all, docs/scenes.md)",
                  shorten(name), all_materials().size()));
}

Material read_material(const Field& f) {
  if (f.value().is_string()) return read_material_name(f);
  if (!f.value().is_object()) f.fail_type("a material name or {ambient, diffuse, specular, shininess}");
  f.expect_keys({"ambient", "diffuse", "specular", "shininess"});
  Material m;
  m.name = "custom";
  if (auto v = f.get("ambient")) m.ambient = v->vec3();
  if (auto v = f.get("diffuse")) m.diffuse = v->vec3();
  if (auto v = f.get("specular")) m.specular = v->vec3();
  if (auto v = f.get("shininess")) m.shininess = v->non_negative();
  return m;
}

void read_textures(const Field& f, Scene& s) {
  f.expect_keys({"decal", "height_map", "environment", "bump_scale"});
  if (auto v = f.get("decal")) s.decal = v->text();
  if (auto v = f.get("height_map")) s.height_map = v->text();
  if (auto v = f.get("environment")) s.environment = v->text();
  if (auto v = f.get("bump_scale")) s.bump_scale = v->number();
}

void read_background(const Field& f, Scene& s) {
  if (f.value().is_array()) {
    s.backdrop = false;
    s.background_color = f.vec3();
  } else if (f.value().is_string() && f.value() == "environment") {
    s.backdrop = true;
  } else {
    f.fail_type("\"environment\" or [r,g,b]");
  }
}

void read_tolerances(const Field& f, Tolerances& t) {
  f.expect_keys({"threshold", "position_deviation", "allowed_failing_percent", "hard_cap", "warn_threshold",
                 "warn_failing_percent", "edge_threshold", "bias_threshold", "bias_tile"});
  if (auto v = f.get("threshold")) t.threshold = v->non_negative();
  if (auto v = f.get("position_deviation"))
    t.position_deviation_px = v->integer(0, Tolerances::kMaxPositionDeviationPx);
  if (auto v = f.get("allowed_failing_percent")) t.allowed_failing_percent = v->percent();
  if (auto v = f.get("hard_cap")) t.hard_cap = v->non_negative();
  if (auto v = f.get("warn_threshold")) t.warn_threshold = v->non_negative();
  if (auto v = f.get("warn_failing_percent")) t.warn_failing_percent = v->percent();
  if (auto v = f.get("edge_threshold")) t.edge_threshold = v->non_negative();
  if (auto v = f.get("bias_threshold")) t.bias_threshold = v->non_negative();
  if (auto v = f.get("bias_tile")) t.bias_tile_px = v->integer(1, Tolerances::kMaxBiasTilePx);
}

void read_sections(const Field& root, Scene& s) {
  if (auto v = root.get("shaders")) read_shaders(*v, s);
  if (auto v = root.get("image")) read_image(*v, s);
  if (auto v = root.get("torus")) read_torus(*v, s);
  if (auto v = root.get("camera")) read_camera(*v, s.camera);
  if (auto v = root.get("object")) read_object(*v, s);
  if (auto v = root.get("light")) read_light(*v, s.light);
  if (auto v = root.get("material")) s.material = read_material(*v);
  if (auto v = root.get("textures")) read_textures(*v, s);
  if (auto v = root.get("background")) read_background(*v, s);
  if (auto v = root.get("wireframe")) s.wireframe = v->boolean();
  if (auto v = root.get("tolerance")) read_tolerances(*v, s.tolerances);
}

// nlohmann's parse errors quote the token last read, which may be most of
// the file: the message keeps its first 200 bytes.
json parse_document(const std::string& text, const std::string& label) {
  try {
    return json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    throw Error(ExitCode::input, fmt::format("{}: invalid JSON: {}", label, shorten(e.what(), 200)));
  }
}

std::vector<std::string> split_key_path(const std::string& key_path) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = key_path.find('.', begin);
    parts.push_back(key_path.substr(begin, dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

// Walks (creating objects, replacing non-objects) to the parent of the last
// key; a JSON null value removes the key instead of setting it.
void apply_override(json& document, const SceneOverride& o) {
  const std::vector<std::string> keys = split_key_path(o.key_path);
  json* node = &document;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    node = &(*node)[keys[i]];
    if (!node->is_object()) *node = json::object();
  }
  json value = json::parse(o.value, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = o.value;
  if (value.is_null())
    node->erase(keys.back());
  else
    (*node)[keys.back()] = std::move(value);
}

void apply_overrides(json& document, const std::vector<SceneOverride>& overrides, const std::string& label) {
  Field(document, "", label).expect_object();
  for (const SceneOverride& o : overrides) apply_override(document, o);
}

// JSON text is UTF-8 (RFC 8259, section 8.1): a scene file that is not fails
// to parse, and an override may not bring such bytes into the document (they
// would make every later JSON output of the scene throw).
bool is_utf8(const std::string& text) {
  try {
    (void)json(text).dump();
    return true;
  } catch (const json::type_error&) {
    return false;
  }
}

}  // namespace

SceneOverride parse_override(const std::string& text) {
  if (!is_utf8(text))
    throw Error(ExitCode::usage, fmt::format("--set {}: not valid UTF-8", dump_for_message(json(text))));
  const std::size_t eq = text.find('=');
  const std::string key_path = text.substr(0, eq);
  bool empty_key = key_path.empty();
  for (const std::string& key : split_key_path(key_path)) empty_key = empty_key || key.empty();
  if (eq == std::string::npos || empty_key)
    throw Error(ExitCode::usage, fmt::format("--set '{}': expected key.path=value", text));
  return {key_path, text.substr(eq + 1)};
}

Scene scene_from_json(const json& document, const std::filesystem::path& file) {
  const std::string label = label_of(file);
  const Field root(document, "", label);
  root.expect_keys({"name", "shaders", "image", "torus", "camera", "object", "light", "material", "textures",
                    "background", "wireframe", "tolerance"});
  Scene s;
  s.file = file;
  s.name = file.empty() ? "default" : file.stem().string();
  if (auto v = root.get("name")) s.name = v->text(kMaxSceneNameBytes);
  require_safe_scene_name(s.name, label);
  read_sections(root, s);
  return s;
}

Scene load_scene(const std::filesystem::path& file, const std::vector<SceneOverride>& overrides) {
  const std::string label = label_of(file);
  json document = parse_document(read_bounded_file(file, kMaxSceneFileBytes, "the scene"), label);
  apply_overrides(document, overrides, label);
  return scene_from_json(document, file);
}

Scene default_scene(const std::vector<SceneOverride>& overrides) {
  json document = json::object();
  apply_overrides(document, overrides, label_of({}));
  return scene_from_json(document, {});
}

}  // namespace sheen

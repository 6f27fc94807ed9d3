#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "scene/materials.h"
#include "scene/scene_file.h"
#include "util/error.h"
#include "util/input_limits.h"
#include "test_files.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::write_text;

fs::path test_dir(const std::string& name) { return test::fresh_test_dir("scene_file", name); }

void expect_vec_near(const glm::dvec3& got, const glm::dvec3& want, double tolerance = 1e-12) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << "component " << i;
}

void expect_same_material(const Material& a, const Material& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.ambient, b.ambient);
  EXPECT_EQ(a.diffuse, b.diffuse);
  EXPECT_EQ(a.specular, b.specular);
  EXPECT_EQ(a.shininess, b.shininess);
}

// Every field but file and name, which come from where the scene was read.
void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.vertex_shader, b.vertex_shader);
  EXPECT_EQ(a.fragment_shader, b.fragment_shader);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.format, b.format);
  EXPECT_EQ(a.major_radius, b.major_radius);
  EXPECT_EQ(a.minor_radius, b.minor_radius);
  EXPECT_EQ(a.steps_u, b.steps_u);
  EXPECT_EQ(a.steps_v, b.steps_v);
  EXPECT_EQ(a.camera.eye, b.camera.eye);
  EXPECT_EQ(a.camera.at, b.camera.at);
  EXPECT_EQ(a.camera.up, b.camera.up);
  EXPECT_EQ(a.camera.fov_y_degrees, b.camera.fov_y_degrees);
  EXPECT_EQ(a.camera.near_plane, b.camera.near_plane);
  EXPECT_EQ(a.camera.far_plane, b.camera.far_plane);
  EXPECT_EQ(a.object_to_world, b.object_to_world);
  EXPECT_EQ(a.object_translation, b.object_translation);
  EXPECT_EQ(a.light.position, b.light.position);
  EXPECT_EQ(a.light.color_name, b.light.color_name);
  EXPECT_EQ(a.light.color, b.light.color);
  EXPECT_EQ(a.light.marker, b.light.marker);
  expect_same_material(a.material, b.material);
  EXPECT_EQ(a.decal, b.decal);
  EXPECT_EQ(a.height_map, b.height_map);
  EXPECT_EQ(a.environment, b.environment);
  EXPECT_EQ(a.bump_scale, b.bump_scale);
  EXPECT_EQ(a.backdrop, b.backdrop);
  EXPECT_EQ(a.background_color, b.background_color);
  EXPECT_EQ(a.wireframe, b.wireframe);
  EXPECT_EQ(a.tolerances.threshold, b.tolerances.threshold);
  EXPECT_EQ(a.tolerances.position_deviation_px, b.tolerances.position_deviation_px);
  EXPECT_EQ(a.tolerances.allowed_failing_percent, b.tolerances.allowed_failing_percent);
  EXPECT_EQ(a.tolerances.hard_cap, b.tolerances.hard_cap);
  EXPECT_EQ(a.tolerances.warn_threshold, b.tolerances.warn_threshold);
  EXPECT_EQ(a.tolerances.warn_failing_percent, b.tolerances.warn_failing_percent);
}

Scene parse(const std::string& text) { return scene_from_json(json::parse(text), "cases/scene.json"); }

// Runs `f`, which must throw Error; returns it.
template <typename F>
Error thrown_by(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no sheen::Error thrown";
  return Error(ExitCode::ok, "");
}

TEST(SceneFile, EmptyDocumentGivesTheOriginalHarnessDefaults) {
  const Scene s = parse("{}");
  expect_same_scene(s, Scene{});
  EXPECT_EQ(s.file, fs::path("cases/scene.json"));
  EXPECT_EQ(s.name, "scene");
  expect_vec_near(s.light.position, {3.031, 0.0, 1.75}, 1e-3);
  EXPECT_EQ(s.camera.eye, glm::dvec3(0.0, 0.0, 5.0));
  EXPECT_EQ(s.camera.fov_y_degrees, 80.0);
  EXPECT_EQ(s.camera.near_plane, 0.1);
  EXPECT_EQ(s.camera.far_plane, 100.0);
  expect_same_material(s.material, *find_material("Matte white"));
  EXPECT_EQ(s.light.color_name, "Yellow white");
  EXPECT_EQ(s.light.color, glm::dvec3(1.0, 1.0, 0.8));
  EXPECT_EQ(s.fragment_shader, "00_red.frag");
  EXPECT_TRUE(s.backdrop);
}

TEST(SceneFile, DefaultSceneIsTheEmptyDocument) {
  const Scene s = default_scene();
  expect_same_scene(s, Scene{});
  EXPECT_EQ(s.name, "default");
  EXPECT_TRUE(s.file.empty());
}

TEST(SceneFile, CommentsAreAccepted) {
  const fs::path file =
      write_text(test_dir("comments") / "commented.json",
                 "// a line comment\n{ /* block */ \"image\": { \"width\": 320 } // tail\n}\n");
  const Scene s = load_scene(file);
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.name, "commented");
  EXPECT_EQ(s.file, file);
}

TEST(SceneFile, CylinderEyeIsAroundAt) {
  const Scene s = parse(R"({"camera": {"at": [1, 2, 3], "eye": {"angle": 30, "height": 0.5, "radius": 2}}})");
  // at + (2 sin 30, 0.5, 2 cos 30)
  expect_vec_near(s.camera.eye, {2.0, 2.5, 3.0 + std::sqrt(3.0)});
  // Radius defaults to 5 and angle to 0: the original (0, 0, 5).
  expect_vec_near(parse(R"({"camera": {"eye": {}}})").camera.eye, {0.0, 0.0, 5.0});
}

TEST(SceneFile, LightCircleFormula) {
  const Scene s =
      parse(R"({"light": {"circle": {"center": [1, 0, -1], "radius": 2, "angle": 90, "height": 1}}})");
  expect_vec_near(s.light.position, {3.0, 1.0, -1.0});
  // The defaults of the circle reproduce the default light.
  expect_vec_near(parse(R"({"light": {"circle": {}}})").light.position, Scene{}.light.position, 1e-12);
  expect_vec_near(parse(R"({"light": {"position": [1, 2, 3]}})").light.position, {1.0, 2.0, 3.0});
}

TEST(SceneFile, AxisAngleRotationIsOrthonormalAndRightHanded) {
  const glm::dmat3 m = parse(R"({"object": {"rotation": {"axis": [0, 0, 2], "angle": 90}}})").object_to_world;
  expect_vec_near(m * glm::dvec3(1.0, 0.0, 0.0), {0.0, 1.0, 0.0});
  const glm::dmat3 gram = glm::transpose(m) * m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(gram[c][r], r == c ? 1.0 : 0.0, 1e-12);
  // The matrix form is written as rows: the same rotation.
  const glm::dmat3 rows =
      parse(R"({"object": {"rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}})").object_to_world;
  expect_vec_near(rows * glm::dvec3(1.0, 0.0, 0.0), {0.0, 1.0, 0.0});
}

TEST(SceneFile, ExplicitValuesAreRead) {
  const Scene s = parse(R"({"material": {"diffuse": [0.1, 0.2, 0.3], "shininess": 7},
      "light": {"color": [0.5, 0.25, 1], "marker": false}, "background": [0.2, 0.3, 0.4],
      "image": {"format": "exr"}, "textures": {"bump_scale": -1, "decal": "Brick"}})");
  EXPECT_EQ(s.material.name, "custom");
  EXPECT_EQ(s.material.diffuse, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s.material.ambient, glm::dvec3(0.1));  // Matte white's, not given
  EXPECT_EQ(s.material.shininess, 7.0);
  EXPECT_EQ(s.light.color_name, "custom");
  EXPECT_EQ(s.light.color, glm::dvec3(0.5, 0.25, 1.0));
  EXPECT_FALSE(s.light.marker);
  EXPECT_FALSE(s.backdrop);
  EXPECT_EQ(s.background_color, glm::dvec3(0.2, 0.3, 0.4));
  EXPECT_EQ(s.format, OutputFormat::exr);
  EXPECT_EQ(s.bump_scale, -1.0);
  EXPECT_EQ(s.decal, "Brick");
  const Scene named = parse(R"({"material": "gOLD", "light": {"color": "bright WHITE"}})");
  EXPECT_EQ(named.material.name, "Gold");
  EXPECT_EQ(named.light.color_name, "Bright white");
}

struct BadCase {
  const char* document;
  const char* path;  // the key path the message must name ("" = the document)
  const char* what;  // part of the reason
};

const BadCase kBadCases[] = {
    {R"([1, 2])", "", "expected an object, got array"},
    {R"({"colour": 1})", "colour", "unknown key; allowed: name, shaders"},
    {R"({"light": {"colour": "Red"}})", "light.colour", "allowed: position, circle, color, marker"},
    {R"({"light": {"circle": {"radius": 1, "centre": [0, 0, 0]}}})", "light.circle.centre", "unknown key"},
    {R"({"image": {"width": "big"}})", "image.width", "expected an integer, got string \"big\""},
    {R"({"image": {"width": 320.5}})", "image.width", "expected an integer, got number"},
    {R"({"camera": 5})", "camera", "expected an object, got integer 5"},
    {R"({"wireframe": "yes"})", "wireframe", "expected true or false"},
    {R"({"name": ""})", "name", "must not be empty"},
    {R"({"camera": {"at": [0, 0]}})", "camera.at", "expected 3 numbers, got 2"},
    {R"({"camera": {"up": "y"}})", "camera.up", "expected an array of 3 numbers"},
    {R"({"light": {"position": [0, "a", 0]}})", "light.position[1]", "expected a number"},
    {R"({"image": {"width": 0}})", "image.width", "0 is outside 1..8192"},
    {R"({"image": {"height": 8193}})", "image.height", "outside 1..8192"},
    {R"({"image": {"width": 8192, "height": 8192}})", "image", "more than the limit of 33554432 pixels"},
    {R"({"image": {"width": 4096, "height": 4096, "msaa_samples": 5}})", "image.msaa_samples",
     "more than the limit of 67108864 samples"},
    {R"({"torus": {"steps_u": 4097}})", "torus.steps_u", "outside 1..4096"},
    {R"({"torus": {"steps_v": 0}})", "torus.steps_v", "outside 1..2048"},
    {R"({"torus": {"major_radius": 0}})", "torus.major_radius", "not > 0"},
    {R"({"torus": {"minor_radius": -0.5}})", "torus.minor_radius", "not > 0"},
    {R"({"light": {"circle": {"radius": 0}}})", "light.circle.radius", "not > 0"},
    {R"({"camera": {"eye": {"radius": -1}}})", "camera.eye.radius", "not > 0"},
    {R"({"camera": {"eye": "front"}})", "camera.eye", "expected [x,y,z] or {angle, height, radius}"},
    {R"({"camera": {"fov_y": 0}})", "camera.fov_y", "outside (0, 180)"},
    {R"({"camera": {"fov_y": 180}})", "camera.fov_y", "outside (0, 180)"},
    {R"({"camera": {"near": 0}})", "camera.near", "not > 0"},
    {R"({"camera": {"near": 2, "far": 2}})", "camera.far", "not greater than near"},
    {R"({"camera": {"eye": [1, 2, 3], "at": [1, 2, 3]}})", "camera.eye", "equal to camera.at"},
    {R"({"camera": {"up": [0, 0, 1]}})", "camera.up", "(0, 0, 1) is zero or parallel to the view direction"},
    {R"({"camera": {"up": [0, 0, 0]}})", "camera.up", "zero or parallel"},
    {R"({"object": {"rotation": {"axis": [0, 0, 0], "angle": 5}}})", "object.rotation.axis", "zero length"},
    {R"({"object": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1.00001]]}})", "object.rotation",
     "not orthonormal"},
    {R"({"object": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}})", "object.rotation", "reflection"},
    {R"({"object": {"rotation": [[1, 0, 0], [0, 1, 0]]}})", "object.rotation", "expected 3 rows, got 2"},
    {R"({"object": {"rotation": 90}})", "object.rotation", "expected {axis, angle}"},
    {R"({"material": "Unobtainium"})", "material", "unknown material 'Unobtainium'; valid: Matte white"},
    {R"({"material": 3})", "material", "expected a material name"},
    {R"({"material": {"shininess": -1}})", "material.shininess", "negative"},
    {R"({"light": {"color": "Purple"}})", "light.color",
     "unknown light colour 'Purple'; valid: White, Yellow white"},
    {R"({"light": {"position": [0, 0, 1], "circle": {}}})", "light", "either position or circle"},
    {R"({"image": {"format": "jpg"}})", "image.format", "expected png or exr"},
    {R"({"tolerance": {"threshold": -0.01}})", "tolerance.threshold", "negative"},
    {R"({"tolerance": {"position_deviation": -1}})", "tolerance.position_deviation", "outside 0.."},
    {R"({"tolerance": {"position_deviation": 65}})", "tolerance.position_deviation", "outside 0..64"},
    {R"({"tolerance": {"allowed_failing_percent": -1}})", "tolerance.allowed_failing_percent", "negative"},
    {R"({"tolerance": {"allowed_failing_percent": 1e300}})", "tolerance.allowed_failing_percent", "over 100"},
    {R"({"tolerance": {"warn_failing_percent": 100.5}})", "tolerance.warn_failing_percent", "over 100"},
    {R"({"tolerance": {"hard_cap": -1}})", "tolerance.hard_cap", "negative"},
    {R"({"tolerance": {"warn_threshold": -1}})", "tolerance.warn_threshold", "negative"},
    {R"({"tolerance": {"warn_failing_percent": -1}})", "tolerance.warn_failing_percent", "negative"},
    {R"({"shaders": {"fragment": ""}})", "shaders.fragment", "must not be empty"},
    {R"({"shaders": {"vertex": 3}})", "shaders.vertex", "expected a string"},
    {R"({"textures": {"decal": ""}})", "textures.decal", "must not be empty"},
    {R"({"textures": {"bump_scale": "big"}})", "textures.bump_scale", "expected a number"},
    {R"({"background": "sky"})", "background", "expected \"environment\" or [r,g,b]"},
};

TEST(SceneFile, EachValidationErrorNamesFileAndKey) {
  for (const BadCase& c : kBadCases) {
    const Error e = thrown_by([&] { parse(c.document); });
    const std::string message = e.what();
    const std::string where =
        *c.path ? std::string("cases/scene.json: ") + c.path + ": " : "cases/scene.json: ";
    EXPECT_EQ(e.code(), ExitCode::input) << c.document;
    EXPECT_EQ(message.rfind(where, 0), 0u) << c.document << " -> " << message;
    EXPECT_NE(message.find(c.what), std::string::npos) << c.document << " -> " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneFile, NonFiniteNumbersAreRejected) {
  json document;
  document["light"]["position"] = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
  Error e = thrown_by([&] { scene_from_json(document, "nan.json"); });
  EXPECT_EQ(e.code(), ExitCode::input);
  EXPECT_STREQ(e.what(), "nan.json: light.position[0]: expected a finite number");
  document = {{"camera", {{"far", std::numeric_limits<double>::infinity()}}}};
  e = thrown_by([&] { scene_from_json(document, "inf.json"); });
  EXPECT_STREQ(e.what(), "inf.json: camera.far: expected a finite number");
}

TEST(SceneFile, FileErrors) {
  const fs::path dir = test_dir("file_errors");
  Error e = thrown_by([&] { load_scene(dir / "missing.json"); });
  EXPECT_EQ(e.code(), ExitCode::input);
  EXPECT_NE(std::string(e.what()).find("missing.json: cannot read the scene"), std::string::npos) << e.what();

  e = thrown_by([&] { load_scene(dir); });
  EXPECT_EQ(e.code(), ExitCode::input);
  EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();

  const fs::path broken = write_text(dir / "broken.json", "{\n  \"image\": { \"width\": 3 \n}");
  e = thrown_by([&] { load_scene(broken); });
  EXPECT_EQ(e.code(), ExitCode::input);
  const std::string message = e.what();
  EXPECT_EQ(message.rfind(broken.string() + ": invalid JSON: ", 0), 0u) << message;
  EXPECT_NE(message.find("parse error at line 3, column 2"), std::string::npos) << message;

  const fs::path huge = write_text(dir / "huge.json", R"({"bump": 1e400})");
  e = thrown_by([&] { load_scene(huge); });
  EXPECT_EQ(e.code(), ExitCode::input);
  EXPECT_NE(std::string(e.what()).find("huge.json: invalid JSON"), std::string::npos) << e.what();
}

// util/input_limits.h: the largest scenes allowed still parse.
TEST(SceneFile, ScenesAtTheLimitsAreAccepted) {
  const Scene wide = scene_from_json(json::parse(R"({"image": {"width": 8192, "height": 4096}})"), "wide.json");
  EXPECT_EQ(wide.width, 8192);
  const Scene msaa = scene_from_json(
      json::parse(R"({"image": {"width": 4096, "height": 4096, "msaa_samples": 4}})"), "msaa.json");
  EXPECT_EQ(msaa.msaa_samples, 4);
  const Scene named = scene_from_json(json{{"name", std::string(kMaxSceneNameBytes, 'n')}}, "named.json");
  EXPECT_EQ(named.name.size(), kMaxSceneNameBytes);
}

// Text quoted from a file is cut to a few dozen bytes, so that a huge key or
// value gives a one-line message of bounded length.
TEST(SceneFile, HugeKeysAndValuesGiveShortMessages) {
  const std::string big(100000, 'x');
  const json cases[] = {json{{big, 1}},
                        json{{"light", {{big, 1}}}},
                        json{{"name", big}},
                        json{{"name", std::string(kMaxSceneNameBytes + 1, 'n')}},
                        json{{"material", big}},
                        json{{"image", {{"format", std::string(4000, 'f')}}}},
                        json{{"light", {{"color", std::string(4000, 'c')}}}},
                        json{{"image", {{"width", big}}}}};
  for (const json& document : cases) {
    const Error e = thrown_by([&] { scene_from_json(document, "big.json"); });
    EXPECT_EQ(e.code(), ExitCode::input);
    const std::string message = e.what();
    EXPECT_LT(message.size(), 300u) << message.substr(0, 300);
    EXPECT_EQ(message.rfind("big.json: ", 0), 0u) << message.substr(0, 300);
  }
  const Error name = thrown_by([&] { scene_from_json(json{{"name", big}}, "big.json"); });
  EXPECT_STREQ(name.what(), "big.json: name: 100000 bytes; the limit is 200");
}

TEST(SceneFile, HugeFilesFifosAndDevicesAreRefusedBeforeReading) {
  const fs::path dir = test_dir("bounded");
  const fs::path big = write_text(dir / "big.json", "{\"name\": \"" + std::string(kMaxSceneFileBytes, 'n') + "\"}");
  Error e = thrown_by([&] { load_scene(big); });
  EXPECT_EQ(e.code(), ExitCode::input);
  EXPECT_EQ(std::string(e.what()), big.string() + ": cannot read the scene: " +
                                       std::to_string(fs::file_size(big)) + " bytes; the limit is 1 MiB");
  const fs::path fifo = dir / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  e = thrown_by([&] { load_scene(fifo); });  // no writer: a blocking open would hang here
  EXPECT_EQ(std::string(e.what()), fifo.string() + ": cannot read the scene: not a regular file");
  e = thrown_by([&] { load_scene("/dev/zero"); });
  EXPECT_EQ(std::string(e.what()), "/dev/zero: cannot read the scene: not a regular file");
}

// nlohmann's parse error quotes the token it read, here a 500 KB string.
TEST(SceneFile, ParseErrorsQuoteAShortPrefix) {
  const fs::path dir = test_dir("parse_error");
  const fs::path file = write_text(dir / "token.json", "{\"name\": \"" + std::string(500000, 'n') + "\u0001\"}");
  const Error e = thrown_by([&] { load_scene(file); });
  const std::string message = e.what();
  EXPECT_EQ(message.rfind(file.string() + ": invalid JSON: [json.exception.parse_error", 0), 0u) << message;
  EXPECT_LT(message.size(), file.string().size() + 250) << message.size();
}

TEST(SceneFile, OverridesSetValues) {
  const fs::path file = write_text(test_dir("overrides_set") / "base.json",
                                   R"({"image": {"width": 100}, "light": {"color": "White"}})");
  const Scene s = load_scene(file, {parse_override("image.width=320"), parse_override("light.color=Red"),
                                    parse_override("name=My scene"), parse_override("textures.bump_scale=-1"),
                                    parse_override("image.width=400")});
  EXPECT_EQ(s.width, 400);  // in order: the last one wins
  EXPECT_EQ(s.light.color_name, "Red");
  EXPECT_EQ(s.light.color, glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ(s.name, "My scene");  // not JSON: a plain string
  EXPECT_EQ(s.bump_scale, -1.0);
}

TEST(SceneFile, OverridesCreateNestedObjects) {
  const Scene s =
      default_scene({parse_override("camera.eye.angle=30"), parse_override("light.circle.height=1")});
  expect_vec_near(s.camera.eye, {2.5, 0.0, 5.0 * std::sqrt(3.0) / 2.0});
  expect_vec_near(s.light.position, {3.5 * std::sqrt(3.0) / 2.0, 1.0, 1.75});
  // A non-object on the way is replaced: the array eye becomes the cylinder form.
  const fs::path file = write_text(test_dir("overrides_nested") / "eye.json",
                                   R"({"camera": {"eye": [0, 0, 7]}, "light": {"position": [0, 1, 0]}})");
  const Scene t =
      load_scene(file, {parse_override("camera.eye.radius=2"), parse_override("light.position=null"),
                        parse_override("light.circle.angle=0")});
  expect_vec_near(t.camera.eye, {0.0, 0.0, 2.0});
  expect_vec_near(t.light.position, {0.0, 0.0, 3.5});  // null removed the position
}

TEST(SceneFile, OverrideErrorsNameTheKey) {
  Error e = thrown_by([] { default_scene({parse_override("image.width=abc")}); });
  EXPECT_EQ(e.code(), ExitCode::input);
  EXPECT_STREQ(e.what(), "(default scene): image.width: expected an integer, got string \"abc\"");
  e = thrown_by([] { default_scene({parse_override("camera.zoom=2")}); });
  EXPECT_EQ(e.code(), ExitCode::input);
  EXPECT_NE(std::string(e.what()).find("camera.zoom: unknown key"), std::string::npos) << e.what();
  e = thrown_by([] { default_scene({parse_override("light.color=Purple")}); });
  EXPECT_NE(std::string(e.what()).find("light.color: unknown light colour 'Purple'"), std::string::npos);
}

// Found by tests/fuzz/fuzz_scene_file: an override's bytes that are not UTF-8
// became a JSON string whose dump() in the error message threw (exit 70).
TEST(SceneFile, OverridesThatAreNotUtf8AreUsageErrors) {
  const Error e = thrown_by([] { parse_override("camera=a\x93" "b"); });
  EXPECT_EQ(e.code(), ExitCode::usage);
  EXPECT_STREQ(e.what(), "--set \"camera=a\xEF\xBF\xBD" "b\": not valid UTF-8");
  json document = {{"camera", "a\x93" "b"}};  // built in code: the parser never sees it
  const Error wrong_type = thrown_by([&] { scene_from_json(document, "bytes.json"); });
  EXPECT_EQ(wrong_type.code(), ExitCode::input);
  EXPECT_STREQ(wrong_type.what(), "bytes.json: camera: expected an object, got string \"a\xEF\xBF\xBD" "b\"");
}

TEST(SceneFile, ParseOverrideSplitsAtTheFirstEquals) {
  const SceneOverride o = parse_override("a.b=c=d");
  EXPECT_EQ(o.key_path, "a.b");
  EXPECT_EQ(o.value, "c=d");
  EXPECT_EQ(parse_override("name=").value, "");
  for (const char* bad : {"noequals", "=5", "a..b=1", "a.=1", ".a=1", ""}) {
    const Error e = thrown_by([&] { parse_override(bad); });
    EXPECT_EQ(e.code(), ExitCode::usage) << bad;
    EXPECT_EQ(std::string(e.what()), "--set '" + std::string(bad) + "': expected key.path=value");
  }
}

TEST(SceneFile, TaskScenesLoadWithTheirShaders) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(SHEEN_SOURCE_DIR) / "scenes" / "tasks"))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 10u);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Scene s = load_scene(files[i]);
    const std::string stem = files[i].stem().string();
    EXPECT_EQ(stem.substr(0, 2), (i < 10 ? "0" : "") + std::to_string(i));
    EXPECT_EQ(s.name, stem);
    EXPECT_EQ(s.fragment_shader, stem + ".frag");
    EXPECT_EQ(s.vertex_shader, "torus.vert");
    EXPECT_EQ(s.light.color_name, "Yellow white");
    EXPECT_EQ(s.width, i <= 6 ? 480 : 640) << stem;
    EXPECT_EQ(s.height, i <= 6 ? 326 : 480) << stem;
  }
  const Scene gold = load_scene(files[6]);
  EXPECT_EQ(gold.material.name, "Gold");
  EXPECT_EQ(gold.environment, "Foggy desert");
  expect_vec_near(gold.camera.eye,
                  {5.0 * std::sin(glm::radians(-35.0)), 0.4, 5.0 * std::cos(glm::radians(-35.0))});
  EXPECT_EQ(load_scene(files[4]).material.name, "Green rubber");
}

TEST(SceneFile, MaterialTableHas25EntriesInOrder) {
  const auto materials = all_materials();
  ASSERT_EQ(materials.size(), 25u);
  EXPECT_EQ(materials.front().name, "Matte white");
  EXPECT_EQ(materials[11].name, "Gold");
  EXPECT_EQ(materials.back().name, "Yellow rubber");
  expect_same_material(Scene{}.material, *find_material("Matte white"));

  const Material gold = *find_material("gold");
  EXPECT_EQ(gold.name, "Gold");
  EXPECT_EQ(gold.ambient, glm::dvec3(0.24725, 0.1995, 0.0745));
  EXPECT_EQ(gold.diffuse, glm::dvec3(0.75164, 0.60648, 0.22648));
  EXPECT_EQ(gold.specular, glm::dvec3(0.628281, 0.555802, 0.366065));
  EXPECT_EQ(gold.shininess, 0.4 * 128);

  const Material rubber = *find_material("Green rubber");
  EXPECT_EQ(rubber.ambient, glm::dvec3(0.0, 0.05, 0.0));
  EXPECT_EQ(rubber.diffuse, glm::dvec3(0.4, 0.5, 0.4));
  EXPECT_EQ(rubber.specular, glm::dvec3(0.04, 0.7, 0.04));
  EXPECT_EQ(rubber.shininess, 10.0);
  EXPECT_FALSE(find_material("Gold ").has_value());
}

TEST(SceneFile, LightColourTable) {
  EXPECT_EQ(find_light_color("yellow WHITE"), glm::dvec3(1.0, 1.0, 0.8));
  EXPECT_EQ(find_light_color("Bright white"), glm::dvec3(1.8));
  EXPECT_EQ(find_light_color("Blue"), glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(find_light_color("Yellow"), glm::dvec3(1.0, 1.0, 0.0));
  EXPECT_FALSE(find_light_color("Purple").has_value());
}

}  // namespace
}  // namespace sheen

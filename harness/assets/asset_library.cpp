#include "assets/asset_library.h"

#include <fmt/format.h>

#include <array>
#include <vector>

#include "assets/builtin_cube_cache.h"
#include "assets/course_assets.h"
#include "assets/mip_chain.h"
#include "assets/normal_map.h"
#include "assets/procedural.h"
#include "image/image_io.h"
#include "util/error.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 3> kImageExtensions = {".tga", ".png", ".jpg"};

// Where a reference leads: a built-in, or the file(s) to load.
struct Resolved {
  std::string key;            // cache key: kind and identity
  std::string builtin;        // a built-in name, or empty
  std::vector<fs::path> files;  // one image, or six cube faces in GL order
};

std::string kind_label(AssetKind kind) {
  switch (kind) {
    case AssetKind::decal: return "decal";
    case AssetKind::height_map: return "height map";
    default: return "cube map";
  }
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::optional<fs::path> with_any_extension(const std::string& stem) {
  for (const char* ext : kImageExtensions) {
    fs::path p = stem + ext;
    if (fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

// A cube map is PREFIX_xpos.* ... PREFIX_zneg.*, or a folder of xpos.* ...
std::optional<std::vector<fs::path>> find_cube_faces(const fs::path& p) {
  const std::string stem = fs::is_directory(p) ? (p / "").string() : p.string() + "_";
  std::vector<fs::path> faces;
  for (const char* face : kCubeFaceNames) {
    auto file = with_any_extension(stem + face);
    if (!file) return std::nullopt;
    faces.push_back(*file);
  }
  return faces;
}

std::optional<std::vector<fs::path>> find_files(AssetKind kind, const fs::path& p) {
  if (kind == AssetKind::cube_map) return find_cube_faces(p);
  if (fs::is_regular_file(p)) return std::vector<fs::path>{p};
  return std::nullopt;
}

std::string describe_candidate(AssetKind kind, const fs::path& p) {
  return kind == AssetKind::cube_map ? p.string() + "_xpos.tga ..." : p.string();
}

Resolved from_builtin(AssetKind kind, std::string_view name) {
  return {kind_label(kind) + ":builtin:" + std::string(name), std::string(name), {}};
}

// Keyed by the canonical paths, so two spellings of one file share an entry.
Resolved from_files(AssetKind kind, std::vector<fs::path> files) {
  std::string key = kind_label(kind) + ":file";
  for (const auto& f : files) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(f), ec);
    key += ":" + (ec ? f.string() : canonical.string());
  }
  return {key, "", std::move(files)};
}

// The first candidate that exists, else nullopt with the candidates in tried.
std::optional<Resolved> first_existing(AssetKind kind, const std::vector<fs::path>& candidates,
                                       std::vector<std::string>& tried) {
  for (const auto& c : candidates) {
    if (auto files = find_files(kind, c)) return from_files(kind, std::move(*files));
    tried.push_back(describe_candidate(kind, c));
  }
  return std::nullopt;
}

// With --assets DIR, a course name must be the course's file: DIR/tga/FILE
// (DIR is the course data folder) or DIR/FILE (DIR is its tga folder).
Resolved resolve_course(AssetKind kind, const std::string& ref, const CourseAsset& course,
                        const fs::path& dir) {
  std::vector<std::string> tried;
  if (auto r = first_existing(kind, {dir / "tga" / course.file, dir / course.file}, tried)) return *r;
  throw Error(ExitCode::input, "asset '" + ref + "': the course " + kind_label(kind) +
                                   " is not in --assets " + dir.string() + " (tried " + joined(tried) + ")");
}

std::vector<fs::path> path_candidates(const std::string& ref, const fs::path& base_dir,
                                      const AssetOptions& options) {
  const fs::path p(ref);
  if (p.is_absolute()) return {p};
  std::vector<fs::path> out = {base_dir / p};
  if (options.assets_dir) out.push_back(*options.assets_dir / p);
  return out;
}

// The resolution order of asset_library.h; a course name with --assets
// comes first so that the course's own file beats its stand-in.
Resolved resolve(AssetKind kind, const std::string& ref, const fs::path& base_dir,
                 const AssetOptions& options) {
  const CourseAsset* course = find_course_asset(kind, ref);
  if (course && options.assets_dir) return resolve_course(kind, ref, *course, *options.assets_dir);
  if (const BuiltinAsset* b = find_builtin_asset(kind, ref)) return from_builtin(kind, b->name);
  if (course && !course->stand_in.empty()) return from_builtin(kind, course->stand_in);
  if (course) {
    throw Error(ExitCode::input,
                "asset '" + ref + "' is a course image with no built-in stand-in; pass --assets DIR");
  }
  std::vector<std::string> tried;
  if (auto r = first_existing(kind, path_candidates(ref, base_dir, options), tried)) return *r;
  throw Error(ExitCode::input, "asset '" + ref + "': no built-in or course " + kind_label(kind) +
                                   " of that name and no such file (tried " + joined(tried) + ")");
}

Image8 load_decal(const Resolved& r) {
  if (!r.builtin.empty()) return make_builtin_decal(r.builtin);
  return read_image8(r.files[0], 4);
}

// Channel 0: the grey of a grey image, the red of an RGB one (the course's
// palette TGAs load as RGB with R = G = B).
Image8 load_height_map(const Resolved& r) {
  if (!r.builtin.empty()) return make_builtin_height_map(r.builtin);
  Image8 image = read_image8(r.files[0], 0);
  return image.channels == 1 ? image : keep_channels(image, 1);
}

CubeFaces load_cube_map(const Resolved& r, const AssetOptions& options) {
  if (!r.builtin.empty())
    return options.builtin_cache_dir ? builtin_cube_map_cached(r.builtin, *options.builtin_cache_dir)
                                     : make_builtin_cube_map(r.builtin);
  CubeFaces faces;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    faces[i] = read_image8(r.files[i], 4);
    if (faces[i].width != faces[i].height || faces[i].width != faces[0].width) {
      throw Error(ExitCode::input,
                  fmt::format("{}: cube face is {}x{}; all six must be square and the size of {} ({}x{})",
                              r.files[i].string(), faces[i].width, faces[i].height, r.files[0].string(),
                              faces[0].width, faces[0].height));
    }
  }
  return faces;
}

// The cached value under key, made (and counted as `cost` builds) on a miss.
template <class Map, class Make>
const typename Map::mapped_type& cached(Map& map, const std::string& key, int& builds, int cost,
                                        Make make) {
  if (auto it = map.find(key); it != map.end()) return it->second;
  auto value = make();
  builds += cost;
  return map.emplace(key, std::move(value)).first->second;
}

}  // namespace

AssetLibrary::AssetLibrary(AssetOptions options) : options_(std::move(options)) {}

const Image8& AssetLibrary::decal(const std::string& ref, const fs::path& base_dir) {
  std::lock_guard lock(mutex_);
  const Resolved r = resolve(AssetKind::decal, ref, base_dir, options_);
  return cached(images_, r.key, builds_, 1, [&] { return load_decal(r); });
}

const Image8& AssetLibrary::height_map(const std::string& ref, const fs::path& base_dir) {
  std::lock_guard lock(mutex_);
  const Resolved r = resolve(AssetKind::height_map, ref, base_dir, options_);
  return cached(images_, r.key, builds_, 1, [&] { return load_height_map(r); });
}

const CubeFaces& AssetLibrary::cube_map(const std::string& ref, const fs::path& base_dir) {
  std::lock_guard lock(mutex_);
  const Resolved r = resolve(AssetKind::cube_map, ref, base_dir, options_);
  return cached(cubes_, r.key, builds_, 6, [&] { return load_cube_map(r, options_); });
}

const MipChain& AssetLibrary::decal_mips(const std::string& ref, const fs::path& base_dir) {
  std::lock_guard lock(mutex_);
  const Resolved r = resolve(AssetKind::decal, ref, base_dir, options_);
  return cached(mips_, r.key, builds_, 1, [&] {
    return build_mip_chain(cached(images_, r.key, builds_, 1, [&] { return load_decal(r); }));
  });
}

// Keyed by the scale as the float the normal map is computed with.
const MipChain& AssetLibrary::normal_map_mips(const std::string& ref, double bump_scale,
                                              const fs::path& base_dir) {
  std::lock_guard lock(mutex_);
  const Resolved r = resolve(AssetKind::height_map, ref, base_dir, options_);
  const float scale = static_cast<float>(bump_scale);
  const std::string key = fmt::format("{}|normal scale {}", r.key, scale);
  return cached(mips_, key, builds_, 2, [&] {  // the normal map and its chain
    const Image8& height = cached(images_, r.key, builds_, 1, [&] { return load_height_map(r); });
    return build_mip_chain(height_to_normal_map(height, scale));
  });
}

const CubeMips& AssetLibrary::cube_mips(const std::string& ref, const fs::path& base_dir) {
  std::lock_guard lock(mutex_);
  const Resolved r = resolve(AssetKind::cube_map, ref, base_dir, options_);
  return cached(cube_mips_, r.key, builds_, 6, [&] {
    const CubeFaces& faces = cached(cubes_, r.key, builds_, 6, [&] { return load_cube_map(r, options_); });
    CubeMips mips;
    for (std::size_t i = 0; i < faces.size(); ++i) mips[i] = build_mip_chain(faces[i]);
    return mips;
  });
}

}  // namespace sheen

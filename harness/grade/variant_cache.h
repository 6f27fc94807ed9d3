#pragma once
// Goldens of the accepted variants (docs/grading.md, "Accepted variants"),
// rendered on demand by the CPU reference instead of committed: hundreds of
// combinations per task would cost about 100 MB in golden/. Each is kept in
// memory for the process and, when a folder is given, on disk as a golden
// set (image, envelope, sidecar; golden_store.h), reused while its sidecar's
// scene_hash, assets_hash, twin_version, sheen_binary (the renderer's size
// and modification time), variant and size match and its image and envelope
// hashes hold. Each file is written atomically (renamed into place), so
// concurrent readers and writers are safe: a reader that sees files of two
// writers finds a hash that does not hold and renders the entry itself:
//   DIR/<scene name>/<fnv1a64 of the variant name>.png|.exr, .envelope.png, .json
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "assets/asset_library.h"
#include "cpu/twins/twin.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

// One grading scene as the cache needs it.
struct VariantScene {
  std::filesystem::path file;  // the scene file (its bytes are hashed)
  Scene scene;
  int task = 0;
};

// The asset options of a grading whose variant cache is `dir`: built-in
// cube maps kept in DIR/builtin-assets (assets/builtin_cube_cache.h) too.
AssetOptions grading_asset_options(const std::filesystem::path& dir);

class VariantCache {
 public:
  // dir "": memory only.
  VariantCache(std::filesystem::path dir, AssetLibrary& assets);

  // The variant's picture in stored form (golden_store.h's stored_form).
  const ImageF& image(const VariantScene& scene, const cpu::TwinVariant& variant);
  // Its tolerance envelope in stored form (three more renders, once).
  const ImageF& envelope(const VariantScene& scene, const cpu::TwinVariant& variant);

  int renders() const { return renders_; }    // CPU renders made by this object
  int disk_hits() const { return disk_hits_; }  // entries read back from dir

 private:
  struct Entry {
    ImageF exact;     // the raw render (the envelope's V0), empty when read from disk
    ImageF image;     // stored form
    ImageF envelope;  // stored form, empty until asked for
  };
  Entry& entry(const VariantScene& scene, const cpu::TwinVariant& variant);
  struct SceneKey {
    std::string scene_hash;   // the scene file's bytes
    std::string assets_hash;  // its textures and maps
  };
  bool load(const VariantScene& scene, const std::string& name, bool need_envelope, Entry& e);
  void store(const VariantScene& scene, const std::string& name, const Entry& e);
  const SceneKey& scene_key(const VariantScene& scene);
  // What an entry on disk must match to be reused.
  nlohmann::json entry_key(const VariantScene& scene, const std::string& name);

  std::filesystem::path dir_;
  AssetLibrary& assets_;
  std::map<std::string, Entry> entries_;              // scene name + '\n' + variant name
  std::map<std::string, SceneKey> scene_keys_;        // scene name -> its keys
  int renders_ = 0;
  int disk_hits_ = 0;
};

}  // namespace sheen

#pragma once
// Reading and writing one golden: the image and its sidecar.
#include <optional>
#include <string>

#include "golden/golden_paths.h"
#include "image/image_buf.h"
#include "scene/scene.h"

namespace sheen {

// A render as its golden file holds it and reads back: RGB (alpha is not
// visible in the course harness), PNG scenes quantised to k/255 exactly as
// write_png + read_image give them back; EXR scenes keep their floats.
ImageF stored_form(const ImageF& render, OutputFormat format);

struct StoredGolden {
  std::optional<ImageF> image;               // absent: no golden image yet
  std::optional<std::string> sidecar_text;  // absent: no sidecar
};
// Missing files are absent; an unreadable image throws Error(input).
StoredGolden read_golden(const GoldenPaths& paths);

// Replaces image and sidecar: both are written to temporary names, the image
// is renamed first and the sidecar last (util/atomic_file.h), so a failure
// before the renames leaves the old pair untouched and no temporary file; the
// sidecar's image_hash ties the pair (`--verify` names a torn one).
// Error(output) if the folder cannot be made or a file cannot be written.
void write_golden(const GoldenPaths& paths, const ImageF& stored, const std::string& sidecar_text);

bool same_pixels(const ImageF& a, const ImageF& b);

}  // namespace sheen

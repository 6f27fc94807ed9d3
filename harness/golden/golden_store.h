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

// A tolerance envelope (cpu/tolerance_envelope.h) as its 8-bit grey PNG
// holds it and reads back: one channel, k/255 with k = ceil(E * 255)
// clamped to 255, so the stored envelope never undercuts E. E * 255 is
// lowered by 1e-4 first: float k/255 differences times 255 come out a hair
// above k, and ceil must give k for them, not k + 1.
ImageF stored_envelope(const ImageF& envelope);

struct StoredGolden {
  std::optional<ImageF> image;               // absent: no golden image yet
  std::optional<std::string> sidecar_text;  // absent: no sidecar
  std::optional<ImageF> envelope;            // absent: no envelope file (one channel, k/255)
};
// Missing files are absent; an unreadable image or envelope throws Error(input).
StoredGolden read_golden(const GoldenPaths& paths);

// Replaces envelope (when given: the stored_envelope form), image and
// sidecar: all are written to temporary names and renamed envelope, image,
// sidecar last (util/atomic_file.h), so a failure before the renames leaves
// the old set untouched and no temporary file; the sidecar's image_hash and
// envelope_hash tie the set (`--verify` names a torn one).
// Error(output) if the folder cannot be made or a file cannot be written.
void write_golden(const GoldenPaths& paths, const ImageF& stored, const std::string& sidecar_text,
                  const ImageF* envelope = nullptr);

bool same_pixels(const ImageF& a, const ImageF& b);

}  // namespace sheen

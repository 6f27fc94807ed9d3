#pragma once
// Every size limit on sheen's inputs, in one place (docs/reliability.md,
// "Limits", gives the memory they bound on a 2-core, 24 GiB machine). Each
// is checked before anything is allocated for the input it bounds.
#include <cstddef>
#include <cstdint>
#include <string>

namespace sheen {

// Images: one set of limits for image files (checked from the header, before
// any pixel is allocated) and for scenes (checked when the scene is read,
// before rendering), so that every image sheen writes can be read back.
// Width and height: at most 8192 (every GL 4.5 driver's renderbuffers reach it).
inline constexpr int kMaxImageSide = 8192;
// Pixels: 2^25 = 33 554 432, e.g. 8192 x 4096 or 7680 x 4320 (8K UHD).
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 25;
// A scene's pixels x MSAA samples: 2^26, e.g. 4096 x 4096 at 4 samples (llvmpipe's most).
inline constexpr std::int64_t kMaxImageSamples = std::int64_t{1} << 26;
// An image file: 16 bytes (float RGBA) per allowed pixel plus 1 MiB of
// headers and tables, 513 MiB.
inline constexpr std::uintmax_t kMaxImageFileBytes =
    16 * static_cast<std::uintmax_t>(kMaxImagePixels) + (std::uintmax_t{1} << 20);

// A shader file, for the grader (docs/grading.md) and every other command.
inline constexpr std::uintmax_t kMaxShaderBytes = std::uintmax_t{1} << 20;  // 1 MiB

// A scene file; a string in it (shader, texture) at most PATH_MAX; `name`,
// which becomes NAME.png and NAME.png.json beside a temporary name holding
// both, within NAME_MAX (255).
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{1} << 20;  // 1 MiB
inline constexpr std::size_t kMaxSceneTextBytes = 4096;
inline constexpr std::size_t kMaxSceneNameBytes = 200;

// "" when width x height is within kMaxImageSide and kMaxImagePixels, else
// what is wrong, naming the limit ("20000 x 20000 pixels: wider than the
// limit of 8192"). 64-bit: a file's header fields may hold anything.
std::string image_size_problem(std::int64_t width, std::int64_t height);

}  // namespace sheen

#pragma once
// A private scratch folder for one fuzzer process: the harnesses hand the
// library paths (it reads files, not buffers), so each input is written to a
// file here first. Under $TMPDIR (the ctest runner points it into the build
// tree), removed at exit.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace sheen::fuzz {

// The folder, made on first use.
const std::filesystem::path& scratch_dir();

// Writes `size` bytes to scratch_dir() / name and returns the path.
std::filesystem::path write_scratch_file(std::string_view name, const std::uint8_t* data, std::size_t size);

// Removes everything in scratch_dir() (files a run wrote, e.g. --mask).
void clear_scratch_dir();

}  // namespace sheen::fuzz

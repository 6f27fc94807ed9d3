#pragma once
// Output folders (goldens, check and grade outputs, caches).
#include <filesystem>

namespace sheen {

// create_directories; Error(ExitCode::output) naming the folder if it cannot
// be made (e.g. a file is in the way).
void make_output_dir(const std::filesystem::path& dir);

}  // namespace sheen

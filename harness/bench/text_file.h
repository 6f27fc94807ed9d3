#pragma once
// A text output of `sheen bench` (CSV, Markdown, gnuplot script), written
// through write_file_atomic.
#include <filesystem>
#include <string>

namespace sheen {

void write_text_file(const std::filesystem::path& file, const std::string& text);  // Error(output)

}  // namespace sheen

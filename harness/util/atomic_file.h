#pragma once
// Outputs are never half-written: write to a temporary file beside the target,
// then rename(2) over it, which POSIX makes atomic within one file system.
#include <filesystem>
#include <functional>
#include <string>

namespace sheen {

// Calls write(tmp_path) and renames tmp_path to target on success. On any
// exception the temporary file is removed and the exception propagates;
// target is untouched. Throws Error(ExitCode::output) if the rename fails.
void write_file_atomic(const std::filesystem::path& target,
                       const std::function<void(const std::filesystem::path& tmp)>& write);

// write_file_atomic for a text (JSON, CSV, Markdown, HTML, a script):
// Error(ExitCode::output) naming the file if it cannot be written.
void write_text_file(const std::filesystem::path& target, const std::string& text);

}  // namespace sheen

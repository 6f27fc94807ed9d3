#include "bench/text_file.h"

#include <fmt/format.h>

#include <fstream>

#include "util/atomic_file.h"
#include "util/error.h"

namespace sheen {

void write_text_file(const std::filesystem::path& file, const std::string& text) {
  write_file_atomic(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw Error(ExitCode::output, fmt::format("{}: cannot write", file.string()));
  });
}

}  // namespace sheen

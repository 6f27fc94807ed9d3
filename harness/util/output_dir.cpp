#include "util/output_dir.h"

#include "util/error.h"

namespace sheen {

void make_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Error(ExitCode::output, dir.string() + ": cannot create directory" + (ec ? ": " + ec.message() : ""));
}

}  // namespace sheen

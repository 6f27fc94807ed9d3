#include "util/data_dir.h"

#include <array>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include "util/error.h"

namespace sheen {
namespace fs = std::filesystem;

namespace {

// A relative name no data path can begin with by accident; it appears only in
// defaults when no data folder was found.
constexpr std::string_view kNoDataDir = "(no sheen data folder)";

constexpr std::array<std::string_view, 4> kDataFolders = {"glsl", "scenes", "golden", "rubric"};

// "" if `dir` holds every data folder, else why not.
std::string refusal(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "no such folder";
  for (const auto& name : kDataFolders)
    if (!fs::is_directory(dir / name, ec)) return "no " + std::string(name) + "/";
  return "";
}

// The folder the build's marker next to `exe` names (relative to the marker),
// or empty if there is no marker.
fs::path marker_dir(const fs::path& exe) {
  std::ifstream in(exe.parent_path() / kDataDirMarker);
  std::string line;
  if (!in || !std::getline(in, line) || line.empty()) return {};
  fs::path dir = (exe.parent_path() / line).lexically_normal();
  return dir.has_filename() ? dir : dir.parent_path();  // "build/.." is "src/": no trailing '/'
}

}  // namespace

DataDirLookup find_data_dir(const fs::path& exe, const char* env_dir) {
  DataDirLookup lookup;
  if (env_dir != nullptr && *env_dir != '\0') {
    const std::string why = refusal(env_dir);
    if (why.empty()) lookup.dir = env_dir;
    else lookup.not_found = "SHEEN_DATA_DIR=" + std::string(env_dir) + ": not a sheen data folder (" + why + ")";
    return lookup;
  }
  if (exe.empty()) {
    lookup.not_found = "no sheen data folder: /proc/self/exe unreadable and SHEEN_DATA_DIR unset";
    return lookup;
  }
  std::string tried;
  const fs::path marked = marker_dir(exe);
  const fs::path candidates[] = {marked, exe.parent_path().parent_path() / "share" / "sheen"};
  for (const auto& dir : candidates) {
    if (dir.empty()) continue;
    const std::string why = refusal(dir);
    if (why.empty()) return {dir, ""};
    tried += ", " + dir.string() + " (" + why + ")";
  }
  lookup.not_found = "no sheen data folder (glsl/, scenes/, golden/, rubric/) for " + exe.string() +
                     ": SHEEN_DATA_DIR unset" + (marked.empty() ? ", no build marker" : "") + tried +
                     "; install sheen or set SHEEN_DATA_DIR (docs/install.md)";
  return lookup;
}

const DataDirLookup& data_dir() {
  static const DataDirLookup lookup = [] {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return find_data_dir(ec ? fs::path() : exe, std::getenv("SHEEN_DATA_DIR"));
  }();
  return lookup;
}

fs::path data_path(std::string_view relative) {
  const DataDirLookup& lookup = data_dir();
  return (lookup.dir.empty() ? fs::path(kNoDataDir) : lookup.dir) / relative;
}

void require_data_found(const fs::path& p) {
  if (!p.empty() && *p.begin() == kNoDataDir) throw Error(ExitCode::input, data_dir().not_found);
}

}  // namespace sheen

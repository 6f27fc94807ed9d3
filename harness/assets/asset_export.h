#pragma once
// `sheen assets --out DIR`: every built-in asset as PNG, so that it can be
// inspected, or edited and passed back as a file path.
#include <filesystem>

namespace sheen {

// Writes DIR/NAME_decal.png (RGBA), DIR/NAME_height.png (grey) and
// DIR/NAME_xpos.png ... NAME_zneg.png (RGBA, GL face order) for every
// built-in; creates DIR. Throws Error(ExitCode::output) if it cannot.
void export_builtin_assets(const std::filesystem::path& out_dir);

}  // namespace sheen

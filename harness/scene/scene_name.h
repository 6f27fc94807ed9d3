#pragma once
// A scene's name becomes a file name: `render -o DIR` writes DIR/NAME.png and
// its sidecar, the grader saves NAME.render.png, the variant cache makes a
// folder NAME/. So a name must be one path component that stays in its folder.
#include <string>

#include "util/input_limits.h"  // kMaxSceneNameBytes

namespace sheen {

// Error(ExitCode::input) "LABEL: name "...": WHY" unless `name` is a file
// name that cannot leave its folder: not empty, not "." or "..", no '/' (the
// one byte besides NUL that POSIX forbids in a file name), no control
// character (a NUL ends the name; others garble messages and listings), at
// most kMaxSceneNameBytes. Refused, not rewritten: a sanitised name would
// write a file the scene's author did not ask for.
void require_safe_scene_name(const std::string& name, const std::string& label);

}  // namespace sheen

#pragma once
// The source tree this binary was built from: the default folder of glsl/,
// scenes/ and golden/. Defined in one translation unit (source_dir.cpp), so the
// path is on one compile line only and every other object is independent of
// where the tree was checked out.
namespace sheen {
extern const char* const kSourceDir;
}

#include "util/source_dir.h"

namespace sheen {
const char* const kSourceDir = SHEEN_SOURCE_DIR;
}

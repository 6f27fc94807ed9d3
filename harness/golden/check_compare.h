#pragma once
// The comparison `sheen check` makes of a GPU render with its golden, for
// every command that must judge renders exactly as check does (check itself,
// sheen mutate): the scene's tolerances over RGB, under the golden's
// tolerance envelope when it has one (docs/tolerances.md).
#include "compare/compare.h"
#include "golden/golden_store.h"

namespace sheen {

// The envelope check judges with: the golden's, unless there is none or
// ignore_envelope (--no-envelope); null then.
const ImageF* check_envelope(const StoredGolden& golden, bool ignore_envelope);
// Whether a scene's verdict passes `sheen check`: a regression harness must
// not let a visible change through, so a WARN fails unless allow_warn
// (--allow-warn; docs/golden.md, "sheen check").
bool check_passes(Verdict verdict, bool allow_warn);
// golden.image must be present.
CompareResult compare_with_golden(const StoredGolden& golden, const ImageF& render, const Tolerances& tolerances,
                                  const ImageF* envelope);

}  // namespace sheen

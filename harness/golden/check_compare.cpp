#include "golden/check_compare.h"

namespace sheen {

const ImageF* check_envelope(const StoredGolden& golden, bool ignore_envelope) {
  // A golden without its envelope (made before envelopes) is judged without
  // one; `sheen golden --verify` reports the missing file.
  return golden.envelope && !ignore_envelope ? &*golden.envelope : nullptr;
}

bool check_passes(Verdict verdict, bool allow_warn) {
  return verdict == Verdict::pass || (allow_warn && verdict == Verdict::warn);
}

CompareResult compare_with_golden(const StoredGolden& golden, const ImageF& render, const Tolerances& tolerances,
                                  const ImageF* envelope) {
  return compare_images(*golden.image, render, tolerances, 3, 0, envelope);
}

}  // namespace sheen

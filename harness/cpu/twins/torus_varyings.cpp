#include "cpu/twins/torus_varyings.h"

namespace sheen::cpu {
namespace {

template <int N>
void put(const glm::vec<N, double>& v, double*& out) {
  for (int i = 0; i < N; ++i) *out++ = v[i];
}

}  // namespace

void store_varyings(const TorusVaryings& v, double* out) {
  put(v.normalMapTexCoord, out);
  put(v.lightDirection, out);
  put(v.halfAngle, out);
  put(v.eyeDirection, out);
  put(v.c0, out);
  put(v.c1, out);
  put(v.c2, out);
}

}  // namespace sheen::cpu

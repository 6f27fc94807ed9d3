#include "cpu/twins/torus_varyings.h"

namespace sheen::cpu {
namespace {

template <int N>
void put(const glm::vec<N, double>& v, double*& out) {
  for (int i = 0; i < N; ++i) *out++ = v[i];
}

template <int N>
glm::vec<N, double> take(const double*& in) {
  glm::vec<N, double> v;
  for (int i = 0; i < N; ++i) v[i] = *in++;
  return v;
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

TorusVaryings load_torus_varyings(const double* in) {
  TorusVaryings v;
  v.normalMapTexCoord = take<2>(in);
  v.lightDirection = take<3>(in);
  v.halfAngle = take<3>(in);
  v.eyeDirection = take<3>(in);
  v.c0 = take<3>(in);
  v.c1 = take<3>(in);
  v.c2 = take<3>(in);
  return v;
}

}  // namespace sheen::cpu

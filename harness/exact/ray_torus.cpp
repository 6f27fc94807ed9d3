#include "exact/ray_torus.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sheen::exact {
namespace {

// Steps before a ray is given up, and |g| (in units of R + r) accepted as a
// touch then: a ray that grazes the surface converges like a double root,
// |g| ~ 1 / steps^2 (docs/reference.md, "The exact renderer").
constexpr int kMaxSteps = 4000;
constexpr double kGrazeTolerance = 1e-6;

// One sheet in canonical units (R + r = 1): g(p) = |(rho - side R, z)| - r is
// the distance to the circle (side +1) or to its far point (side -1) minus r,
// so it is 1-Lipschitz and its zeros are the sheet: q_outer or q_inner = 0.
struct Sheet {
  double R, r, side;
  glm::dvec3 origin, dir;  // the ray, dir unit length
};

struct Sample {
  double g;      // g at the point
  double slope;  // dg / ds along the ray
};

Sample sample(const Sheet& s, double at) {
  const glm::dvec3 p = s.origin + at * s.dir;
  const double rho = std::hypot(p.x, p.y);
  const double e = rho - s.side * s.R;
  const double d = std::hypot(e, p.z);
  if (d == 0.0) return {-s.r, 0.0};
  // d rho / ds; rho is not differentiable on the axis, where any subgradient will do.
  const double drho = rho > 0.0 ? (p.x * s.dir.x + p.y * s.dir.y) / rho : 0.0;
  return {d - s.r, (e * drho + p.z * s.dir.z) / d};
}

bool crossed(const Sample& a, const Sample& b) { return b.g == 0.0 || std::signbit(a.g) != std::signbit(b.g); }

// A zero in [a, b], where g changes sign: Newton from the end nearer to zero,
// bisection whenever Newton leaves the bracket or fails to halve it.
double refine(const Sheet& s, double a, Sample fa, double b, Sample fb) {
  if (fb.g == 0.0) return b;
  double width = b - a;
  for (int i = 0; i < 100 && b - a > 4e-16 * std::max(1.0, std::abs(b)); ++i) {
    const bool from_a = std::abs(fa.g) < std::abs(fb.g);
    const Sample& f = from_a ? fa : fb;
    double m = (from_a ? a : b) - (f.slope != 0.0 ? f.g / f.slope : 0.0);
    if (!(m > a && m < b) || b - a > 0.5 * width) m = 0.5 * (a + b);
    width = b - a;
    const Sample fm = sample(s, m);
    if (fm.g == 0.0) return m;
    if (crossed(fa, fm)) {
      b = m;
      fb = fm;
    } else {
      a = m;
      fa = fm;
    }
  }
  return std::abs(fa.g) <= std::abs(fb.g) ? a : b;
}

// The first zero of g in [0, end]. Sphere tracing is safe (|g(a)| bounds the
// distance to the nearest zero, from outside or inside); a Newton step is taken
// instead when it goes further and is certified: either g changes sign (bracket,
// then refine) or b - a <= |g(a)| + |g(b)| (the two zero-free intervals overlap).
std::optional<double> first_zero(const Sheet& s, double end) {
  const double tolerance = std::max(1e-12 * s.r, 1e-15);
  double a = 0.0;
  Sample fa = sample(s, a);
  for (int i = 0; i < kMaxSteps; ++i) {
    if (std::abs(fa.g) <= tolerance) return a;
    const double safe = a + std::abs(fa.g);
    if (safe > end) return std::nullopt;
    double b = safe;
    if (fa.g * fa.slope < 0.0) b = std::min(std::max(safe, a - fa.g / fa.slope), end);
    Sample fb = sample(s, b);
    if (b > safe && !crossed(fa, fb) && b - a > std::abs(fa.g) + std::abs(fb.g)) {
      b = safe;
      fb = sample(s, b);
    }
    if (crossed(fa, fb)) return refine(s, a, fa, b, fb);
    a = b;
    fa = fb;
  }
  return std::abs(fa.g) <= kGrazeTolerance ? std::optional<double>(a) : std::nullopt;
}

// The part [s0, s1] of the unit-speed ray inside the bounding sphere |p| <= R + r
// and the slab |z| <= r; false if empty.
bool bound(const glm::dvec3& o, const glm::dvec3& u, double R, double r, double& s0, double& s1) {
  const double b = glm::dot(o, u);
  const glm::dvec3 closest = o - b * u;  // avoids the cancellation of b^2 - |o|^2
  const double disc = (R + r) * (R + r) - glm::dot(closest, closest);
  if (disc < 0.0) return false;
  const double half = std::sqrt(disc);
  s0 = std::max(s0, -b - half);
  s1 = std::min(s1, -b + half);
  if (u.z != 0.0) {
    const double z0 = (-r - o.z) / u.z, z1 = (r - o.z) / u.z;
    s0 = std::max(s0, std::min(z0, z1));
    s1 = std::min(s1, std::max(z0, z1));
  } else if (std::abs(o.z) > r) {
    return false;
  }
  return s0 <= s1;
}

double wrap01(double x) {
  const double w = x - std::floor(x);
  return w < 1.0 ? w : 0.0;
}

}  // namespace

std::optional<TorusHit> intersect_torus(const glm::dvec3& origin, const glm::dvec3& direction, double R, double r,
                                        double t_min, double t_max) {
  const double len = glm::length(direction);
  if (!(len > 0.0) || !std::isfinite(len) || !(R >= 0.0 && r >= 0.0 && R + r > 0.0)) return std::nullopt;
  const glm::dvec3 u = direction / len;
  double s0 = t_min * len, s1 = t_max * len;
  if (!bound(origin, u, R, r, s0, s1)) return std::nullopt;
  // Canonical units: start where the ray enters the bounds, scale R + r to 1,
  // so that every case (1e-4 or 1e4 radii, far from the origin) is one problem.
  const double scale = R + r;
  Sheet sheet{R / scale, r / scale, 1.0, (origin + s0 * u) / scale, u};
  const double end = (s1 - s0) / scale;
  std::optional<double> hit = first_zero(sheet, end);
  bool inner = false;
  if (r > R) {  // the lemon lies inside the outer sheet: only a nearer zero counts
    sheet.side = -1.0;
    const std::optional<double> lemon = first_zero(sheet, hit ? *hit : end);
    if (lemon && (!hit || *lemon < *hit)) {
      hit = lemon;
      inner = true;
    }
  }
  if (!hit) return std::nullopt;
  const double s = s0 + *hit * scale;
  if (!(s > t_min * len)) return std::nullopt;
  return TorusHit{s / len, origin + s * u, inner};
}

glm::dvec2 torus_parameters(const TorusHit& hit, double R) {
  const glm::dvec3& p = hit.point;
  const double rho = std::hypot(p.x, p.y);
  double phi = std::atan2(p.y, p.x);
  double theta = std::atan2(p.z, rho - R);
  if (hit.inner) {  // F(u, v) with R + r cos theta < 0 lands on the opposite meridian
    phi += std::numbers::pi;
    theta = std::atan2(p.z, -rho - R);
  }
  const double two_pi = 2.0 * std::numbers::pi;
  return {wrap01(phi / two_pi), wrap01(theta / two_pi)};
}

}  // namespace sheen::exact

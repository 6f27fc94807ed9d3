#include "gl/gl_timer.h"

namespace sheen {

GlTimer::GlTimer() {
  if (epoxy_gl_version() >= 33 || epoxy_has_gl_extension("GL_ARB_timer_query")) glGenQueries(1, &query_);
}

GlTimer::~GlTimer() {
  if (query_) glDeleteQueries(1, &query_);
}

// A query left active by an exception between begin and end (a GL error in
// a draw) is ended first: beginning an active query is GL_INVALID_OPERATION.
void GlTimer::begin() {
  if (!query_) return;
  end();
  glBeginQuery(GL_TIME_ELAPSED, query_);
  active_ = true;
}

void GlTimer::end() {
  if (!active_) return;
  glEndQuery(GL_TIME_ELAPSED);
  active_ = false;
}

std::optional<double> GlTimer::elapsed_ms() {
  if (!query_) return std::nullopt;
  GLuint64 ns = 0;
  glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
  return static_cast<double>(ns) / 1e6;
}

}  // namespace sheen

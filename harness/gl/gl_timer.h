#pragma once
// GPU time of a stretch of GL commands: a GL_TIME_ELAPSED query (GL 3.3 /
// ARB_timer_query; GL 4.5 compatibility spec, 4.3 "Time Queries"). Drivers
// without it report no time rather than a made-up one.
#include <epoxy/gl.h>

#include <optional>

namespace sheen {

class GlTimer {
 public:
  GlTimer();  // needs a current context
  ~GlTimer();
  GlTimer(const GlTimer&) = delete;
  GlTimer& operator=(const GlTimer&) = delete;

  bool available() const { return query_ != 0; }
  void begin();
  void end();
  // Waits for the result of the last begin/end; nullopt if not available.
  std::optional<double> elapsed_ms();

 private:
  GLuint query_ = 0;
  bool active_ = false;
};

}  // namespace sheen

#include "grade/interrupt.h"

#include <signal.h>

#include <array>
#include <atomic>

#include "util/error.h"

namespace sheen {
namespace {

// At most one child per grading thread (--jobs is at most 256).
constexpr std::size_t kSlots = 512;
std::array<std::atomic<pid_t>, kSlots> g_children{};
std::atomic<int> g_signal{0};
static_assert(std::atomic<pid_t>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler may only touch lock-free atomics");

void on_interrupt(int signal) {
  g_signal.store(signal);
  kill_running_children();
}

struct sigaction interrupt_action() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  return action;
}

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

// A signal the caller ignores stays ignored: the shell's way of keeping a
// background job (`sheen grade ... &` in a script) out of the terminal's
// Ctrl-C.
void handle_unless_ignored(int signal, struct sigaction& previous) {
  const struct sigaction action = interrupt_action();
  sigaction(signal, nullptr, &previous);
  if (previous.sa_handler != SIG_IGN) sigaction(signal, &action, nullptr);
}

}  // namespace

InterruptHandlers::InterruptHandlers() {
  g_signal.store(0);
  handle_unless_ignored(SIGINT, g_previous_int);
  handle_unless_ignored(SIGTERM, g_previous_term);
}

InterruptHandlers::~InterruptHandlers() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

int interrupt_signal() { return g_signal.load(); }

void kill_running_children() {
  for (auto& slot : g_children) {
    const pid_t group = slot.load();
    if (group > 0) kill(-group, SIGKILL);
  }
}

RunningChild::RunningChild(pid_t group) : slot_(-1) {
  for (std::size_t i = 0; i < kSlots && slot_ < 0; ++i) {
    pid_t empty = 0;
    if (g_children[i].compare_exchange_strong(empty, group)) slot_ = static_cast<int>(i);
  }
  if (slot_ < 0) {  // cannot happen under --jobs' maximum; never a grade from it
    kill(-group, SIGKILL);
    throw Error(ExitCode::no_context, "grade: more task children at once than the grader can track");
  }
  // After the store: a signal before it is seen here, one after it sees the slot.
  if (g_signal.load() != 0) kill(-group, SIGKILL);
}

RunningChild::~RunningChild() {
  if (slot_ >= 0) g_children[static_cast<std::size_t>(slot_)].store(0);
}

}  // namespace sheen

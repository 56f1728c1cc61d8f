#include "app/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace app {
namespace {

std::atomic<int> g_signal{0};
std::atomic<int> g_commits{0};
std::atomic<const char*> g_note{nullptr};

// async-signal-safe: write(2) and _exit(2) only
[[noreturn]] void stop(int sig, const char* what) {
  const char* name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
  const char* parts[] = {"\npilsim: interrupted by ", name, "; stopped, ", what, "\n"};
  for (const char* p : parts) {
    ssize_t n = write(STDERR_FILENO, p, std::strlen(p));
    (void)n;
  }
  _exit(128 + sig);
}

void on_signal(int sig) {
  g_signal.store(sig);
  if (g_commits.load() == 0) {
    const char* note = g_note.load();
    stop(sig, note ? note : "no output written");
  }
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() { return g_signal.load(); }

void set_interrupt_note(const char* note) { g_note.store(note); }

const char* interrupt_note_or(const char* fallback) {
  const char* n = g_note.load();
  return n ? n : fallback;
}

Commit::Commit() {
  g_commits.fetch_add(1);
  if (const int sig = g_signal.load()) {
    // a signal came: no new set of files begins; the thread still inside a Commit stops the
    // program when it comes out (or this one, when none is)
    if (g_commits.fetch_sub(1) == 1) stop(sig, interrupt_note_or("no output written"));
    for (;;) pause();
  }
}
Commit::~Commit() { g_commits.fetch_sub(1); }

void stop_if_interrupted(const char* what_was_written) {
  if (const int sig = g_signal.load()) stop(sig, what_was_written);
}

void stop_if_interrupted_and_no_commit(const char* what_was_written) {
  // while another thread is inside a Commit, that thread stops when it comes out
  if (g_commits.load() > 0) return;
  stop_if_interrupted(what_was_written);
}

}  // namespace app

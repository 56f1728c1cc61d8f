// SIGINT and SIGTERM: the program stops at once, says so on standard error and exits with
// 128 + the signal (130, 143). No output file is half-written: outputs are written only inside
// a Commit, which defers the signal until every file of the set is complete, or removes the
// temporary files when the signal came before the renames.
#pragma once

namespace app {

// installs the handlers (once, at the start of main)
void install_interrupt_handlers();

// what the stop message says was left (it must outlive the run; nullptr: "no output
// written"), e.g. a sweep's finished episode files, which --resume goes on from
void set_interrupt_note(const char* note);
// the note set, else `fallback`
const char* interrupt_note_or(const char* fallback);

// the signal received so far (0: none)
int interrupt_signal();

// while alive, a SIGINT or SIGTERM is only recorded; stop_if_interrupted() then ends the run
class Commit {
 public:
  Commit();
  ~Commit();
  Commit(const Commit&) = delete;
  Commit& operator=(const Commit&) = delete;
};

// exits with 128 + signal, saying so, if a signal came (call with no temporary file left)
void stop_if_interrupted(const char* what_was_written);
// the same for threads that write files of their own (a sweep's episodes): returns while
// another thread is inside a Commit, which then stops when it calls this in turn
void stop_if_interrupted_and_no_commit(const char* what_was_written);

}  // namespace app

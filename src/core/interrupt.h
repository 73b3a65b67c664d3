// interrupt.h — a clean stop on SIGINT and SIGTERM, promptly, in every phase.
//
// The signals are taken by a thread of their own (sigwait; every other thread has them
// blocked). The first one sets the flag; long work polls it (the renderer between tiles, the
// segmentation at its progress points) and throws `Interrupted`, so the stack unwinds through
// the writers' destructors, which remove their temporary files, and main exits with 128 + the
// signal (130, 143). Work that does not poll — a phase solve, a figure page being drawn, a
// blocking open — is ended by the same thread after a grace period (or at a second signal): it
// removes every temporary output still registered (core/atomic_file.h registers them) and
// exits with the same status. Either way the previous outputs stay as they were and nothing
// half-written is left. SIGXFSZ (a file size limit) is ignored, so a write beyond the limit
// fails with an error like a full disk instead of killing the process.
#pragma once

#include <atomic>
#include <stdexcept>

namespace tl {

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Call first in main, before any other thread exists (threads inherit the blocked signals).
void install_interrupt_handlers();

// The flag the signal thread sets (also settable by tests).
std::atomic<bool>& interrupt_flag();

// The exit status for an interrupt: 128 + the signal taken (130 when the flag was set by hand).
int interrupt_exit_status();

inline void throw_if_interrupted() {
  if (interrupt_flag().load(std::memory_order_relaxed)) throw Interrupted();
}

}  // namespace tl

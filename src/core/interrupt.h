// interrupt.h — a clean stop on SIGINT and SIGTERM.
//
// The handler only sets a flag; long work polls it (the renderer between tiles, the
// segmentation at its progress points) and throws `Interrupted`, so the stack unwinds through
// the writers' destructors, which remove their temporary files: an interrupted run leaves the
// previous outputs as they were and nothing half-written. A second signal while unwinding
// falls back to the default action. SIGXFSZ (a file size limit) is ignored, so a write beyond
// the limit fails with an error like a full disk instead of killing the process.
#pragma once

#include <atomic>
#include <stdexcept>

namespace tl {

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

void install_interrupt_handlers();

// The flag the handlers set (also settable by tests).
std::atomic<bool>& interrupt_flag();

inline void throw_if_interrupted() {
  if (interrupt_flag().load(std::memory_order_relaxed)) throw Interrupted();
}

}  // namespace tl

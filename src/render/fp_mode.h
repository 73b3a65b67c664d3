// fp_mode.h — flush-to-zero and denormals-are-zero on every thread that renders.
//
// Embree asks for FTZ/DAZ (its kernels are tuned for it), and the same floating-point mode on
// every thread is part of getting the same bits whichever thread computes a pixel. The
// renderer sets the mode at the start of every tile task, so a TBB worker that joins late is
// covered as well as one that was there first; ScopedFpMode does the same for the calling
// thread and restores its previous mode afterwards.
#pragma once

namespace tl {

void set_render_fp_mode();

class ScopedFpMode {
 public:
  ScopedFpMode();
  ~ScopedFpMode();
  ScopedFpMode(const ScopedFpMode&) = delete;
  ScopedFpMode& operator=(const ScopedFpMode&) = delete;

 private:
  unsigned saved_;
};

}  // namespace tl

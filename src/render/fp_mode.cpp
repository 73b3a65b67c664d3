#include "render/fp_mode.h"

#include <xmmintrin.h>

namespace tl {

void set_render_fp_mode() {
  _mm_setcsr(_mm_getcsr() | 0x8040u);  // FTZ (bit 15) and DAZ (bit 6)
}

ScopedFpMode::ScopedFpMode() : saved_(_mm_getcsr()) {
  set_render_fp_mode();
}
ScopedFpMode::~ScopedFpMode() {
  _mm_setcsr(saved_);
}

}  // namespace tl

// huge_page_new.cpp — the command's large blocks on transparent huge pages.
//
// Why: a render's preparation fills a few hundred megabytes of fresh memory (the field, the
// cached stages and phases read back, the point locator), and where a page fault is dear
// (virtual machines: the profile of a 64² render of the default scene had 31 % of its samples in
// the kernel's fault path) every 4 KiB page costs microseconds. With the kernel's THP mode
// "madvise" (Debian's default) only memory advised MADV_HUGEPAGE gets 2 MiB pages: so every
// `operator new` of 4 MiB or more advises the whole 2 MiB pages inside its block before anything
// touches it — one fault per 2 MiB instead of 512. The block is still malloc's (freed by free),
// so nothing else changes: the same addresses' contents, the same bits of every result (the
// suite's images are compared either way), at most the block's own rounding to whole huge pages
// in resident memory. glibc can do the same for all of malloc (GLIBC_TUNABLES=
// glibc.malloc.hugetlb=1), but reads that only from the environment at exec.
//
// Only in the command: a shared library (the Python module) does not own the process's
// operator new. Not under the sanitizers, which bring their own.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define TENSORLOOM_SANITIZED_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TENSORLOOM_SANITIZED_ALLOCATOR 1
#endif

#if !defined(TENSORLOOM_SANITIZED_ALLOCATOR)

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
constexpr std::size_t kAdviseFrom = 2 * kHugePage;  // a block holds at least one whole page

void* allocate(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  if (n >= kAdviseFrom) {
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t lo = (begin + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t hi = (begin + n) & ~(kHugePage - 1);
    // Advice only: where the kernel refuses it (no THP), the pages are small, as before.
    if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  }
  return p;
}

}  // namespace

void* operator new(std::size_t n) {
  return allocate(n);
}
void* operator new[](std::size_t n) {
  return allocate(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

#endif

// Counts every heap allocation a test process makes while counting is on.
//
// Plain builds replace the C allocation functions (malloc, calloc, realloc, reallocarray,
// aligned_alloc, posix_memalign, memalign, valloc, pvalloc) with counting wrappers around
// glibc's own allocator (__libc_malloc and friends). Every C++ allocation reaches one of
// them: libstdc++'s operator new (every variant: plain, array, nothrow, aligned) calls
// malloc or aligned_alloc, and Eigen allocates with malloc. So the count sees std::vector,
// std::string, Eigen temporaries and C code alike.
//
// Sanitizer builds (ASan, TSan, MSan) own malloc and operator new themselves; replacing
// them would hand the sanitizer's memory to glibc's free. There the counter installs the
// sanitizer's allocation hook instead, which runs for every allocation of every kind.
#include "alloc_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SWARM_ALLOC_COUNTER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define SWARM_ALLOC_COUNTER_SANITIZER 1
#endif
#endif

#ifdef SWARM_ALLOC_COUNTER_SANITIZER
#include <sanitizer/allocator_interface.h>
#else
#include <malloc.h>
#endif

namespace {
// Constant-initialised, so they work for allocations made before main.
std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_count{0};
std::atomic<std::size_t> g_largest{0};

inline void count_one(std::size_t bytes) {
  if (!g_counting.load(std::memory_order_relaxed)) return;
  g_count.fetch_add(1, std::memory_order_relaxed);
  std::size_t seen = g_largest.load(std::memory_order_relaxed);
  while (bytes > seen && !g_largest.compare_exchange_weak(seen, bytes)) {
  }
}
}  // namespace

namespace swarm::test {
void start_counting_allocations() {
  g_count = 0;
  g_largest = 0;
  g_counting = true;
}
std::size_t stop_counting_allocations() {
  g_counting = false;
  return g_count.load();
}
std::size_t largest_allocation_bytes() { return g_largest.load(); }
}  // namespace swarm::test

#ifdef SWARM_ALLOC_COUNTER_SANITIZER

namespace {
void on_malloc(const volatile void*, std::size_t n) { count_one(n); }
void on_free(const volatile void*) {}
// Installed before main; the hook stays for the life of the process.
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace

namespace swarm::test {
bool allocation_counter_ready() { return g_hooks_installed != 0; }
}  // namespace swarm::test

#else  // plain build: replace the C allocation functions

extern "C" {
// glibc's allocator under its internal names (exported by libc.so.6 for exactly this use).
void* __libc_malloc(std::size_t n) noexcept;
void* __libc_calloc(std::size_t count, std::size_t n) noexcept;
void* __libc_realloc(void* p, std::size_t n) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t n) noexcept;
void* __libc_valloc(std::size_t n) noexcept;
void* __libc_pvalloc(std::size_t n) noexcept;
void __libc_free(void* p) noexcept;

void* malloc(std::size_t n) noexcept {
  count_one(n);
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) noexcept {
  count_one(n != 0 && count > SIZE_MAX / n ? SIZE_MAX : count * n);
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  if (n != 0) count_one(n);  // realloc(p, 0) frees
  return __libc_realloc(p, n);
}
void* reallocarray(void* p, std::size_t count, std::size_t n) noexcept {
  if (n != 0 && count > SIZE_MAX / n) {
    errno = ENOMEM;
    return nullptr;
  }
  return realloc(p, count * n);
}
void free(void* p) noexcept { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  count_one(n);
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  count_one(n);
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  count_one(n);
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void* valloc(std::size_t n) noexcept {
  count_one(n);
  return __libc_valloc(n);
}
void* pvalloc(std::size_t n) noexcept {
  count_one(n);
  return __libc_pvalloc(n);
}
}  // extern "C"

namespace swarm::test {
bool allocation_counter_ready() { return true; }
}  // namespace swarm::test

#endif

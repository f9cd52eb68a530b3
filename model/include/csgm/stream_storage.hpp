// Storage of the C-simulation streams (hw_types.hpp, native mode only; not kernel code).
//
// In C simulation every stage writes a whole frame into its output stream before the next stage
// reads it, so a stream of the `default` configuration holds up to ~23 MB (teddy: 168750 tokens of
// 138 bytes), ~70 MB for all streams of a frame.  On 4 KiB pages the first frame of a process pays
// a page fault per 4 KiB of that (~17000 faults, several times the frame's arithmetic), and every
// frame of a new engine pays them again, because the C library returns buffers that large to the
// system when they are freed.  Here a buffer of at least 1 MiB is mapped on its own, in whole
// 2 MiB units aligned to 2 MiB and marked for transparent huge pages (madvise(MADV_HUGEPAGE),
// which the kernel honours in its default "madvise" mode): ~40 faults a frame instead.  Freed
// buffers are kept for the next engine of the process, up to kKeepBytes in all, so a new engine
// starts on memory already touched.  Smaller buffers, systems other than Linux and
// AddressSanitizer builds use the ordinary allocator.  docs/results.md ("Speed") has the figures.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <new>

// Under AddressSanitizer the ordinary allocator stays, so ASan keeps checking the stream buffers.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CSGM_STREAM_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CSGM_STREAM_ASAN 1
#endif

#if defined(__linux__) && !defined(CSGM_STREAM_ASAN)
#include <sys/mman.h>
#define CSGM_STREAM_HUGE_PAGES 1
#else
#define CSGM_STREAM_HUGE_PAGES 0
#endif

namespace csgm {
namespace stream_storage {

/// The huge-page size of x86-64 and arm64: big buffers are mapped in multiples of it, aligned to it.
constexpr std::size_t kHugeBytes = std::size_t(2) << 20;
/// Buffers of at least this size are big (mapped on their own).
constexpr std::size_t kBigBytes = std::size_t(1) << 20;
/// Freed big buffers kept for reuse within the process, at most this many bytes in all.
constexpr std::size_t kKeepBytes = std::size_t(256) << 20;

inline std::size_t round_up(std::size_t bytes) { return (bytes + kHugeBytes - 1) / kHugeBytes * kHugeBytes; }

#if CSGM_STREAM_HUGE_PAGES
/// Freed big buffers: a handful (the streams of the last engines), so a plain array.
class Pool {
 public:
  static Pool& get() {
    static Pool* p = new Pool();  // never destroyed: streams of static objects may free late
    return *p;
  }
  /// A buffer of exactly `size` bytes (a multiple of kHugeBytes) from the pool, or nullptr.
  void* take(std::size_t size) {
    std::lock_guard<std::mutex> lock(m_);
    for (int i = 0; i < n_; ++i)
      if (size_[i] == size) {
        void* p = ptr_[i];
        kept_ -= size;
        --n_;
        ptr_[i] = ptr_[n_];
        size_[i] = size_[n_];
        return p;
      }
    return nullptr;
  }
  /// Keeps the buffer if there is room, else returns false (the caller unmaps it).
  bool give(void* p, std::size_t size) {
    std::lock_guard<std::mutex> lock(m_);
    if (n_ == kSlots || kept_ + size > kKeepBytes) return false;
    ptr_[n_] = p;
    size_[n_] = size;
    ++n_;
    kept_ += size;
    return true;
  }

 private:
  static constexpr int kSlots = 64;
  std::mutex m_;
  void* ptr_[kSlots] = {};
  std::size_t size_[kSlots] = {};
  int n_ = 0;
  std::size_t kept_ = 0;
};

/// A 2 MiB-aligned mapping of round_up(bytes), marked for huge pages; nullptr if the system has no
/// memory for it.
inline void* map_big(std::size_t bytes) {
  const std::size_t size = round_up(bytes);
  if (void* p = Pool::get().take(size)) return p;
  void* m = mmap(nullptr, size + kHugeBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) return nullptr;
  // keep the 2 MiB-aligned part of the mapping, so every huge page of it can be a huge page
  char* const base = static_cast<char*>(m);
  const std::size_t head = (kHugeBytes - reinterpret_cast<std::uintptr_t>(base) % kHugeBytes) % kHugeBytes;
  if (head) munmap(base, head);
  if (kHugeBytes - head) munmap(base + head + size, kHugeBytes - head);
  void* p = base + head;
  madvise(p, size, MADV_HUGEPAGE);  // advice only: without it (no THP) the buffer still works
  return p;
}

inline void unmap_big(void* p, std::size_t bytes) {
  const std::size_t size = round_up(bytes);
  if (!Pool::get().give(p, size)) munmap(p, size);
}
#endif

/// std::allocator with big buffers on their own huge-page mappings (see the file comment).
template <class T>
struct Allocator {
  using value_type = T;
  Allocator() = default;
  template <class U>
  Allocator(const Allocator<U>&) {}

  T* allocate(std::size_t n) {
#if CSGM_STREAM_HUGE_PAGES
    if (n > 0 && n >= kBigBytes / sizeof(T)) {
      if (void* p = map_big(n * sizeof(T))) return static_cast<T*>(p);
#if defined(__cpp_exceptions)
      throw std::bad_alloc();  // as std::allocator does
#else
      std::fprintf(stderr, "csgm: out of memory for a stream of %zu bytes\n", n * sizeof(T));
      std::abort();
#endif
    }
#endif
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) {
#if CSGM_STREAM_HUGE_PAGES
    if (n > 0 && n >= kBigBytes / sizeof(T)) {
      unmap_big(p, n * sizeof(T));
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }
};
template <class T, class U>
bool operator==(const Allocator<T>&, const Allocator<U>&) {
  return true;
}
template <class T, class U>
bool operator!=(const Allocator<T>&, const Allocator<U>&) {
  return false;
}

}  // namespace stream_storage
}  // namespace csgm

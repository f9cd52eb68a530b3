// Exact-width types and streams for the HLS-style model.
//
// Under an HLS tool (define CSGM_VENDOR_HLS, or __SYNTHESIS__ is set by the tool) these map to
// ap_uint<N> and hls::stream<T> (the vendor's ap_int.h; hls_stream.h and ap_axi_sdata.h from Vitis
// HLS or, where those are absent, hls/vendor_compat).  Otherwise they map to plain C++ with identical arithmetic: every
// kernel computes in `int`/`uint64_t` temporaries whose ranges are proven in docs/fixed_point.md and
// stores through csgm::fit<W>() which, in checked builds (CSGM_CHECK_WIDTHS), verifies the value fits
// W bits, so a value that would be truncated by ap_uint<W> is caught here too.
#pragma once

#include <cstdint>

#if defined(__SYNTHESIS__) || defined(CSGM_VENDOR_HLS)
#include <ap_axi_sdata.h>
#include <ap_int.h>
#include <hls_stream.h>
#define CSGM_HLS 1
#define CSGM_TYPE_NS vendor
#else
#define CSGM_HLS 0
#define CSGM_TYPE_NS native
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "csgm/stream_storage.hpp"
#endif

// Pragmas pass through to an HLS tool and vanish for the native build.  The argument is
// stringised as written, without macro expansion (ap_common.h defines INLINE, and a pragma's text
// must reach the tool as it stands in the source): `_Pragma(#x)` directly, no helper macro between.
#if CSGM_HLS
#define CSGM_PRAGMA(x) _Pragma(#x)
#else
#define CSGM_PRAGMA(x)
#endif

// Everything whose layout or body depends on the type mode (uint_t, stream, the tokens, the stage
// states and functions, the HLS top) lives in an inline namespace named after the mode:
// csgm::native (plain C++ types) or csgm::vendor (ap_uint, hls::stream).  Code still writes
// csgm::PixelBeat; the linker sees csgm::native::PixelBeat and csgm::vendor::PixelBeat, so the
// `hls` engine (vendor types) and the model engine (native types) can be linked into one binary
// without two different definitions of one name (docs/hls.md, "Type modes").
namespace csgm {
inline namespace CSGM_TYPE_NS {

#if CSGM_HLS
template <int W>
using uint_t = ap_uint<W>;
template <class T>
using stream = hls::stream<T>;
#else

namespace detail {
template <int W>
struct UintFor {
  static_assert(W >= 1 && W <= 64, "uint_t<W>: 1 <= W <= 64");
  using type = typename std::conditional<
      (W <= 8), uint8_t,
      typename std::conditional<(W <= 16), uint16_t,
                                typename std::conditional<(W <= 32), uint32_t, uint64_t>::type>::type>::type;
};
}  // namespace detail

/// Unsigned integer of at least W bits (exactly W bits under HLS).
template <int W>
using uint_t = typename detail::UintFor<W>::type;

/// FIFO with the hls::stream interface.  Unbounded in C simulation, as Vitis' own C model is.
/// Stored as a vector with a read index (the C-simulation schedule writes a whole frame, then reads
/// it), reset when drained so its capacity is reused frame after frame; a frame-sized buffer lives
/// on huge pages and is reused by the next stream of its size (stream_storage.hpp).
/// Reading an empty stream is a model bug: it aborts with the stream's name.
template <class T>
class stream {
 public:
  stream() = default;
  explicit stream(const char* name) : name_(name) {}
  stream(const stream&) = delete;
  stream& operator=(const stream&) = delete;
  void write(const T& v) { q_.push_back(v); }
  T read() {
    if (head_ == q_.size()) {
      std::fprintf(stderr, "csgm: internal error: stream '%s' read while empty\n", name_.c_str());
      std::abort();
    }
    T v = q_[head_++];
    if (head_ == q_.size()) {  // drained: keep the capacity for the next frame
      q_.clear();
      head_ = 0;
    }
    return v;
  }
  void read(T& v) { v = read(); }
  /// Reference to the next token, valid until the next write (C simulation only).
  const T& peek() const { return q_[head_]; }
  bool empty() const { return head_ == q_.size(); }
  std::size_t size() const { return q_.size() - head_; }
  void clear() {
    q_.clear();
    head_ = 0;
  }
  void reserve(std::size_t n) { q_.reserve(n); }
  const std::string& name() const { return name_; }
  bool full() const { return false; }  // unbounded, as in C simulation
  void operator>>(T& v) { v = read(); }
  void operator<<(const T& v) { write(v); }

 private:
  std::vector<T, stream_storage::Allocator<T>> q_;
  std::size_t head_ = 0;
  std::string name_ = "unnamed";
};
#endif

/// AXI4-Stream beat with TDATA of W bits, a 1-bit TUSER and TLAST (no TID/TDEST): ap_axiu<W, 1, 0, 0>
/// under an HLS tool (so the tool builds the side channels), a struct with the same member names
/// otherwise.  Used only by the HLS top's ports (hls/top); the stages pass csgm::stream tokens.
#if CSGM_HLS
template <int W>
using axis_t = ap_axiu<W, 1, 0, 0>;
#else
template <int W>
struct axis_t {
  static_assert(W % 8 == 0 && W <= 64, "axis_t<W>: TDATA of 8..64 bits, whole bytes");
  uint_t<W> data = 0;
  uint_t<W / 8> keep = 0;  // one bit per byte
  uint_t<W / 8> strb = 0;
  uint_t<1> user = 0;  // start of frame
  uint_t<1> last = 0;  // end of line
};
#endif

/// Store v into a W-bit word.  In checked builds a value that does not fit aborts: the proven
/// bounds of docs/fixed_point.md make that impossible, so it can only be a model bug.
template <int W, class V>
inline uint_t<W> fit(V v) {
#if !CSGM_HLS && defined(CSGM_CHECK_WIDTHS)
  if (W < 64 && (static_cast<uint64_t>(v) >> (W < 64 ? W : 0)) != 0) {
    std::fprintf(stderr, "csgm: internal error: value %llu does not fit %d bits\n",
                 static_cast<unsigned long long>(v), W);
    std::abort();
  }
#endif
  return static_cast<uint_t<W>>(v);
}

/// Population count of a W-bit census word, written so an HLS tool builds an adder tree.
template <int W, class V>
inline int popcount(V v) {
#if CSGM_HLS
  int n = 0;
popcount_loop:
  for (int i = 0; i < W; ++i) {
    CSGM_PRAGMA(HLS UNROLL)
    n += (v >> i) & 1;
  }
  return n;
#elif defined(__POPCNT__)
  return __builtin_popcountll(static_cast<uint64_t>(v));
#else
  // portable build: SWAR bit count in the word's own width, so a vectorising compiler packs as
  // many lanes as fit (no popcnt instruction assumed)
  if (W <= 32) {
    uint32_t u = static_cast<uint32_t>(v);
    u = u - ((u >> 1) & 0x55555555U);
    u = (u & 0x33333333U) + ((u >> 2) & 0x33333333U);
    u = (u + (u >> 4)) & 0x0F0F0F0FU;
    u += u >> 8;
    u += u >> 16;
    return static_cast<int>(u & 0x3F);
  } else {
    uint64_t u = static_cast<uint64_t>(v);
    u = u - ((u >> 1) & 0x5555555555555555ULL);
    u = (u & 0x3333333333333333ULL) + ((u >> 2) & 0x3333333333333333ULL);
    u = (u + (u >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
    u += u >> 8;
    u += u >> 16;
    u += u >> 32;
    return static_cast<int>(u & 0x7F);
  }
#endif
}

/// Minimum of the N values v[0..N-1] as a balanced tree of log2(N) compare levels (constant
/// bounds, fully unrolled: an HLS tool builds the tree, not a chain of N compares).
template <int N, class T>
inline T tree_min(const T* v) {
  T t[N];
tree_min_load:
  for (int i = 0; i < N; ++i) {
    CSGM_PRAGMA(HLS UNROLL)
    t[i] = v[i];
  }
tree_min_levels:
  for (int s = 1; s < N; s *= 2) {
    CSGM_PRAGMA(HLS UNROLL)
  tree_min_pairs:
    for (int i = 0; i + s < N; i += 2 * s) {
      CSGM_PRAGMA(HLS UNROLL)
      t[i] = t[i + s] < t[i] ? t[i + s] : t[i];
    }
  }
  return t[0];
}

/// Minimum of v[0..N-1] and its lowest index (a tie keeps the left, lower index), as a tree.
template <int N>
inline void tree_argmin(const int* v, int& best, int& index) {
  int t[N], k[N];
tree_argmin_load:
  for (int i = 0; i < N; ++i) {
    CSGM_PRAGMA(HLS UNROLL)
    t[i] = v[i];
    k[i] = i;
  }
tree_argmin_levels:
  for (int s = 1; s < N; s *= 2) {
    CSGM_PRAGMA(HLS UNROLL)
  tree_argmin_pairs:
    for (int i = 0; i + s < N; i += 2 * s) {
      CSGM_PRAGMA(HLS UNROLL)
      const bool right = t[i + s] < t[i];
      t[i] = right ? t[i + s] : t[i];
      k[i] = right ? k[i + s] : k[i];
    }
  }
  best = t[0];
  index = k[0];
}

/// Compile-time switch for tag dispatch (the kernels are C++14: no if constexpr).
template <bool B>
struct Tag {};

inline int imin(int a, int b) { return a < b ? a : b; }
inline int imax(int a, int b) { return a > b ? a : b; }
inline int iabs(int a) { return a < 0 ? -a : a; }

}  // namespace CSGM_TYPE_NS
}  // namespace csgm

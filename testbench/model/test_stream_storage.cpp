// Suite ModelStreamStorage: the storage of the C-simulation streams (model/include/csgm/
// stream_storage.hpp): big buffers on 2 MiB-aligned mappings, reused by the next allocation of their
// size; streams that grow across the big-buffer threshold keep their tokens; a new engine on reused
// (not zeroed) memory gives the same words as the first engine of the process.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "csgm/engine.hpp"
#include "csgm/hw_types.hpp"
#include "csgm/stream_storage.hpp"

namespace csgm::test {
namespace {

TEST(ModelStreamStorage, BigBuffersAreAlignedAndReused) {
  stream_storage::Allocator<uint64_t> a;
  // big, and of a size (38 MiB mapped) no stream of the other tests uses, so the kept buffer that
  // comes back is this one
  const size_t n = ((std::size_t(37) << 20) + 12345) / sizeof(uint64_t);
  uint64_t* p = a.allocate(n);
  ASSERT_NE(p, nullptr);
  for (size_t i = 0; i < n; ++i) p[i] = i * 0x9E3779B97F4A7C15ULL;
  for (size_t i = 0; i < n; i += 4097) ASSERT_EQ(p[i], i * 0x9E3779B97F4A7C15ULL);
#if CSGM_STREAM_HUGE_PAGES
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % stream_storage::kHugeBytes, 0u);
  a.deallocate(p, n);
  uint64_t* q = a.allocate(n);  // the same size again: the kept buffer
  EXPECT_EQ(q, p);
  a.deallocate(q, n);
#else
  a.deallocate(p, n);
#endif
  // small buffers: the ordinary allocator
  uint64_t* s = a.allocate(16);
  ASSERT_NE(s, nullptr);
  s[15] = 7;
  EXPECT_EQ(s[15], 7u);
  a.deallocate(s, 16);
}

TEST(ModelStreamStorage, GrowingStreamKeepsItsTokens) {
  struct Tok {
    uint32_t v[33];  // 132 bytes, as an aggregate token of `default`
  };
  stream<Tok> s("grow");
  const int n = 60000;  // grows by doubling from one token past the 1 MiB threshold (~7.9 MB)
  for (int round = 0; round < 2; ++round) {
    for (int i = 0; i < n; ++i) {
      Tok t;
      for (int k = 0; k < 33; ++k) t.v[k] = static_cast<uint32_t>(i * 33 + k + round);
      s.write(t);
    }
    ASSERT_EQ(s.size(), static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const Tok t = s.read();
      for (int k = 0; k < 33; ++k) ASSERT_EQ(t.v[k], static_cast<uint32_t>(i * 33 + k + round)) << "token " << i;
    }
    EXPECT_TRUE(s.empty());
  }
}

GreyPair random_pair(int w, int h, uint32_t seed) {
  std::mt19937 g(seed);
  GreyPair p;
  p.width = w;
  p.height = h;
  p.left.resize(static_cast<size_t>(w) * h);
  p.right.resize(p.left.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int base = static_cast<int>(g() % 256);
      p.left[static_cast<size_t>(y) * w + x] = static_cast<uint8_t>(base);
      p.right[static_cast<size_t>(y) * w + (x + w - 7) % w] = static_cast<uint8_t>(base ^ (g() % 4));
    }
  return p;
}

TEST(ModelStreamStorage, NewEngineOnReusedMemoryGivesTheSameWords) {
  const GreyPair a = random_pair(320, 200, 11), b = random_pair(320, 200, 12);  // big streams (~9 MB)
  auto rt_of = [](const Engine& e, const GreyPair& p) {
    Runtime rt = e.config().defaults;
    rt.width = p.width;
    rt.height = p.height;
    return rt;
  };
  FrameResult first;
  {
    auto e = make_model_engine("default");
    ASSERT_TRUE(e);
    first = e->run(a, rt_of(*e, a));
  }
  {
    auto e = make_model_engine("default");  // on the buffers the first engine left, then dirtied by b
    const FrameResult other = e->run(b, rt_of(*e, b));
    ASSERT_NE(other.disp, first.disp);  // two different frames (else the comparison below proves little)
  }
  auto e = make_model_engine("default");
  const FrameResult again = e->run(a, rt_of(*e, a));
  ASSERT_EQ(again.disp.size(), first.disp.size());
  for (size_t i = 0; i < first.disp.size(); ++i) {
    ASSERT_EQ(again.disp[i], first.disp[i]) << "disp at x=" << i % a.width << " y=" << i / a.width;
    ASSERT_EQ(again.unfilled[i], first.unfilled[i]) << "unfilled at x=" << i % a.width << " y=" << i / a.width;
    ASSERT_EQ(again.conf[i], first.conf[i]) << "conf at x=" << i % a.width << " y=" << i / a.width;
  }
}

}  // namespace
}  // namespace csgm::test

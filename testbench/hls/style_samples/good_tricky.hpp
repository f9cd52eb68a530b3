// expect: (nothing)
// Words that look like forbidden ones but are not: "new", "delete", "float" and "throw" in
// comments; a string "std::vector<double>"; identifiers that contain the words.
#include <cstdint>
struct Token {
  int newest = 0, renewal = 0, double_rows = 0, free_slots = 0;
  const char* name = "try new float 1.5 std::string";
};
struct Other {
  int fill(int v) const { return v + 1; }
};
// fill() calls another object's fill(): not recursion
inline int fill(const Other& o, int v) { return o.fill(v) + 0x1e5 + 1'000; }
inline int cost_pixel(int x) { return x; }
// a name that is a prefix of the callee is not recursion either
inline int cost(int x) { return cost_pixel(x) * 2; }
template <int W>
inline uint64_t word_of(uint64_t v) { return v & ((W < 64 ? (1ULL << W) : 0ULL) - 1); }

// pragmas naming parameters, locals, statics and members of nested structs that all exist
struct TrickyInner {
  int p2e[256];
};
template <class Cfg>
struct TrickyState {
  int sb_cost[16][4];
  TrickyInner p2;
  int fwd_hi = 0, bwd_hi = 0;
};
template <class Cfg>
void tricky_proc(int* in, TrickyState<Cfg>& st, int width) {
  CSGM_PRAGMA(HLS INTERFACE mode = s_axilite port = width bundle = control)
  CSGM_PRAGMA(HLS INTERFACE mode = s_axilite port = return bundle = control)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.p2.p2e complete dim = 1)
  CSGM_PRAGMA(HLS DEPENDENCE variable = st.sb_cost inter false)
  static TrickyState<Cfg> shadow;
  CSGM_BIND_LINE(shadow.sb_cost)
  int window[3][3];
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = window complete dim = 0)
  window[0][0] = in[0] + st.bwd_hi + shadow.fwd_hi + width;
  in[1] = window[0][0];
}

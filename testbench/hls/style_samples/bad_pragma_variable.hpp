// expect: pragma-variable
// A pragma naming a member the state no longer has (as hls/top/csgm_top.hpp named FillState's
// former st.row / st.right), a member of a nested struct that does not exist, and a variable the
// function does not have.
template <class Cfg>
struct LineState {
  int word[2][64];
  int conf[2][64];
};
template <class Cfg>
struct ProcState {
  LineState<Cfg> line;
  int open_run = 0, closed = 0;
};
template <class Cfg>
void proc(const int* in, ProcState<Cfg>& st) {
  CSGM_PRAGMA(HLS BIND_STORAGE variable = st.row type = ram_t2p impl = bram)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.line.right complete dim = 1)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = window complete dim = 0)
  st.line.word[0][0] = in[0];
}

// census-sgm's C-simulation hls::stream, for builds against the open-source ap_int headers
// (../shared/third_party/hls_ap_types), which do not include Vitis HLS' hls_stream.h.  Put on the
// include path only when the vendor's own header is absent (hls/CMakeLists.txt); written from the
// documented interface, so code that compiles here compiles against the vendor's header:
//   hls::stream<T> / hls::stream<T, DEPTH>   DEPTH: the FIFO depth an HLS tool builds (ignored here)
//   stream(), stream(const char* name)       the name appears in messages
//   read(), read(T&), >>, read_nb(T&)        reading an empty stream is a design error: the message
//                                            names the stream and the program aborts
//   write(const T&), <<, write_nb(const T&)
//   empty(), full(), size()                  C simulation: unbounded, so full() is false
#ifndef CSGM_COMPAT_HLS_STREAM_H
#define CSGM_COMPAT_HLS_STREAM_H

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>

namespace hls {

template <typename T, int DEPTH = 0>
class stream {
 public:
  stream() : name_("hls::stream") {}
  explicit stream(const char* name) : name_(name ? name : "hls::stream") {}
  stream(const stream&) = delete;
  stream& operator=(const stream&) = delete;

  T read() {
    if (q_.empty()) {
      std::fprintf(stderr, "hls::stream '%s' read while empty (the C simulation would hang in hardware)\n",
                   name_.c_str());
      std::abort();
    }
    T v = q_.front();
    q_.pop_front();
    return v;
  }
  void read(T& v) { v = read(); }
  bool read_nb(T& v) {
    if (q_.empty()) return false;
    v = read();
    return true;
  }
  void operator>>(T& v) { read(v); }

  void write(const T& v) { q_.push_back(v); }
  bool write_nb(const T& v) {
    write(v);
    return true;
  }
  void operator<<(const T& v) { write(v); }

  bool empty() const { return q_.empty(); }
  bool full() const { return false; }
  std::size_t size() const { return q_.size(); }

 private:
  std::string name_;
  std::deque<T> q_;
};

}  // namespace hls

#endif  // CSGM_COMPAT_HLS_STREAM_H

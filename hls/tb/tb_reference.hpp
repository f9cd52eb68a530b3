// The C-simulation testbench's link to the outside: the stereo pairs of the datasets folder and
// the independent whole-frame reference (model/ref, csgm::ref::run).  Declared in C++14 with no
// kernel type, so the testbench proper (csgm_top_tb.cpp, compiled like the HLS top: C++14, the
// vendor's ap_int) can call it; defined in tb_reference.cpp, a C++17 translation unit of plain types
// that links csgm_ref and OpenCV.  Nothing here runs a model stage.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "csgm/runtime.hpp"

namespace csgm_tb {

/// A grey stereo pair, row-major.  seed != 0 for generated pairs (the mismatch report names it).
struct Pair {
  std::string name;
  int w = 0, h = 0;
  std::vector<uint8_t> left, right;
  uint64_t seed = 0;
};

/// Every pair under `root` (middlebury2003/<scene>, middlebury2006/<scene>: left.png and right.png,
/// greyed as docs/fixed_point.md s1), centre-cropped to at most max_w x max_h.  Returns the number
/// found; `note` says what was missing or could not be read.
int dataset_pairs(const std::string& root, int max_w, int max_h, std::vector<Pair>& out, std::string& note);

/// The reference's outputs of one frame (docs/fixed_point.md): the final words (s10/s11), the
/// words before the fill (m_axis_aux[15:0]) and the WTA confidence (m_axis_aux[23:16]).
struct RefOut {
  std::vector<uint16_t> disp, unfilled, conf;
};

/// csgm::ref::run for the configuration named `config`.  false (and `err`) when the reference
/// refuses the frame.
bool reference(const std::string& config, const Pair& p, const csgm::Runtime& rt, RefOut& out, std::string& err);

}  // namespace csgm_tb

// census-sgm: constants shared by the RTL modules (not configuration: those are in the generated
// csgm_params_pkg).  Every internal stream carries a 4-bit flag word next to its data.
// scripts/params/gen_params.py reads every `localparam` of this file and writes them as C++
// (build/generated/csgm_pkg.hpp) for the testbenches and the engines: write each one as
// `localparam <type> Name = <decimal or N'hHEX>;  // comment` on one line.
package csgm_pkg;
  localparam int FlagsW  = 4;
  localparam int FlagSof = 0;  // first beat of the frame (in the stream's own order)
  localparam int FlagSol = 1;  // first beat of a row
  localparam int FlagEol = 2;  // last beat of a row
  localparam int FlagEof = 3;  // last beat of the frame
  // status / error bits of csgm_top (docs/rtl.md, "Bad streams")
  localparam int ErrW          = 5;
  localparam int ErrShortLine  = 0;  // tlast before the configured width: the line was padded
  localparam int ErrLongLine   = 1;  // no tlast at the configured width: beats dropped to tlast
  localparam int ErrMissingSof = 2;  // beats outside a frame without tuser: dropped
  localparam int ErrEarlySof   = 3;  // tuser inside a frame: the frame was padded to its end
  localparam int ErrCfg        = 4;  // a configuration outside the allowed ranges: rejected
  // the output disparity word (docs/fixed_point.md s11): 16 * d + subpixel step, or the invalid marker
  localparam int DispWordW        = 16;
  localparam int DispWordFracBits = 4;   // subpixel bits of the word
  typedef logic [15:0] disp_word_t;  // [DispWordW-1:0] (Icarus 11 cannot bind a package parameter in a typedef)
  localparam logic [DispWordW-1:0] DispWordInvalid = 16'hFFFF;  // no disparity (uniqueness, LR check, border)
endpackage

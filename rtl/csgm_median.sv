// Stage `median` (docs/fixed_point.md s10): 3x3 median of the (filled) disparity words, the
// invalid marker 0xFFFF sorting as the largest value, window positions outside the image replicated
// from the nearest image pixel.  Raster in, raster out; two line buffers.  Each pixel carries a
// payload (the unfilled word and the confidence) that comes out with its median, so the side
// outputs of csgm_top stay aligned with the final word.  The line buffer stores the word in
// SW = clog2(16 MaxDisp) bits (docs/fixed_point.md s11: up to the median the word is 0 .. 16 (MaxDisp-1)
// or the invalid marker, stored as all ones of SW bits, which no valid word reaches), and the payload
// only for row yi-1 (the payload of row yi-2 is never read): SW + PayW + SW bits per column; lossless.
//
// Schedule: beat (xi, yi) emits (xi - 1, yi - 1) for xi >= 1, and beat (0, yi) emits (w-1, yi-2)
// (its right column is replicated, so it needs no further input).  After the last input
// pixel the stage makes w + 1 flush beats (the bottom row is replicated).  With median off the
// centre word passes unchanged through the same schedule.  Pipeline (global stall, all on ce):
// line-buffer read, window, border rule, then the network over ceil(9 / LayersPerStage) stages and
// the output register.
module csgm_median #(
  parameter int MaxWidth = csgm_params_pkg::MaxWidth,
  parameter int XW       = csgm_params_pkg::XW,
  parameter int YW       = csgm_params_pkg::YW,
  parameter int PayW     = 24,
  parameter int LayersPerStage = 1   // compare-exchange layers of the median network per stage
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [XW-1:0]               width_i,
  input  logic [YW-1:0]               height_i,
  input  logic                        median_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  csgm_pkg::disp_word_t        in_word_i,
  input  logic [PayW-1:0]             in_pay_i,
  input  logic                        in_sof_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,
  output logic [PayW-1:0]             out_pay_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int SW   = csgm_params_pkg::StoredWordW;  // clog2(16 MaxDisp), generated
  localparam int PixW = SW + PayW;       // a stored pixel: {payload, word}
  localparam int LineW = PixW + SW;      // the line buffer: {row yi-1 pixel, row yi-2 word}
  localparam int ColW = PixW + LineW;    // a window column: {row yi pixel, row yi-1 pixel, row yi-2 word}
  localparam int OffW1 = SW;             // row yi-1 word in a column (row yi-2 word at 0)
  localparam int OffP1 = 2 * SW;         // row yi-1 payload
  localparam int OffW0 = 2 * SW + PayW;  // row yi word
  localparam logic [csgm_pkg::DispWordW-1:0] Invalid = csgm_pkg::DispWordInvalid;
  localparam int RamAW = (MaxWidth > 1) ? $clog2(MaxWidth) : 1;

  logic          flush_q, flush_d;
  logic [XW-1:0] xi_q, xi_d;
  logic [YW:0]   yi_q, yi_d;
  logic          ce, beat;
  assign ce         = !out_valid_o || out_ready_i;
  assign in_ready_o = ce && !flush_q;
  assign beat       = ce && (flush_q || in_valid_i);

  always_comb begin
    flush_d = flush_q;
    xi_d    = xi_q;
    yi_d    = yi_q;
    if (beat) begin
      if (flush_q && yi_q == (YW+1)'(height_i) + (YW+1)'(1) && xi_q == '0) begin
        flush_d = 1'b0;
        xi_d    = '0;
        yi_d    = '0;
      end else if (xi_q == width_i - XW'(1)) begin
        xi_d = '0;
        yi_d = yi_q + (YW+1)'(1);
        if (!flush_q && yi_q == (YW+1)'(height_i - YW'(1))) flush_d = 1'b1;
      end else begin
        xi_d = xi_q + XW'(1);
      end
    end
  end
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      flush_q <= 1'b0;
      xi_q    <= '0;
      yi_q    <= '0;
    end else begin
      flush_q <= flush_d;
      xi_q    <= xi_d;
      yi_q    <= yi_d;
    end
  end

  // output position of the beat
  logic          has_out, tail;
  logic [XW-1:0] xo;
  logic [YW-1:0] yo;
  always_comb begin
    tail = xi_q == '0;
    if (!tail) begin
      has_out = yi_q >= (YW+1)'(1) && yi_q <= (YW+1)'(height_i);
      xo      = xi_q - XW'(1);
      yo      = YW'(yi_q - (YW+1)'(1));
    end else begin
      has_out = yi_q >= (YW+1)'(2);
      xo      = width_i - XW'(1);
      yo      = YW'(yi_q - (YW+1)'(2));
    end
  end

  // stage 1: line buffers {row yi-1, row yi-2}
  logic              v1_q, has1_q, tail1_q;
  logic [XW-1:0]     xi1_q, xo1_q;
  logic [YW-1:0]     yo1_q;
  logic [PixW-1:0]   pix1_q;
  logic [LineW-1:0]  line_rd;
  csgm_ram_sdp #(.Depth(MaxWidth), .Width(LineW), .MemStyle(csgm_params_pkg::MemPostLines)) u_lines (
    .clk_i,
    .we_i   (v1_q && ce),
    .waddr_i(RamAW'(xi1_q)),
    .wdata_i({pix1_q, line_rd[SW +: SW]}),
    .re_i   (beat),
    .raddr_i(RamAW'(xi_q)),
    .rdata_o(line_rd)
  );
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v1_q <= 1'b0;
    else if (ce) v1_q <= beat;
  end
  always_ff @(posedge clk_i) begin
    if (beat) begin
      xi1_q   <= xi_q;
      xo1_q   <= xo;
      yo1_q   <= yo;
      has1_q  <= has_out;
      tail1_q <= tail;
      pix1_q  <= {in_pay_i, csgm_params_pkg::stored_word(in_word_i)};   // don't-care in flush beats (replaced by the border rule)
    end
  end

  // columns: c0 newest (x = xi), c1, c2; each {row yi, row yi-1, row yi-2}
  logic [ColW-1:0] c0_q, c1_q, c2_q;
  always_ff @(posedge clk_i) begin
    if (v1_q && ce) begin
      c2_q <= c1_q;
      c1_q <= c0_q;
      c0_q <= {pix1_q, line_rd};
    end
  end

  // stage 2: window
  logic          v2_q, tail2_q, left2_q, top2_q, bot2_q, eol2_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v2_q <= 1'b0;
    else if (ce) v2_q <= v1_q && has1_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v1_q) begin
      tail2_q <= tail1_q;
      left2_q <= xo1_q == '0;                    // the output pixel's border position
      top2_q  <= yo1_q == '0;
      bot2_q  <= yo1_q == height_i - YW'(1);
      eol2_q  <= xo1_q == width_i - XW'(1);
    end
  end

  // replicate border: columns, then rows (index 0 = top = oldest row)
  logic [ColW-1:0] cl, cc, cr;
  assign cl = left2_q ? c1_q : c2_q;
  assign cc = c1_q;
  assign cr = tail2_q ? c1_q : c0_q;
  // window rows, top (oldest) first; the border rows replicate the centre row (constant selects:
  // no row index arithmetic)
  // (logic [csgm_pkg::DispWordW-1:0], not csgm_pkg::disp_word_t: Icarus 11 asserts on a package type in a function)
  function automatic logic [csgm_pkg::DispWordW-1:0] row_word(input logic [csgm_pkg::DispWordW-1:0] w0,
                                                                input logic [csgm_pkg::DispWordW-1:0] w1,
                                                                input logic [csgm_pkg::DispWordW-1:0] w2,
                                                                input logic top_i, input logic bot_i, input int r);
    if (r == 0)      row_word = top_i ? w1 : w0;
    else if (r == 1) row_word = w1;
    else             row_word = bot_i ? w1 : w2;
  endfunction

  logic unused_cols;   // the payload of the side columns (only the centre's comes out)
  assign unused_cols = ^{cl, cc, cr};
  logic [9*16-1:0] p;   // p[16*i +: 16]: window entry i, raster order
  always_comb begin
    for (int r = 0; r < 3; r++) begin
      p[16*(3*r+0) +: 16] = row_word(csgm_params_pkg::unstored_word(cl[0 +: SW]),
                                     csgm_params_pkg::unstored_word(cl[OffW1 +: SW]),
                                     csgm_params_pkg::unstored_word(cl[OffW0 +: SW]), top2_q, bot2_q, r);
      p[16*(3*r+1) +: 16] = row_word(csgm_params_pkg::unstored_word(cc[0 +: SW]),
                                     csgm_params_pkg::unstored_word(cc[OffW1 +: SW]),
                                     csgm_params_pkg::unstored_word(cc[OffW0 +: SW]), top2_q, bot2_q, r);
      p[16*(3*r+2) +: 16] = row_word(csgm_params_pkg::unstored_word(cr[0 +: SW]),
                                     csgm_params_pkg::unstored_word(cr[OffW1 +: SW]),
                                     csgm_params_pkg::unstored_word(cr[OffW0 +: SW]), top2_q, bot2_q, r);
    end
  end

  // window register: the border rule above is one stage, the network below starts from registers
  logic            vw_q;
  logic [9*16-1:0] pw_q;
  logic [PayW-1:0] payw_q;
  logic [csgm_pkg::FlagsW-1:0] fw_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) vw_q <= 1'b0;
    else if (ce) vw_q <= v2_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v2_q) begin
      pw_q   <= p;
      payw_q <= cc[OffP1 +: PayW];
      fw_q[csgm_pkg::FlagSof] <= left2_q && top2_q;
      fw_q[csgm_pkg::FlagSol] <= left2_q;
      fw_q[csgm_pkg::FlagEol] <= eol2_q;
      fw_q[csgm_pkg::FlagEof] <= eol2_q && bot2_q;
    end
  end

  // median of nine: the 19 compare-exchanges of the model in its order (any correct network gives
  // the same value: the 5th smallest), grouped into 9 layers of independent exchanges; a pipeline
  // register after every LayersPerStage layers (NetStages stages, all on ce).
  function automatic logic [9*16-1:0] cx(input logic [9*16-1:0] v, input int i, input int j);
    cx = v;
    if (v[16*j +: 16] < v[16*i +: 16]) begin
      cx[16*i +: 16] = v[16*j +: 16];
      cx[16*j +: 16] = v[16*i +: 16];
    end
  endfunction
  function automatic logic [9*16-1:0] layer(input logic [9*16-1:0] v, input int l);
    case (l)
      0, 2:    layer = cx(cx(cx(v, 1, 2), 4, 5), 7, 8);
      1:       layer = cx(cx(cx(v, 0, 1), 3, 4), 6, 7);
      3:       layer = cx(cx(cx(v, 0, 3), 5, 8), 4, 7);
      4:       layer = cx(cx(cx(v, 3, 6), 1, 4), 2, 5);
      5:       layer = cx(v, 4, 7);
      6, 8:    layer = cx(v, 4, 2);
      default: layer = cx(v, 6, 4);   // 7
    endcase
  endfunction
  localparam int NetLayers = 9;
  localparam int NetStages = (NetLayers + LayersPerStage - 1) / LayersPerStage;
  for (genvar l = 0; l < NetLayers; l++) begin : g_net
    localparam bit Reg = ((l + 1) % LayersPerStage == 0) || l == NetLayers - 1;
    logic [9*16-1:0] qin, qd, q;
    logic            vin, vld;
    if (l == 0) begin : g_first
      assign qin = pw_q;  assign vin = vw_q;
    end else begin : g_next
      assign qin = g_net[l-1].q;  assign vin = g_net[l-1].vld;
    end
    assign qd = layer(qin, l);
    if (Reg) begin : g_reg
      always_ff @(posedge clk_i) begin
        if (!rst_ni) vld <= 1'b0;
        else if (ce) vld <= vin;
      end
      always_ff @(posedge clk_i) begin
        if (ce) q <= qd;
      end
    end else begin : g_comb
      assign q = qd;  assign vld = vin;
    end
  end
  // the centre word (median off), the payload and the flags wait beside the network
  logic [csgm_pkg::DispWordW-1:0] cw_n;
  logic [PayW-1:0]             pay_n;
  logic [csgm_pkg::FlagsW-1:0] f_n;
  csgm_delay #(.Width(16 + PayW + csgm_pkg::FlagsW), .Depth(NetStages)) u_side (
    .clk_i, .ce_i(ce), .d_i({pw_q[16*4 +: 16], payw_q, fw_q}), .q_o({cw_n, pay_n, f_n})
  );
  logic [9*16-1:0] qn;
  assign qn = g_net[NetLayers-1].q;

  logic out_valid_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (ce) out_valid_q <= g_net[NetLayers-1].vld;
  end
  always_ff @(posedge clk_i) begin
    if (ce && g_net[NetLayers-1].vld) begin
      out_word_o  <= median_i ? qn[16*4 +: 16] : cw_n;
      out_pay_o   <= pay_n;
      out_flags_o <= f_n;
    end
  end
  assign out_valid_o = out_valid_q;
  logic unused_net;   // the network's other entries
  assign unused_net = ^{qn[16*9-1:16*5], qn[16*4-1:0]};

`ifndef SYNTHESIS
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_valid_i && in_ready_o)
      assert (in_sof_i == (xi_q == '0 && yi_q == '0)) else $error("csgm_median: sof at beat (%0d, %0d)", xi_q, yi_q);
  end
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_valid_i && in_ready_o)
      assert (in_word_i == Invalid || 32'(in_word_i) < (32'(1) << SW) - 32'(1))
        else $error("csgm_median: word %h does not fit %0d bits", in_word_i, SW);
  end
  csgm_stream_check #(.Width(16 + PayW + csgm_pkg::FlagsW), .Name("median out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_word_o, out_pay_o, out_flags_o})
  );
`endif
endmodule

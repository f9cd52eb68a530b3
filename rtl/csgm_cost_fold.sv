// Stage `cost`, lane-folded (issue 14, docs/rtl.md "Folded cost and LR check"): the costs of
// csgm_cost, Lanes disparities per cycle.  Input one pixel per handshake (cl, cr, grey, flags);
// output a beat stream of F = MaxDisp / Lanes beats per pixel: beat g carries the costs of
// d = g*Lanes .. g*Lanes + Lanes - 1 (lane i at [i*CostW +: CostW], the same values as csgm_cost's
// lanes d, including the left-border clamp and 0 for d >= num_disp) and cl, cr, grey, flags
// repeated on every beat.
//
// Schedule: the pixel on the input is not taken until its last beat is.  A beat counter g
// (mod F, from reset) advances on every load of stage 1; in_ready_o = ce && g == F-1, so
// the input handshake happens with the load of the last beat and the next pixel's beat 0 follows
// in the next cycle: one beat per cycle sustained, a pixel every F cycles, no bubbles.  Beats
// 0 .. F-2 read the pixel while it is held on the input (valid/ready: data stable while valid and
// not ready; an assertion checks it).  The right census window is csgm_cost's, MaxDisp words
// shifted once per pixel (on the last beat); beat g selects its Lanes words (an F:1 multiplexer
// per lane) into a register (stage 1), and the next stage computes Lanes popcounts
// (csgm_cost_lanes, shared with csgm_cost) into the output register (stage 2), so the selection
// does not lengthen the popcount path (docs/rtl.md: 3,452 ps on the xc7 model, csgm_cost 4,182).
// One global stall (ce) for both stages.  Latency: two register stages (two clock edges from the
// input to the output without stalls; csgm_cost has one).
module csgm_cost_fold #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int Lanes      = csgm_params_pkg::Lanes,
  parameter int CensusBits = csgm_params_pkg::CensusBits,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [DispCountW-1:0]       num_disp_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  logic [CensusBits-1:0]       in_cl_i,
  input  logic [CensusBits-1:0]       in_cr_i,
  input  logic [7:0]                  in_grey_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output logic [Lanes*CostW-1:0]      out_cost_o,
  output logic [CensusBits-1:0]       out_cl_o,
  output logic [CensusBits-1:0]       out_cr_o,
  output logic [7:0]                  out_grey_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int F  = MaxDisp / Lanes;                 // beats per pixel
  localparam int GW = (F > 1) ? $clog2(F) : 1;
`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (Lanes < 1 || F * Lanes != MaxDisp) begin : g_lanes_check
    $error("csgm_cost_fold: Lanes must divide MaxDisp");
  end
`endif
`endif

  logic ce, fire, last;
  logic [GW-1:0] g_q;
  assign ce         = !out_valid_o || out_ready_i;
  assign fire       = in_valid_i && ce;                  // a beat is loaded into stage 1
  assign last       = g_q == GW'(F - 1);
  assign in_ready_o = ce && last;                        // the pixel is taken with its last beat

  always_ff @(posedge clk_i) begin
    if (!rst_ni) g_q <= '0;
    else if (fire) g_q <= last ? '0 : g_q + GW'(1);
  end

  // the right census window of the pixel: csgm_cost's sr_d (slot d = cR(max(x - d, 0)))
  logic [CensusBits-1:0] sr_q [MaxDisp];
  logic [CensusBits-1:0] sr_d [MaxDisp];
  logic                  row_start;
  assign row_start = in_flags_i[csgm_pkg::FlagSol];
  always_comb begin
    sr_d[0] = in_cr_i;
    for (int d = 1; d < MaxDisp; d++) sr_d[d] = row_start ? in_cr_i : sr_q[d-1];
  end
  for (genvar d = 0; d < MaxDisp; d++) begin : g_sr
    always_ff @(posedge clk_i) begin
      if (fire && last) sr_q[d] <= sr_d[d];
    end
  end

  // stage 1: the beat's Lanes words (lane i is slot g*Lanes + i) and the pixel's fields, registered,
  // so the selection does not add to the popcount path
  logic [Lanes*CensusBits-1:0] cr_sel;
  always_comb begin
    for (int i = 0; i < Lanes; i++) begin
      cr_sel[i*CensusBits +: CensusBits] = sr_d[i];
      for (int g = 1; g < F; g++) begin
        if (32'(g_q) == g) cr_sel[i*CensusBits +: CensusBits] = sr_d[g*Lanes + i];
      end
    end
  end
  logic                        s1_valid_q;
  logic [Lanes*CensusBits-1:0] s1_sel_q;
  logic [DispCountW-1:0]       s1_base_q;
  logic [CensusBits-1:0]       s1_cl_q, s1_cr_q;
  logic [7:0]                  s1_grey_q;
  logic [csgm_pkg::FlagsW-1:0] s1_flags_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) s1_valid_q <= 1'b0;
    else if (ce) s1_valid_q <= in_valid_i;
  end
  always_ff @(posedge clk_i) begin
    if (fire) begin
      s1_sel_q   <= cr_sel;
      s1_base_q  <= DispCountW'(32'(g_q) * Lanes);
      s1_cl_q    <= in_cl_i;
      s1_cr_q    <= in_cr_i;
      s1_grey_q  <= in_grey_i;
      s1_flags_q <= in_flags_i;
    end
  end

  // stage 2: Lanes popcounts
  logic [Lanes*CostW-1:0] cost;
  csgm_cost_lanes #(.N(Lanes), .CensusBits(CensusBits), .CostW(CostW), .DispCountW(DispCountW)) u_lanes (
    .base_i(s1_base_q), .num_disp_i, .cl_i(s1_cl_q), .cr_i(s1_sel_q), .cost_o(cost)
  );
  always_ff @(posedge clk_i) begin
    if (ce && s1_valid_q) begin
      out_cost_o  <= cost;
      out_cl_o    <= s1_cl_q;
      out_cr_o    <= s1_cr_q;
      out_grey_o  <= s1_grey_q;
      out_flags_o <= s1_flags_q;
    end
  end
  logic out_valid_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (ce) out_valid_q <= s1_valid_q;
  end
  assign out_valid_o = out_valid_q;

`ifndef SYNTHESIS
  // beats 0 .. F-2 read the pixel before its handshake: it must be held
  csgm_stream_check #(.Width(2*CensusBits + 8 + csgm_pkg::FlagsW), .Name("cost_fold in")) u_check_in (
    .clk_i, .rst_ni, .valid_i(in_valid_i), .ready_i(in_ready_o),
    .data_i({in_cl_i, in_cr_i, in_grey_i, in_flags_i})
  );
  csgm_stream_check #(.Width(Lanes*CostW + 2*CensusBits + 8 + csgm_pkg::FlagsW), .Name("cost_fold out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_cost_o, out_cl_o, out_cr_o, out_grey_o, out_flags_o})
  );
`endif
endmodule

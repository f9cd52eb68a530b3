// One pass of path units on the K-row wavefront (docs/rtl.md, "The K-row wavefront schedule"):
// csgm_interleave turns the pass's pixels (in its own raster order) into the wavefront's steps,
// the path units along the row (P: LR or RL) and from the previous row (Q: TL/BR, V: T/B, R:
// TR/BL; with NumPaths = 4 only P and V) run on them with each slot's state K steps deep, and
// csgm_interleave_out gives the results back in the pass's raster order.  Used twice by
// csgm_aggregate when RowsInterleave > 1: the forward section (raster order, one frame a pass) and
// the backward section (Passes = 1: every stripe is a pass, rows bottom to top and each right to
// left, so "x" here is the distance from the pass's row start).
//
// Out: the sum of the pass's path vectors (lane d at d*SumW) and the payload, in the input order.
// Each path unit is csgm_sgm_path with PathStages register stages (<= K): the unit along the row
// keeps its vector K - PathStages + 1 tokens deep, the previous-row words come from one line
// buffer read one column ahead (the RAM word at x+1, *_r1 at x, *_r2 at x-1, per slot).  The
// pipeline moves one token at a time (a pixel, an idle or a flush step), every register on the
// same enable.
module csgm_interleave_paths #(
  parameter int MaxWidth   = csgm_params_pkg::MaxWidth,
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int SumW       = csgm_params_pkg::FwdCostW,
  parameter int NumPaths   = csgm_params_pkg::NumPaths,
  parameter int StripeRows = csgm_params_pkg::StripeRows,
  parameter int K          = csgm_params_pkg::RowsInterleave,
  parameter int Skew       = csgm_params_pkg::RowsSkew,
  parameter int PathStages = csgm_params_pkg::PathStages,
  parameter int XW         = csgm_params_pkg::XW,
  parameter int YW         = csgm_params_pkg::YW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int PayW       = 8,
  parameter bit Passes     = 1'b0   // 1: passes of StripeRows rows (the last one shorter), else frames
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,
  input  logic [XW-1:0]                width_i,
  input  logic [YW-1:0]                height_i,
  input  logic [DispCountW-1:0]        num_disp_i,
  input  logic [PathCostW-1:0]         p1_i,
  output logic [4*8-1:0]               steps_o,    // grey steps of P, Q, V, R (the P2 table ports)
  input  logic [4*PathCostW-1:0]       p2e_i,
  input  logic                         in_valid_i,
  output logic                         in_ready_o,
  input  logic [MaxDisp*CostW-1:0]     in_cost_i,
  input  logic [7:0]                   in_grey_i,
  input  logic [PayW-1:0]              in_pay_i,
  output logic                         out_valid_o,
  input  logic                         out_ready_i,
  output logic [MaxDisp*SumW-1:0]      out_sum_o,
  output logic [PayW-1:0]              out_pay_o,
  output logic                         idle_o      // no pixel inside
);
  localparam int PV  = MaxDisp * PathCostW;
  localparam int PE  = PV + PathCostW;
  localparam bit P8  = NumPaths == 8;
  localparam int NV  = P8 ? 3 : 1;
  localparam int LBW = 8 + NV * PE;
  localparam int TOff = P8 ? PE : 0;
  localparam int LAW = (MaxWidth > 1) ? $clog2(MaxWidth) : 1;
  localparam int RW  = YW + 6;
  localparam int IW  = MaxDisp * CostW + 8 + PayW;   // {pay, grey, C}
  localparam int OW  = MaxDisp * SumW + PayW;        // {pay, sum}
  localparam int PD  = PathStages - 1;

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (PathStages < 1 || PathStages > K) begin : g_stages_check
    $error("csgm_interleave_paths: PathStages must be 1..K");
  end
`endif
`endif

  function automatic logic [7:0] absdiff(input logic [7:0] a, input logic [7:0] b);
    absdiff = (a > b) ? a - b : b - a;
  endfunction

  // ---- the pass's height (Passes: StripeRows, the frame's last pass the rest) ----------------
  logic [YW-1:0] pass_h;
  logic          g_last, g_start;
  if (Passes) begin : g_passes
    logic [YW-1:0] done_q, left;   // rows of the frame in the passes before this one
    logic          lastpass_q;     // this pass is the frame's last (taken at its first step)
    assign left   = height_i - done_q;
    assign pass_h = (left < YW'(StripeRows)) ? left : YW'(StripeRows);
    always_ff @(posedge clk_i) begin
      if (g_start) lastpass_q <= left <= YW'(StripeRows);
    end
    always_ff @(posedge clk_i) begin
      if (!rst_ni) done_q <= '0;
      else if (g_last) done_q <= lastpass_q ? '0 : done_q + YW'(StripeRows);
    end
  end else begin : g_frames
    logic unused_last;
    assign unused_last = g_last ^ g_start;
    assign pass_h = height_i;
  end

  logic ce_w, adv;
  logic gv, gpix, gsol, geol, g_idle;
  logic [XW-1:0] gx, gnext;
  logic [YW-1:0] gy;
  logic [RW-1:0] gr;
  logic [IW-1:0] gdata;
  csgm_interleave #(.Width(IW), .MaxWidth(MaxWidth), .K(K), .Skew(Skew), .XW(XW), .YW(YW), .RW(RW)) u_ilv (
    .clk_i, .rst_ni, .width_i, .height_i(pass_h),
    .in_valid_i, .in_ready_o, .in_data_i({in_pay_i, in_grey_i, in_cost_i}), .in_sof_i(1'b0),
    .out_valid_o(gv), .out_ready_i(ce_w), .out_pix_o(gpix), .out_x_o(gx), .out_y_o(gy), .out_r_o(gr),
    .out_sol_o(gsol), .out_eol_o(geol), .out_next_o(gnext), .out_data_o(gdata), .idle_o(g_idle),
    .last_o(g_last), .start_o(g_start)
  );
  assign adv = gv && ce_w;

  // F0: the step and the previous-row word at x+1
  logic                     pix0_q, sol0_q, eol0_q, row00_q;
  logic [XW-1:0]            x0_q;
  logic [RW-1:0]            r0_q;
  logic [MaxDisp*CostW-1:0] c0;
  logic [7:0]               g0;
  logic [PayW-1:0]          pay0;
  assign {pay0, g0, c0} = gdata;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) pix0_q <= 1'b0;
    else if (adv) pix0_q <= gpix;
  end
  always_ff @(posedge clk_i) begin
    if (adv) begin
      sol0_q  <= gsol;
      eol0_q  <= geol;
      row00_q <= gy == '0;
      x0_q    <= gx;
      r0_q    <= gr;
    end
  end
  // the token at the path units' outputs (PD tokens behind F0)
  logic            pixd;
  logic [XW-1:0]   xd;
  logic [RW-1:0]   rd;
  logic [7:0]      gd;
  logic [PayW-1:0] payd;
  if (PD > 0) begin : g_pix_pipe
    logic [PD-1:0] pix_pipe_q;
    logic [PD:0]   pix_pipe;
    assign pix_pipe = {pix_pipe_q, pix0_q};
    always_ff @(posedge clk_i) begin
      if (!rst_ni) pix_pipe_q <= '0;
      else if (adv) pix_pipe_q <= pix_pipe[PD-1:0];
    end
    assign pixd = pix_pipe[PD];
  end else begin : g_pix_wire
    assign pixd = pix0_q;
  end
  csgm_delay #(.Width(XW + RW + 8 + PayW), .Depth(PD)) u_side (
    .clk_i, .ce_i(adv), .d_i({x0_q, r0_q, g0, pay0}), .q_o({xd, rd, gd, payd}));

  logic [LBW-1:0] lb_rd, lb_wr;
  csgm_ram_sdp #(.Depth(MaxWidth), .Width(LBW), .MemStyle(csgm_params_pkg::MemPathLines)) u_line (
    .clk_i,
    .we_i   (adv && pixd),
    .waddr_i(LAW'(xd)),
    .wdata_i(lb_wr),
    .re_i   (adv),
    .raddr_i(LAW'(gnext)),
    .rdata_o(lb_rd)
  );

  // each slot's state, K tokens deep (the vector along the row K - PD: the unit holds PD)
  logic [7:0]    g_rd, g_r1, gl;
  logic [PE-1:0] v_rd, v_r1, pq;
  logic [PV-1:0] l_p, l_v;
  logic [PathCostW-1:0] m_p, m_v;
  assign g_rd = lb_rd[NV*PE +: 8];
  assign v_rd = lb_rd[TOff +: PE];
  csgm_delay #(.Width(PE), .Depth(K - PD)) u_rot_p (.clk_i, .ce_i(adv), .d_i({m_p, l_p}), .q_o(pq));
  csgm_delay #(.Width(8), .Depth(K))  u_rot_gl (.clk_i, .ce_i(adv), .d_i(g0), .q_o(gl));
  csgm_delay #(.Width(8), .Depth(K))  u_rot_g1 (.clk_i, .ce_i(adv), .d_i(g_rd), .q_o(g_r1));
  csgm_delay #(.Width(PE), .Depth(K)) u_rot_v1 (.clk_i, .ce_i(adv), .d_i(v_rd), .q_o(v_r1));

  assign steps_o[0*8 +: 8] = absdiff(g0, gl);
  assign steps_o[2*8 +: 8] = absdiff(g0, g_r1);
  csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(PathStages)) u_p (
    .clk_i, .ce_i(adv),
    .cost_i(c0), .prev_i(pq[PV-1:0]), .cand_i('0), .prev_min_i(pq[PV +: PathCostW]), .lane_base_i('0), .nb_lo_i('0), .nb_hi_i('0), .valid_i(!sol0_q),
    .p1_i, .p2e_i(p2e_i[0*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_p), .min_o(m_p));
  csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(PathStages)) u_v (
    .clk_i, .ce_i(adv),
    .cost_i(c0), .prev_i(v_r1[PV-1:0]), .cand_i('0), .prev_min_i(v_r1[PV +: PathCostW]), .lane_base_i('0), .nb_lo_i('0), .nb_hi_i('0), .valid_i(!row00_q),
    .p1_i, .p2e_i(p2e_i[2*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_v), .min_o(m_v));

  logic [MaxDisp*SumW-1:0] psum;
  if (P8) begin : g_diag
    logic [7:0]    g_r2;
    logic [PE-1:0] q_rd, r_rd, q_r1, q_r2;
    logic [PV-1:0] l_q, l_r;
    logic [PathCostW-1:0] m_q, m_r;
    assign r_rd = lb_rd[2*PE +: PE];
    assign q_rd = lb_rd[0*PE +: PE];
    csgm_delay #(.Width(8), .Depth(K))  u_rot_g2 (.clk_i, .ce_i(adv), .d_i(g_r1), .q_o(g_r2));
    csgm_delay #(.Width(PE), .Depth(K)) u_rot_q1 (.clk_i, .ce_i(adv), .d_i(q_rd), .q_o(q_r1));
    csgm_delay #(.Width(PE), .Depth(K)) u_rot_q2 (.clk_i, .ce_i(adv), .d_i(q_r1), .q_o(q_r2));
    assign steps_o[1*8 +: 8] = absdiff(g0, g_r2);
    assign steps_o[3*8 +: 8] = absdiff(g0, g_rd);
    csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(PathStages)) u_q (
      .clk_i, .ce_i(adv),
      .cost_i(c0), .prev_i(q_r2[PV-1:0]), .cand_i('0), .prev_min_i(q_r2[PV +: PathCostW]), .lane_base_i('0), .nb_lo_i('0), .nb_hi_i('0), .valid_i(!row00_q && !sol0_q),
      .p1_i, .p2e_i(p2e_i[1*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_q), .min_o(m_q));
    csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(PathStages)) u_r (
      .clk_i, .ce_i(adv),
      .cost_i(c0), .prev_i(r_rd[PV-1:0]), .cand_i('0), .prev_min_i(r_rd[PV +: PathCostW]), .lane_base_i('0), .nb_lo_i('0), .nb_hi_i('0), .valid_i(!row00_q && !eol0_q),
      .p1_i, .p2e_i(p2e_i[3*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_r), .min_o(m_r));
    assign lb_wr = {gd, m_r, l_r, m_v, l_v, m_q, l_q};
    always_comb begin
      for (int d = 0; d < MaxDisp; d++) begin
        psum[d*SumW +: SumW] = SumW'(l_p[d*PathCostW +: PathCostW]) + SumW'(l_q[d*PathCostW +: PathCostW]) +
                               SumW'(l_v[d*PathCostW +: PathCostW]) + SumW'(l_r[d*PathCostW +: PathCostW]);
      end
    end
  end else begin : g_axis
    logic unused_eol0;   // only R needs the row end
    assign unused_eol0 = eol0_q;
    assign steps_o[1*8 +: 8] = '0;
    assign steps_o[3*8 +: 8] = '0;
    logic [2*PathCostW-1:0] unused_p2e;
    assign unused_p2e = {p2e_i[1*PathCostW +: PathCostW], p2e_i[3*PathCostW +: PathCostW]};
    assign lb_wr = {gd, m_v, l_v};
    always_comb begin
      for (int d = 0; d < MaxDisp; d++) begin
        psum[d*SumW +: SumW] = SumW'(l_p[d*PathCostW +: PathCostW]) + SumW'(l_v[d*PathCostW +: PathCostW]);
      end
    end
  end

  // F1: the pixel's result, into the output buffer (idle steps end here); a pixel waits in F1
  // until the buffer takes it
  logic          pix1_q, dil_ready, dil_idle, dil_wr, dil_eol;
  logic [XW-1:0] x1_q;
  logic [RW-1:0] r1_q;
  logic [OW-1:0] d1_q, o_data;
  logic [3:0]    inpipe_q;   // pixels between the two buffers
  assign dil_wr = pix1_q && dil_ready;
  assign ce_w   = !pix1_q || dil_ready;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      pix1_q   <= 1'b0;
      inpipe_q <= '0;
    end else begin
      if (adv) pix1_q <= pixd;
      else if (dil_wr) pix1_q <= 1'b0;
      inpipe_q <= inpipe_q + 4'(adv && gpix) - 4'(dil_wr);
    end
  end
  always_ff @(posedge clk_i) begin
    if (adv) begin
      x1_q <= xd;
      r1_q <= rd;
      d1_q <= {payd, psum};
    end
  end
  csgm_interleave_out #(.Width(OW), .MaxWidth(MaxWidth), .K(K), .XW(XW), .YW(YW), .RW(RW)) u_dil (
    .clk_i, .rst_ni, .width_i,
    .in_valid_i(pix1_q), .in_ready_o(dil_ready), .in_x_i(x1_q), .in_r_i(r1_q), .in_data_i(d1_q),
    .out_valid_o, .out_ready_i, .out_data_o(o_data), .out_eol_o(dil_eol), .idle_o(dil_idle)
  );
  logic unused_eol;   // the payload carries what the user needs
  assign unused_eol = dil_eol;
  assign {out_pay_o, out_sum_o} = o_data;
  assign idle_o = g_idle && dil_idle && inpipe_q == '0 && !out_valid_o;
endmodule

// Stage `wta` (docs/fixed_point.md s7): winner takes all (equal cost: lowest disparity wins), the
// uniqueness test, the confidence and the fixed-point parabola subpixel step.  S is passed on for
// the right view of the LR check (csgm_lr_check_fold).
//
// Pipeline (global stall: every register on ce, one pixel per clock), each stage a short path:
//   input register
//   argmin tree (csgm_argmin, TreeLevels comparator levels per stage)
//   mask and neighbours: the lanes |d - d*| >= 2, S(d* - 1), S(d* + 1)
//   second-best tree (csgm_argmin)
//   the word pipeline (csgm_wta_word, shared with csgm_wta_fold): E1: S2 - S*, S(d*-1) + S(d*+1),
//   |S(d*-1) - S(d*+1)|, partial sums of 100 S* and (100 - U) S2; E2: 255 (S2 - S*), den, 16 |a - b|,
//   100 S* and (100 - U) S2; the confidence division (DivStages stages) with E3 and the subpixel
//   division beside it; the output register: the word.
// Latency: 1 + 2 TreeStages + 1 + 2 + DivStages + 1 cycles (TreeStages = ceil(log2 D / TreeLevels)).
// S and the position wait in shift-register delay lines (csgm_delay).
module csgm_wta #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int AggCostW   = csgm_params_pkg::AggCostW,
  parameter int DispIdxW   = csgm_params_pkg::DispIdxW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int XW         = csgm_params_pkg::XW,
  parameter int TreeLevels = 1,   // comparator levels of an argmin tree between registers
  parameter int DivStages  = 8    // register stages of the confidence division (>= 2)
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [DispCountW-1:0]       num_disp_i,
  input  logic [6:0]                  uniqueness_i,  // percent, 0 = off
  input  logic                        subpixel_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  logic [MaxDisp*AggCostW-1:0] in_s_i,
  input  logic [XW-1:0]               in_x_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,   // 16*d* + delta, or 0xFFFF
  output logic [DispIdxW-1:0]         out_dint_o,   // d* (also when the word is invalid)
  output logic [7:0]                  out_conf_o,
  output logic [MaxDisp*AggCostW-1:0] out_s_o,
  output logic [XW-1:0]               out_x_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int A  = AggCostW;
  localparam int SW = MaxDisp * A;
  localparam int PW = XW + csgm_pkg::FlagsW;   // position and flags travel together
  localparam int Levels     = (MaxDisp > 1) ? $clog2(MaxDisp) : 0;
  localparam int TreeStages = (Levels + TreeLevels - 1) / TreeLevels;
  localparam int Np2        = 1 << DispIdxW;   // lanes addressable by an index

  logic ce;
  assign ce         = !out_valid_o || out_ready_i;
  assign in_ready_o = ce;

  // ---- input register ------------------------------------------------------------------------
  logic          v0_q;
  logic [SW-1:0] s0_q;
  logic [PW-1:0] p0_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v0_q <= 1'b0;
    else if (ce) v0_q <= in_valid_i;
  end
  always_ff @(posedge clk_i) begin
    if (ce && in_valid_i) begin
      s0_q <= in_s_i;
      p0_q <= {in_x_i, in_flags_i};
    end
  end

  // ---- argmin over the active lanes ----------------------------------------------------------
  // the runtime values enter through registers loaded with the beat they first apply to (they are
  // constant while a frame is in flight), so no path starts at a configuration input
  logic [MaxDisp-1:0]          act_q;
  logic [6:0]                  keep_q;   // 100 - U
  logic [MaxDisp*DispIdxW-1:0] lane_idx;
  always_ff @(posedge clk_i) begin
    if (ce && in_valid_i) begin
      for (int i = 0; i < MaxDisp; i++) act_q[i] <= 32'(i) < 32'(num_disp_i);
      keep_q <= 7'd100 - uniqueness_i;
    end
  end
  for (genvar i = 0; i < MaxDisp; i++) begin : g_lane_idx
    assign lane_idx[i*DispIdxW +: DispIdxW] = DispIdxW'(i);
  end
  logic                va_v, va_any;
  logic [A-1:0]        va_best;
  logic [DispIdxW-1:0] va_bd;
  logic [SW+PW-1:0]    va_pay;
  csgm_argmin #(.N(MaxDisp), .W(A), .IdxW(DispIdxW), .LevelsPerStage(TreeLevels), .PayW(SW + PW)) u_best (
    .clk_i, .rst_ni, .ce_i(ce), .valid_i(v0_q), .val_i(s0_q), .idx_i(lane_idx), .en_i(act_q),
    .pay_i({s0_q, p0_q}), .valid_o(va_v), .min_o(va_best), .idx_o(va_bd), .any_o(va_any), .pay_o(va_pay)
  );
  logic unused_any;
  assign unused_any = va_any;   // num_disp >= 1: some lane is active

  // ---- mask of the second-best lanes and the winner's neighbours ----------------------------
  logic [SW-1:0]      va_s;
  logic [PW-1:0]      va_p;
  logic [Np2*A-1:0]   s_pad;
  logic [MaxDisp-1:0] far;
  logic [A-1:0]       sa, sb;
  logic               has_nb;
  logic [DispIdxW-1:0] bd_m1, bd_p1;
  assign {va_s, va_p} = va_pay;
  assign bd_m1 = va_bd - DispIdxW'(1);
  assign bd_p1 = va_bd + DispIdxW'(1);
  always_comb begin
    s_pad = '0;
    s_pad[SW-1:0] = va_s;
    for (int i = 0; i < MaxDisp; i++) begin
      far[i] = act_q[i] && (32'(i) + 1 < 32'(va_bd) || 32'(i) > 32'(va_bd) + 1);
    end
    // neighbours of the winner (used only when 1 <= d* <= D-2); 0 outside the lanes.  An AND-OR
    // select: an index times A in a part-select becomes a DSP multiply on the critical path
    sa = '0;
    sb = '0;
    for (int d = 0; d < Np2; d++) begin
      sa = sa | ((va_bd != '0 && bd_m1 == DispIdxW'(d)) ? s_pad[d*A +: A] : '0);
      sb = sb | ((32'(va_bd) + 1 < 32'(MaxDisp) && bd_p1 == DispIdxW'(d)) ? s_pad[d*A +: A] : '0);
    end
    has_nb = va_bd != '0 && 32'(va_bd) + 2 <= 32'(num_disp_i);
  end
  logic                vm_q, nbm_q;
  logic [SW-1:0]       sm_q;
  logic [PW-1:0]       pm_q;
  logic [A-1:0]        bestm_q, sam_q, sbm_q;
  logic [DispIdxW-1:0] bdm_q;
  logic [MaxDisp-1:0]  farm_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) vm_q <= 1'b0;
    else if (ce) vm_q <= va_v;
  end
  always_ff @(posedge clk_i) begin
    if (ce && va_v) begin
      sm_q    <= va_s;
      pm_q    <= va_p;
      bestm_q <= va_best;
      bdm_q   <= va_bd;
      farm_q  <= far;
      sam_q   <= sa;
      sbm_q   <= sb;
      nbm_q   <= has_nb;
    end
  end

  // ---- second best away from the winner's neighbours: min over |d - d*| >= 2 -----------------
  localparam int BW = A + DispIdxW + 2 * A + 1 + PW;   // best, d*, neighbours, has_nb, position
  logic                vb_v, sec_ok;
  logic [A-1:0]        sec;
  logic [0:0]          vb_idx;
  logic [BW-1:0]       vb_pay;
  csgm_argmin #(.N(MaxDisp), .W(A), .IdxW(1), .LevelsPerStage(TreeLevels), .PayW(BW)) u_second (
    .clk_i, .rst_ni, .ce_i(ce), .valid_i(vm_q), .val_i(sm_q), .idx_i({MaxDisp{1'b0}}), .en_i(farm_q),
    .pay_i({bestm_q, bdm_q, sam_q, sbm_q, nbm_q, pm_q}), .valid_o(vb_v), .min_o(sec), .idx_o(vb_idx),
    .any_o(sec_ok), .pay_o(vb_pay)
  );
  logic unused_idx;
  assign unused_idx = vb_idx[0];
  logic [A-1:0]        best, nba, nbb;
  logic [DispIdxW-1:0] bd;
  logic                has_nb_b;
  logic [PW-1:0]       pb;
  assign {best, bd, nba, nbb, has_nb_b, pb} = vb_pay;

  // ---- E1, E2, the divisions and the output register (csgm_wta_word) ------------------------
  csgm_wta_word #(.AggCostW(A), .DispIdxW(DispIdxW), .DivStages(DivStages), .PayW(PW)) u_word (
    .clk_i, .rst_ni, .ce_i(ce), .keep_i(keep_q), .uniqueness_i, .subpixel_i,
    .valid_i(vb_v), .best_i(best), .sec_i(sec), .sec_ok_i(sec_ok), .bd_i(bd), .nba_i(nba), .nbb_i(nbb),
    .has_nb_i(has_nb_b), .pay_i(pb),
    .valid_o(out_valid_o), .word_o(out_word_o), .dint_o(out_dint_o), .conf_o(out_conf_o),
    .pay_o({out_x_o, out_flags_o})
  );
  // S from the mask stage to the output: the second tree, E1, E2, the division, the output register
  csgm_delay #(.Width(SW), .Depth(TreeStages + 2 + DivStages + 1)) u_s (
    .clk_i, .ce_i(ce), .d_i(sm_q), .q_o(out_s_o)
  );

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (TreeLevels < 1 || DivStages < 2) begin : g_param_check
    $error("csgm_wta: TreeLevels must be at least 1 and DivStages at least 2");
  end
`endif
  csgm_stream_check #(.Width(16 + DispIdxW + 8 + SW + PW), .Name("wta out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_word_o, out_dint_o, out_conf_o, out_s_o, out_x_o, out_flags_o})
  );
`endif
endmodule

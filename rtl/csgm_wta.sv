// Stage `wta` (docs/fixed_point.md s7): winner takes all (equal cost: lowest disparity wins), the
// uniqueness test, the confidence and the fixed-point parabola subpixel step.  S is passed on for
// the right view of csgm_lr_check.
//
// Pipeline (global stall: every register on ce, one pixel per clock), each stage a short path:
//   input register
//   argmin tree (csgm_argmin, TreeLevels comparator levels per stage)
//   mask and neighbours: the lanes |d - d*| >= 2, S(d* - 1), S(d* + 1)
//   second-best tree (csgm_argmin)
//   E1: S2 - S*, S(d*-1) + S(d*+1), |S(d*-1) - S(d*+1)|, partial sums of 100 S* and (100 - U) S2
//   E2: 255 (S2 - S*), den = a + b - 2c, 16 |a - b|, 100 S* and (100 - U) S2
//   confidence division (8 quotient bits over DivStages stages) from E2; E3: 16 |a - b| + den and
//   the uniqueness compare, subpixel division (4 bits over DivStages - 1 stages) from E3, so both
//   end together
//   output register: the word.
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
  localparam int CN = A + 8;   // confidence dividend 255 (S2 - S*)
  localparam int SN = A + 6;   // subpixel dividend and divisor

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

  // ---- E1 ------------------------------------------------------------------------------------
  logic                v1_q, nb1_q, sec_ok1_q, a_gt_b1_q;
  logic [A-1:0]        gap1_q, best1_q, sec1_q, diff1_q;
  logic [A:0]          sab1_q;
  logic [A+7:0]        lhs1_q, lhs1b_q, rhs01_q, rhs23_q, rhs45_q, rhs6_q;
  logic [DispIdxW-1:0] bd1_q;
  logic [PW-1:0]       p1_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v1_q <= 1'b0;
    else if (ce) v1_q <= vb_v;
  end
  always_ff @(posedge clk_i) begin
    if (ce && vb_v) begin
      gap1_q    <= sec - best;
      best1_q   <= best;
      sec1_q    <= sec;
      sec_ok1_q <= sec_ok;
      sab1_q    <= (A+1)'(nba) + (A+1)'(nbb);
      a_gt_b1_q <= nba > nbb;
      diff1_q   <= (nba > nbb) ? nba - nbb : nbb - nba;
      // 100 S* and (100 - U) S2 as shift-and-add (a DSP's input-to-output time is above the
      // stage target on the xc7 model): partial sums here, the totals in E2, the compare in E3
      lhs1_q    <= ((A+8)'(best) << 6) + ((A+8)'(best) << 5);
      lhs1b_q   <= (A+8)'(best) << 2;
      rhs01_q   <= (keep_q[0] ? (A+8)'(sec) : '0) + (keep_q[1] ? (A+8)'(sec) << 1 : '0);
      rhs23_q   <= (keep_q[2] ? (A+8)'(sec) << 2 : '0) + (keep_q[3] ? (A+8)'(sec) << 3 : '0);
      rhs45_q   <= (keep_q[4] ? (A+8)'(sec) << 4 : '0) + (keep_q[5] ? (A+8)'(sec) << 5 : '0);
      rhs6_q    <= keep_q[6] ? (A+8)'(sec) << 6 : '0;
      nb1_q     <= has_nb_b;
      bd1_q     <= bd;
      p1_q      <= pb;
    end
  end

  // ---- E2 ------------------------------------------------------------------------------------
  logic                v2_q, nb2_q, sec_ok2_q, sec_zero2_q, a_gt_b2_q;
  logic [A+7:0]        lhs2_q, rhs2_q;
  logic [CN-1:0]       cnum2_q;
  logic [A-1:0]        sec2_q;
  logic [SN-1:0]       den2_q, d16_2_q;
  logic [DispIdxW-1:0] bd2_q;
  logic [PW-1:0]       p2_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v2_q <= 1'b0;
    else if (ce) v2_q <= v1_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v1_q) begin
      cnum2_q     <= (CN'(gap1_q) << 8) - CN'(gap1_q);               // 255 (S2 - S*)
      sec2_q      <= sec1_q;
      sec_ok2_q   <= sec_ok1_q;
      sec_zero2_q <= sec1_q == '0;
      den2_q      <= SN'(sab1_q) - (SN'(best1_q) << 1);                 // a + b - 2c
      d16_2_q     <= SN'(diff1_q) << 4;
      a_gt_b2_q   <= a_gt_b1_q;
      lhs2_q      <= lhs1_q + lhs1b_q;
      rhs2_q      <= (rhs01_q + rhs23_q) + (rhs45_q + rhs6_q);
      nb2_q       <= nb1_q;
      bd2_q       <= bd1_q;
      p2_q        <= p1_q;
    end
  end

  // confidence: (255 * (S2 - S*)) / S2, quotient 0..255
  localparam int CPW = 2 + DispIdxW + 1 + 1 + PW;
  logic                vc_v;
  logic [7:0]          cq;
  logic [CPW-1:0]      vc_pay;
  csgm_divider #(.NumW(CN), .DenW(A), .QuotW(8), .Shift(0), .Stages(DivStages), .PayW(CPW)) u_conf (
    .clk_i, .rst_ni, .ce_i(ce), .valid_i(v2_q), .num_i(cnum2_q), .den_i(sec2_q),
    .pay_i({sec_ok2_q, sec_zero2_q, bd2_q, nb2_q, subpixel_i, p2_q}),
    .valid_o(vc_v), .quot_o(cq), .pay_o(vc_pay)
  );

  // ---- E3 and the subpixel division: q = (16 |a - b| + den) / (2 den), 0..8 ------------------
  logic          v3_q, den_nz3_q, a_gt_b3_q, unique3_q;
  logic [SN-1:0] snum3_q, den3_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v3_q <= 1'b0;
    else if (ce) v3_q <= v2_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v2_q) begin
      snum3_q   <= d16_2_q + den2_q;
      den3_q    <= den2_q;
      den_nz3_q <= den2_q != '0;
      a_gt_b3_q <= a_gt_b2_q;
      // uniqueness: invalid iff S2 exists and 100 S* > (100 - U) S2
      unique3_q <= uniqueness_i == '0 || !sec_ok2_q || lhs2_q <= rhs2_q;
    end
  end
  logic       vs_v;
  logic [3:0] sq;
  logic [2:0] vs_pay;
  csgm_divider #(.NumW(SN), .DenW(SN), .QuotW(4), .Shift(1), .Stages(DivStages - 1), .PayW(3)) u_sub (
    .clk_i, .rst_ni, .ce_i(ce), .valid_i(v3_q), .num_i(snum3_q), .den_i(den3_q),
    .pay_i({den_nz3_q, a_gt_b3_q, unique3_q}), .valid_o(vs_v), .quot_o(sq), .pay_o(vs_pay)
  );
  logic unused_vs;
  assign unused_vs = vs_v;   // the same beat as vc_v

  // ---- the word and the output register ------------------------------------------------------
  logic                c_sec_ok, c_sec_zero, c_nb, c_subpixel, s_den_nz, s_a_gt_b, s_unique;
  logic [DispIdxW-1:0] c_bd;
  logic [PW-1:0]       c_p;
  assign {c_sec_ok, c_sec_zero, c_bd, c_nb, c_subpixel, c_p} = vc_pay;
  assign {s_den_nz, s_a_gt_b, s_unique} = vs_pay;
  logic [csgm_pkg::DispWordW-1:0] word;
  logic [7:0]  conf;
  always_comb begin
    word = {{(16-DispIdxW-4){1'b0}}, c_bd, 4'd0};
    if (c_subpixel && c_nb && s_den_nz) begin
      word = s_a_gt_b ? word + 16'(sq) : word - 16'(sq);
    end
    if (!s_unique) word = csgm_pkg::DispWordInvalid;
    conf = !c_sec_ok ? 8'd255 : (c_sec_zero ? 8'd0 : cq);
  end

  logic out_valid_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (ce) out_valid_q <= vc_v;
  end
  always_ff @(posedge clk_i) begin
    if (ce && vc_v) begin
      out_word_o  <= word;
      out_dint_o  <= c_bd;
      out_conf_o  <= conf;
      {out_x_o, out_flags_o} <= c_p;
    end
  end
  assign out_valid_o = out_valid_q;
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

// The word pipeline of the stage `wta` (docs/fixed_point.md s7), shared by csgm_wta and
// csgm_wta_fold: from the winner S* = best_i at d* = bd_i, the second best S2 = sec_i over
// |d - d*| >= 2 (sec_ok_i: that set is non-empty) and the winner's neighbours a = nba_i = S(d*-1),
// b = nbb_i = S(d*+1) (has_nb_i: 1 <= d* <= num_disp - 2), the disparity word (uniqueness test,
// subpixel step), d* and the confidence.
//
// Pipeline (global stall: every register on ce_i, one pixel per clock):
//   E1: S2 - S*, a + b, |a - b|, partial sums of 100 S* and (100 - U) S2
//   E2: 255 (S2 - S*), den = a + b - 2c, 16 |a - b|, 100 S* and (100 - U) S2
//   confidence division (8 quotient bits over DivStages stages) from E2; E3: 16 |a - b| + den and
//   the uniqueness compare, subpixel division (4 bits over DivStages - 1 stages) from E3, so both
//   end together
//   output register: the word, d*, the confidence and pay_o (held until the next valid pixel).
// Latency: 2 + DivStages + 1 cycles from the inputs (sampled with valid_i) to the output register.
// keep_i = 100 - U is sampled with the pixel at E1; uniqueness_i (E3) and subpixel_i (E2) are read
// directly (constant while a frame is in flight).
module csgm_wta_word #(
  parameter int AggCostW  = csgm_params_pkg::AggCostW,
  parameter int DispIdxW  = csgm_params_pkg::DispIdxW,
  parameter int DivStages = 8,   // register stages of the confidence division (>= 2)
  parameter int PayW      = 1
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 ce_i,
  input  logic [6:0]           keep_i,        // 100 - U
  input  logic [6:0]           uniqueness_i,  // percent, 0 = off
  input  logic                 subpixel_i,
  input  logic                 valid_i,
  input  logic [AggCostW-1:0]  best_i,
  input  logic [AggCostW-1:0]  sec_i,
  input  logic                 sec_ok_i,
  input  logic [DispIdxW-1:0]  bd_i,
  input  logic [AggCostW-1:0]  nba_i,
  input  logic [AggCostW-1:0]  nbb_i,
  input  logic                 has_nb_i,
  input  logic [PayW-1:0]      pay_i,
  output logic                 valid_o,
  output csgm_pkg::disp_word_t word_o,   // 16*d* + delta, or 0xFFFF
  output logic [DispIdxW-1:0]  dint_o,   // d* (also when the word is invalid)
  output logic [7:0]           conf_o,
  output logic [PayW-1:0]      pay_o
);
  localparam int A  = AggCostW;
  localparam int CN = A + 8;   // confidence dividend 255 (S2 - S*)
  localparam int SN = A + 6;   // subpixel dividend and divisor

  // ---- E1 ------------------------------------------------------------------------------------
  logic                v1_q, nb1_q, sec_ok1_q, a_gt_b1_q;
  logic [A-1:0]        gap1_q, best1_q, sec1_q, diff1_q;
  logic [A:0]          sab1_q;
  logic [A+7:0]        lhs1_q, lhs1b_q, rhs01_q, rhs23_q, rhs45_q, rhs6_q;
  logic [DispIdxW-1:0] bd1_q;
  logic [PayW-1:0]     p1_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni)   v1_q <= 1'b0;
    else if (ce_i) v1_q <= valid_i;
  end
  always_ff @(posedge clk_i) begin
    if (ce_i && valid_i) begin
      gap1_q    <= sec_i - best_i;
      best1_q   <= best_i;
      sec1_q    <= sec_i;
      sec_ok1_q <= sec_ok_i;
      sab1_q    <= (A+1)'(nba_i) + (A+1)'(nbb_i);
      a_gt_b1_q <= nba_i > nbb_i;
      diff1_q   <= (nba_i > nbb_i) ? nba_i - nbb_i : nbb_i - nba_i;
      // 100 S* and (100 - U) S2 as shift-and-add (a DSP's input-to-output time is above the
      // stage target on the xc7 model): partial sums here, the totals in E2, the compare in E3
      lhs1_q    <= ((A+8)'(best_i) << 6) + ((A+8)'(best_i) << 5);
      lhs1b_q   <= (A+8)'(best_i) << 2;
      rhs01_q   <= (keep_i[0] ? (A+8)'(sec_i) : '0) + (keep_i[1] ? (A+8)'(sec_i) << 1 : '0);
      rhs23_q   <= (keep_i[2] ? (A+8)'(sec_i) << 2 : '0) + (keep_i[3] ? (A+8)'(sec_i) << 3 : '0);
      rhs45_q   <= (keep_i[4] ? (A+8)'(sec_i) << 4 : '0) + (keep_i[5] ? (A+8)'(sec_i) << 5 : '0);
      rhs6_q    <= keep_i[6] ? (A+8)'(sec_i) << 6 : '0;
      nb1_q     <= has_nb_i;
      bd1_q     <= bd_i;
      p1_q      <= pay_i;
    end
  end

  // ---- E2 ------------------------------------------------------------------------------------
  logic                v2_q, nb2_q, sec_ok2_q, sec_zero2_q, a_gt_b2_q;
  logic [A+7:0]        lhs2_q, rhs2_q;
  logic [CN-1:0]       cnum2_q;
  logic [A-1:0]        sec2_q;
  logic [SN-1:0]       den2_q, d16_2_q;
  logic [DispIdxW-1:0] bd2_q;
  logic [PayW-1:0]     p2_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni)   v2_q <= 1'b0;
    else if (ce_i) v2_q <= v1_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce_i && v1_q) begin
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
  localparam int CPW = 2 + DispIdxW + 1 + 1 + PayW;
  logic                vc_v;
  logic [7:0]          cq;
  logic [CPW-1:0]      vc_pay;
  csgm_divider #(.NumW(CN), .DenW(A), .QuotW(8), .Shift(0), .Stages(DivStages), .PayW(CPW)) u_conf (
    .clk_i, .rst_ni, .ce_i, .valid_i(v2_q), .num_i(cnum2_q), .den_i(sec2_q),
    .pay_i({sec_ok2_q, sec_zero2_q, bd2_q, nb2_q, subpixel_i, p2_q}),
    .valid_o(vc_v), .quot_o(cq), .pay_o(vc_pay)
  );

  // ---- E3 and the subpixel division: q = (16 |a - b| + den) / (2 den), 0..8 ------------------
  logic          v3_q, den_nz3_q, a_gt_b3_q, unique3_q;
  logic [SN-1:0] snum3_q, den3_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni)   v3_q <= 1'b0;
    else if (ce_i) v3_q <= v2_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce_i && v2_q) begin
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
    .clk_i, .rst_ni, .ce_i, .valid_i(v3_q), .num_i(snum3_q), .den_i(den3_q),
    .pay_i({den_nz3_q, a_gt_b3_q, unique3_q}), .valid_o(vs_v), .quot_o(sq), .pay_o(vs_pay)
  );
  logic unused_vs;
  assign unused_vs = vs_v;   // the same beat as vc_v

  // ---- the word and the output register ------------------------------------------------------
  logic                c_sec_ok, c_sec_zero, c_nb, c_subpixel, s_den_nz, s_a_gt_b, s_unique;
  logic [DispIdxW-1:0] c_bd;
  logic [PayW-1:0]     c_p;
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
    if (!rst_ni)   out_valid_q <= 1'b0;
    else if (ce_i) out_valid_q <= vc_v;
  end
  always_ff @(posedge clk_i) begin
    if (ce_i && vc_v) begin
      word_o <= word;
      dint_o <= c_bd;
      conf_o <= conf;
      pay_o  <= c_p;
    end
  end
  assign valid_o = out_valid_q;

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (DivStages < 2) begin : g_param_check
    $error("csgm_wta_word: DivStages must be at least 2");
  end
`endif
`endif
endmodule

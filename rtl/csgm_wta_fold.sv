// Stage `wta` folded over lanes (issue 14, the beat stream of docs/rtl.md "Lane folding"): the
// words of csgm_wta (docs/fixed_point.md s7: lowest disparity wins ties, uniqueness against the
// second best over |d - d*| >= 2, confidence, subpixel with S(d*-1), S(d*+1)) from a pixel that
// arrives as F = MaxDisp / Lanes beats of L = Lanes lanes (beat g: d = g L + i, lane i at
// in_s_i[i*AggCostW +: AggCostW]; in_x_i, in_flags_i repeated on every beat).  The output is a
// beat stream too: F beats per pixel, beat g carrying the pixel's S lanes of beat g (in order) and
// the pixel's word, d*, confidence, x and flags, equal on every beat.  With F = 1 the outputs are
// csgm_wta's, 3 cycles later (the two running registers and the buffer read).
//
// Schedule (global stall: every register on ce, one beat per cycle sustained, no bubbles):
//   pass 1, per beat as it arrives:
//     input register (beat counter g mod F, the active lanes g L + i < num_disp)
//     argmin tree over the L lanes (csgm_argmin, TreeLevels levels per stage: TSL stages)
//     running argmin: beat 0 loads, a later beat replaces it only if strictly smaller (earlier
//     beats have lower d, so they win ties); the beat's lanes are written into slot g of a
//     F-slot buffer; at beat F-1 the pixel's S*, d* and position go to the "done" registers and
//     F beats become ready to read
//   pass 2, the same beats again, read from the buffer on F consecutive cycles as soon as the
//     pixel's last beat is written (a beat g of the next pixel is written no earlier than the
//     cycle that reads slot g of this one, read before write, so F slots suffice; pass 2 has no
//     gaps inside a pixel, whatever the input's idle cycles):
//     buffer read register
//     mask and neighbours: the lanes |d - d*| >= 2; S(d*-1), S(d*+1) if they are in this beat
//     second-best tree over the L lanes (csgm_argmin, TSL stages)
//     running second best (minimum of the beats' minima), the neighbours captured as their beats
//     go by (they may sit in neighbouring beats)
//   the word pipeline of csgm_wta (csgm_wta_word: E1, E2, the divisions, the output register),
//   once per pixel, started by the running registers after beat F-1
//   output: S of pass 2 waits in a delay line (csgm_delay) so that beat 0 reaches the output
//   register together with the pixel's word; beats 1..F-1 follow on the next cycles (the word
//   registers hold until the next pixel's word, F or more cycles later).
// Latency without stalls, beat 0 accepted to beat 0 out: 2F + 2 TSL + DivStages + 6 cycles = beats
// (TSL = ceil(log2 L / TreeLevels)): F - 1 cycles for the rest of the pixel to arrive, 1 + TSL + 1
// of pass 1, 1 + 1 + TSL + 1 of pass 2 to beat F-1 (F - 1 more), 3 + DivStages of the word
// (t_l4: 26, t_l8q: 24, small: 24; csgm_wta: 2 log2 D + 13).  Storage: the F-slot buffer
// (D lanes + D active bits) and a delay line of L lanes x (F + TSL + DivStages + 3) stages.
module csgm_wta_fold #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int Lanes      = csgm_params_pkg::Lanes,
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
  input  logic [Lanes*AggCostW-1:0]   in_s_i,
  input  logic [XW-1:0]               in_x_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,   // 16*d* + delta, or 0xFFFF
  output logic [DispIdxW-1:0]         out_dint_o,   // d* (also when the word is invalid)
  output logic [7:0]                  out_conf_o,
  output logic [Lanes*AggCostW-1:0]   out_s_o,
  output logic [XW-1:0]               out_x_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int L   = Lanes;
  localparam int F   = MaxDisp / Lanes;
  localparam int A   = AggCostW;
  localparam int LW  = L * A;
  localparam int PW  = XW + csgm_pkg::FlagsW;   // position and flags travel together
  localparam int GW  = (F > 1) ? $clog2(F) : 1;   // beat index
  localparam int LIW = (L > 1) ? $clog2(L) : 1;   // lane index
  localparam int LevelsL = (L > 1) ? $clog2(L) : 0;
  localparam int TSL     = (LevelsL + TreeLevels - 1) / TreeLevels;   // stages of an L-lane tree
  localparam int RW  = $clog2(F + 1);   // beats ready to read, 0..F
  localparam int MW  = LW + L;          // a buffer slot: the lanes and their active bits
  localparam int OutDelay = TSL + 1 + (F - 1) + 2 + DivStages + 1;   // mask register to output

  logic ce;
  assign ce         = !out_valid_o || out_ready_i;
  assign in_ready_o = ce;

  // ---- input register, the beat counter and the active lanes ---------------------------------
  // the runtime values enter through registers loaded with the beat they first apply to (they are
  // constant while a frame is in flight)
  logic          v0_q;
  logic [GW-1:0] gin_q, g0_q;
  logic [LW-1:0] s0_q;
  logic [PW-1:0] p0_q;
  logic [L-1:0]  act0_q;
  logic [6:0]    keep_q;   // 100 - U
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      v0_q  <= 1'b0;
      gin_q <= '0;
    end else if (ce) begin
      v0_q <= in_valid_i;
      if (in_valid_i) gin_q <= (32'(gin_q) == F - 1) ? '0 : gin_q + GW'(1);
    end
  end
  always_ff @(posedge clk_i) begin
    if (ce && in_valid_i) begin
      s0_q   <= in_s_i;
      p0_q   <= {in_x_i, in_flags_i};
      g0_q   <= gin_q;
      for (int i = 0; i < L; i++) act0_q[i] <= 32'(gin_q) * L + i < 32'(num_disp_i);
      keep_q <= 7'd100 - uniqueness_i;
    end
  end

  // ---- pass 1: argmin of the beat's active lanes ---------------------------------------------
  logic [L*LIW-1:0] lane_idx;
  for (genvar i = 0; i < L; i++) begin : g_lane_idx
    assign lane_idx[i*LIW +: LIW] = LIW'(i);
  end
  localparam int P1W = LW + L + GW + PW;
  logic            va_v, va_any;
  logic [A-1:0]    va_min;
  logic [LIW-1:0]  va_idx;
  logic [P1W-1:0]  va_pay;
  csgm_argmin #(.N(L), .W(A), .IdxW(LIW), .LevelsPerStage(TreeLevels), .PayW(P1W)) u_best (
    .clk_i, .rst_ni, .ce_i(ce), .valid_i(v0_q), .val_i(s0_q), .idx_i(lane_idx), .en_i(act0_q),
    .pay_i({s0_q, act0_q, g0_q, p0_q}), .valid_o(va_v), .min_o(va_min), .idx_o(va_idx), .any_o(va_any),
    .pay_o(va_pay)
  );
  logic [LW-1:0]  va_s;
  logic [L-1:0]   va_act;
  logic [GW-1:0]  va_g;
  logic [PW-1:0]  va_p;
  assign {va_s, va_act, va_g, va_p} = va_pay;

  // ---- pass 1: the running argmin over the beats, the slot buffer ----------------------------
  logic                va_first, va_last, va_take, b_any_n;
  logic [DispIdxW-1:0] va_d;
  logic [A-1:0]        b_best_n;
  logic [DispIdxW-1:0] b_bd_n;
  logic                b_any_q;
  logic [A-1:0]        b_best_q, done_best_q;
  logic [DispIdxW-1:0] b_bd_q, done_bd_q;
  logic [PW-1:0]       done_p_q;
  always_comb begin
    va_first = va_g == '0;
    va_last  = 32'(va_g) == F - 1;
    va_d     = DispIdxW'(32'(va_g) * L + 32'(va_idx));
    // an earlier beat (lower d) keeps the place unless this beat is strictly smaller
    va_take  = va_first || (va_any && (!b_any_q || va_min < b_best_q));
    b_best_n = va_take ? va_min : b_best_q;
    b_bd_n   = va_take ? va_d : b_bd_q;
    b_any_n  = va_first ? va_any : (b_any_q || va_any);
  end
  always_ff @(posedge clk_i) begin
    if (ce && va_v) begin
      b_best_q <= b_best_n;
      b_bd_q   <= b_bd_n;
      b_any_q  <= b_any_n;
      if (va_last) begin
        done_best_q <= b_best_n;
        done_bd_q   <= b_bd_n;
        done_p_q    <= va_p;
      end
    end
  end
  // beats ready to read (the pixel whose last beat is written), the read slot
  logic          rd;
  logic [RW-1:0] rem_q;
  logic [GW-1:0] rg_q;
  assign rd = rem_q != '0;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      rem_q <= '0;
      rg_q  <= '0;
    end else if (ce) begin
      rem_q <= rem_q + ((va_v && va_last) ? RW'(F) : '0) - (rd ? RW'(1) : '0);
      if (rd) rg_q <= (32'(rg_q) == F - 1) ? '0 : rg_q + GW'(1);
    end
  end
  logic [MW-1:0] slot_rd;
  if (F == 1) begin : g_one
    logic [MW-1:0] slot_q;
    always_ff @(posedge clk_i) begin
      if (ce && va_v) slot_q <= {va_s, va_act};
    end
    assign slot_rd = slot_q;
    logic unused_g;
    assign unused_g = ^{va_g, rg_q};
  end else begin : g_buf
    logic [MW-1:0] slot_q [F];   // slot g: beat g; read before write
    always_ff @(posedge clk_i) begin
      if (ce && va_v) slot_q[va_g] <= {va_s, va_act};
    end
    assign slot_rd = slot_q[rg_q];
  end

  // ---- pass 2: buffer read register ----------------------------------------------------------
  logic                v2_q;
  logic [LW-1:0]       s2_q;
  logic [L-1:0]        act2_q;
  logic [GW-1:0]       g2_q;
  logic [A-1:0]        best2_q;
  logic [DispIdxW-1:0] bd2_q;
  logic [PW-1:0]       p2_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v2_q <= 1'b0;
    else if (ce) v2_q <= rd;
  end
  always_ff @(posedge clk_i) begin
    if (ce && rd) begin
      {s2_q, act2_q} <= slot_rd;
      g2_q    <= rg_q;
      best2_q <= done_best_q;
      bd2_q   <= done_bd_q;
      p2_q    <= done_p_q;
    end
  end

  // ---- pass 2: mask of the second-best lanes and the winner's neighbours in this beat -------
  logic [L-1:0] far;
  logic [A-1:0] sa, sb;
  logic         sa_hit, sb_hit, has_nb;
  always_comb begin
    sa = '0;
    sb = '0;
    sa_hit = 1'b0;
    sb_hit = 1'b0;
    for (int i = 0; i < L; i++) begin
      // lane i is d = g L + i; an AND-OR select of the neighbours (no index arithmetic on S)
      far[i] = act2_q[i] && (32'(g2_q) * L + i + 1 < 32'(bd2_q) || 32'(g2_q) * L + i > 32'(bd2_q) + 1);
      if (32'(g2_q) * L + i + 1 == 32'(bd2_q)) begin
        sa     = sa | s2_q[i*A +: A];
        sa_hit = 1'b1;
      end
      if (32'(g2_q) * L + i == 32'(bd2_q) + 1) begin
        sb     = sb | s2_q[i*A +: A];
        sb_hit = 1'b1;
      end
    end
    has_nb = bd2_q != '0 && 32'(bd2_q) + 2 <= 32'(num_disp_i);
  end
  logic                vm_q, nbm_q, sahm_q, sbhm_q;
  logic [LW-1:0]       sm_q;
  logic [L-1:0]        farm_q;
  logic [GW-1:0]       gm_q;
  logic [A-1:0]        bestm_q, sam_q, sbm_q;
  logic [DispIdxW-1:0] bdm_q;
  logic [PW-1:0]       pm_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) vm_q <= 1'b0;
    else if (ce) vm_q <= v2_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v2_q) begin
      sm_q    <= s2_q;
      farm_q  <= far;
      gm_q    <= g2_q;
      sam_q   <= sa;
      sahm_q  <= sa_hit;
      sbm_q   <= sb;
      sbhm_q  <= sb_hit;
      bestm_q <= best2_q;
      bdm_q   <= bd2_q;
      nbm_q   <= has_nb;
      pm_q    <= p2_q;
    end
  end

  // ---- pass 2: second best of the beat ------------------------------------------------------
  localparam int P2W = 2 * (A + 1) + GW + A + DispIdxW + 1 + PW;
  logic           vb_v, vb_any;
  logic [A-1:0]   vb_min;
  logic [0:0]     vb_idx;
  logic [P2W-1:0] vb_pay;
  csgm_argmin #(.N(L), .W(A), .IdxW(1), .LevelsPerStage(TreeLevels), .PayW(P2W)) u_second (
    .clk_i, .rst_ni, .ce_i(ce), .valid_i(vm_q), .val_i(sm_q), .idx_i({L{1'b0}}), .en_i(farm_q),
    .pay_i({sam_q, sahm_q, sbm_q, sbhm_q, gm_q, bestm_q, bdm_q, nbm_q, pm_q}), .valid_o(vb_v),
    .min_o(vb_min), .idx_o(vb_idx), .any_o(vb_any), .pay_o(vb_pay)
  );
  logic unused_idx;
  assign unused_idx = vb_idx[0];
  logic [A-1:0]        vb_sa, vb_sb, vb_best;
  logic                vb_sah, vb_sbh, vb_nb;
  logic [GW-1:0]       vb_g;
  logic [DispIdxW-1:0] vb_bd;
  logic [PW-1:0]       vb_p;
  assign {vb_sa, vb_sah, vb_sb, vb_sbh, vb_g, vb_best, vb_bd, vb_nb, vb_p} = vb_pay;

  // ---- pass 2: the running second best and neighbours; after beat F-1 the pixel's result -----
  logic                vb_first, vb_last;
  logic                vw_q, sec_ok_q, nb_q;
  logic [A-1:0]        sec_q, nba_q, nbb_q, best_q;
  logic [DispIdxW-1:0] bd_q;
  logic [PW-1:0]       p_q;
  assign vb_first = vb_g == '0;
  assign vb_last  = 32'(vb_g) == F - 1;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) vw_q <= 1'b0;
    else if (ce) vw_q <= vb_v && vb_last;
  end
  always_ff @(posedge clk_i) begin
    if (ce && vb_v) begin
      if (vb_first || (vb_any && (!sec_ok_q || vb_min < sec_q))) sec_q <= vb_min;
      sec_ok_q <= vb_first ? vb_any : (sec_ok_q || vb_any);
      if (vb_first || vb_sah) nba_q <= vb_sa;   // 0 unless S(d*-1) is in this beat
      if (vb_first || vb_sbh) nbb_q <= vb_sb;
      best_q <= vb_best;
      bd_q   <= vb_bd;
      nb_q   <= vb_nb;
      p_q    <= vb_p;
    end
  end

  // ---- the word pipeline and the output registers --------------------------------------------
  logic word_v;
  csgm_wta_word #(.AggCostW(A), .DispIdxW(DispIdxW), .DivStages(DivStages), .PayW(PW)) u_word (
    .clk_i, .rst_ni, .ce_i(ce), .keep_i(keep_q), .uniqueness_i, .subpixel_i,
    .valid_i(vw_q), .best_i(best_q), .sec_i(sec_q), .sec_ok_i(sec_ok_q), .bd_i(bd_q), .nba_i(nba_q),
    .nbb_i(nbb_q), .has_nb_i(nb_q), .pay_i(p_q),
    .valid_o(word_v), .word_o(out_word_o), .dint_o(out_dint_o), .conf_o(out_conf_o),
    .pay_o({out_x_o, out_flags_o})
  );
  // S and the beat's valid from the mask register to the output: the second tree, the running
  // register, the pixel's other F - 1 beats, E1, E2, the division, the output register
  csgm_delay #(.Width(LW), .Depth(OutDelay)) u_s (.clk_i, .ce_i(ce), .d_i(sm_q), .q_o(out_s_o));
  logic [OutDelay-1:0] ov_q;   // stage 0 in bit 0
  always_ff @(posedge clk_i) begin
    if (!rst_ni)   ov_q <= '0;
    else if (ce)   ov_q <= {ov_q[OutDelay-2:0], vm_q};
  end
  assign out_valid_o = ov_q[OutDelay-1];

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (TreeLevels < 1 || DivStages < 2 || Lanes < 1 || F * Lanes != MaxDisp) begin : g_param_check
    $error("csgm_wta_fold: TreeLevels >= 1, DivStages >= 2 and Lanes a divisor of MaxDisp");
  end
`endif
  // the word of a pixel reaches the output registers with the pixel's beat 0
  logic [GW-1:0] og_q;   // beat index of the output
  always_ff @(posedge clk_i) begin
    if (!rst_ni) og_q <= '0;
    else if (out_valid_o && out_ready_i) og_q <= (32'(og_q) == F - 1) ? '0 : og_q + GW'(1);
  end
  always_ff @(posedge clk_i) begin
    if (rst_ni && word_v && (!out_valid_o || og_q != '0)) begin
      $error("csgm_wta_fold: a word without its pixel's beat 0");
    end
  end
  csgm_stream_check #(.Width(16 + DispIdxW + 8 + LW + PW), .Name("wta_fold out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_word_o, out_dint_o, out_conf_o, out_s_o, out_x_o, out_flags_o})
  );
`else
  logic unused_word_v;
  assign unused_word_v = word_v;
`endif
endmodule

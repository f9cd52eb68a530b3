// Stage `aggregate` (docs/fixed_point.md s4-s6): the forward path units (LR, TL, T, TR), the stripe
// buffer, the backward path units (RL, BR, B, BL) and the sum over the paths (NumPaths = 8; with
// NumPaths = 4 only LR, T, RL, B are built).
//
// Forward section, raster order, one pixel per cycle: LR closes its recurrence through a register;
// TL, T, TR read the previous row from one line buffer (read one pixel ahead, so the window holds
// x-1, x, x+1).  The forward sum F, the grey value and the two census words go into the stripe
// buffer (csgm_stripe_rev), which gives each stripe back in backward order (rows bottom to top, each
// right to left) while the next stripe is written at the addresses just read.  Backward section: a
// second cost unit recomputes C from the census words (below), then RL through a register, BR, B,
// BL from a second line buffer holding the row below; the bottom-up paths restart at the first row
// of every pass (docs/fixed_point.md s5, StripeOverlap = 0).
//
// Stripe-buffer word (docs/rtl.md): {grey, cL(j), cR(j - L), F(j)} for raster index j, with the lag
// L = min(MaxDisp - 1, width - 1).  Going right to left, pixel x needs cR(max(x - d, 0)) for d < D:
// the window is a shift register, and the word read with x brings cR(x - L), the one it lacks.  For
// x < L the word is cR(w - L + x) of the row above, collected for that row's first L window words;
// the first row of a pass takes them from the tail, the last L words of the row the forward section
// ended last (it ends the next one only after the pass has started).
// F in the word (docs/fixed_point.md s6): FwdBits = 0 stores F; FwdBits = q > 0 stores
// {m, Q(D-1), ..., Q(0)}, m = min_{d < D} F, Q = min((F - m) >> FwdShift, 2^q - 1), quantised as
// the word is written and expanded to F' = m + (Q << FwdShift) as it is read.
// Output: S(x, y, d) in backward order with the position.  P2e comes from csgm_p2_table.
module csgm_aggregate #(
  parameter int MaxWidth      = csgm_params_pkg::MaxWidth,
  parameter int MaxDisp       = csgm_params_pkg::MaxDisp,
  parameter int CensusBits    = csgm_params_pkg::CensusBits,
  parameter int CostW         = csgm_params_pkg::CostW,
  parameter int PathCostW     = csgm_params_pkg::PathCostW,
  parameter int FwdCostW      = csgm_params_pkg::FwdCostW,
  parameter int FwdBits       = csgm_params_pkg::FwdBits,
  parameter int FwdShift      = csgm_params_pkg::FwdShift,
  parameter int AggCostW      = csgm_params_pkg::AggCostW,
  parameter int NumPaths      = csgm_params_pkg::NumPaths,
  parameter int StripeRows    = csgm_params_pkg::StripeRows,
  parameter int StripeOverlap = csgm_params_pkg::StripeOverlap,
  parameter int RowsInterleave = csgm_params_pkg::RowsInterleave,
  parameter int RowsSkew      = csgm_params_pkg::RowsSkew,
  parameter int PathStages    = csgm_params_pkg::PathStages,   // forward path units (K > 1)
  parameter int Lanes         = csgm_params_pkg::Lanes,        // lane folding (K = 1 only)
  parameter int XW            = csgm_params_pkg::XW,
  parameter int YW            = csgm_params_pkg::YW,
  parameter int DispCountW    = csgm_params_pkg::DispCountW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [XW-1:0]               width_i,
  input  logic [YW-1:0]               height_i,
  input  logic [DispCountW-1:0]       num_disp_i,
  input  logic [PathCostW-1:0]        p1_i,
  input  logic [PathCostW-1:0]        p2_i,
  input  logic                        p2_adaptive_i,
  input  logic                        p2_build_i,    // rebuild the P2 table (between frames)
  output logic                        busy_o,        // table being built: no pixel taken
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  logic [Lanes*CostW-1:0]      in_cost_i,     // a beat: the lanes of one group
  input  logic [CensusBits-1:0]       in_cl_i,
  input  logic [CensusBits-1:0]       in_cr_i,
  input  logic [7:0]                  in_grey_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output logic [Lanes*AggCostW-1:0]   out_s_o,       // a beat: the lanes of one group
  output logic [XW-1:0]               out_x_o,
  output logic [YW-1:0]               out_y_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o    // backward order: sol = x == w-1
);
  localparam int PV  = MaxDisp * PathCostW;  // one path vector
  localparam int PE  = PV + PathCostW;       // path vector and its minimum
  localparam bit P8  = NumPaths == 8;
  localparam int NV  = P8 ? 3 : 1;           // vertical/diagonal paths per pass
  localparam int LBW = 8 + NV * PE;          // line buffer word: grey and the path entries
  localparam int TOff = P8 ? PE : 0;         // offset of the T (B) entry in the word
  // P2 table ports: LR, (TL), T, (TR), RL, (BR), B, (BL)
  localparam int PLR = 0, PTL = 1, PT = P8 ? 2 : 1, PTR = 3;
  localparam int PRL = P8 ? 4 : 2, PBR = 5, PB = P8 ? 6 : 3, PBL = 7;
  localparam int CB  = CensusBits;
  localparam int DLN = (MaxDisp > 1) ? MaxDisp - 1 : 1;  // largest lag L of the stored cR
  localparam bit FQ  = FwdBits > 0;                  // lossy forward sums
  localparam int FSW = FQ ? FwdBits : FwdCostW;      // stored bits per lane
  localparam int FBW = MaxDisp * FSW + (FQ ? FwdCostW : 0);  // F, or {m, Q}
  localparam int SBW = 8 + 2 * CB + FBW;             // stripe-buffer word {grey, cL, cR(j-L), F}
  localparam int LAW = (MaxWidth > 1) ? $clog2(MaxWidth) : 1;
  // lane folding: F = MaxDisp / Lanes beats per pixel, beat g the lanes g L .. g L + L - 1
  localparam int L   = Lanes;
  localparam int F   = MaxDisp / Lanes;
  localparam int GW  = (F > 1) ? $clog2(F) : 1;
  localparam int PVL = L * PathCostW;         // one lane group of a path vector
  // F >= 4: the LR / RL candidates Ls(q) of a beat are formed as the beat before it enters (from
  // registers only: the groups they need are two or more beats old), so neither csgm_path_min's
  // entry nor the vector step selects a group or forms a candidate (docs/rtl.md "Lane folding")
  localparam bit EC  = F >= 4;
  localparam int CW2 = PathCostW + 2;         // width of a candidate
  // F >= 2: the vertical and diagonal units' candidates formed as a beat enters the path stage
  // (csgm_entry_cand), so their first stage only adds, takes minima with the jump and adds
  localparam bit VC  = F > 1;

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (NumPaths != 8 && NumPaths != 4) begin : g_paths_check
    $error("csgm_aggregate: NumPaths must be 4 or 8 (NumPaths = %0d)", NumPaths);
  end
  if (StripeOverlap != 0) begin : g_overlap_check
    $error("csgm_aggregate: the RTL implements StripeOverlap = 0 (docs/rtl.md)");
  end
  if (FwdCostW < PathCostW + (P8 ? 2 : 1) || AggCostW < PathCostW + (P8 ? 3 : 2)) begin : g_width_check
    $error("csgm_aggregate: FwdCostW / AggCostW too narrow");
  end
  if (Lanes < 1 || MaxDisp % Lanes != 0 || (Lanes != MaxDisp && RowsInterleave != 1)) begin : g_lanes_check
    $error("csgm_aggregate: Lanes must divide MaxDisp; folding needs RowsInterleave = 1");
  end
  if (FwdBits < 0 || FwdShift < 0 || (FQ && FwdBits + FwdShift > FwdCostW) || (!FQ && FwdShift != 0))
  begin : g_fwd_bits_check
    $error("csgm_aggregate: FwdBits + FwdShift must be <= FwdCostW (FwdShift = 0 without FwdBits)");
  end
`endif
`endif

  function automatic logic [7:0] absdiff(input logic [7:0] a, input logic [7:0] b);
    absdiff = (a > b) ? a - b : b - a;
  endfunction

  // ---- P2 table ------------------------------------------------------------------------------
  logic [NumPaths*8-1:0]         steps;
  logic [NumPaths*PathCostW-1:0] p2e;
  logic                   tbl_busy;
  csgm_p2_table #(.PathCostW(PathCostW), .NumPorts(NumPaths)) u_p2 (
    .clk_i, .rst_ni,
    .build_i   (p2_build_i),
    .p1_i, .p2_i,
    .adaptive_i(p2_adaptive_i),
    .busy_o    (tbl_busy),
    .step_i    (steps),
    .p2e_o     (p2e)
  );
  assign busy_o = tbl_busy;

  // ---- forward section -----------------------------------------------------------------------
  // RowsInterleave = 1: raster order (g_raster).  RowsInterleave = K > 1: the K-row wavefront
  // (g_wave, docs/rtl.md): csgm_interleave turns the raster input into the wavefront's steps, the
  // path units keep each slot's state K steps deep, csgm_interleave_out turns the result back into
  // raster order.  Either way rs_* is the forward result in raster order, taken by the raster stage
  // (sb_in_q) below.
  logic            rs_valid, rs_fire, ce_r, rs_eol, fwd_empty;
  logic [CB-1:0]   rs_cl, rs_cr;
  logic [7:0]      rs_g;
  logic [MaxDisp*FwdCostW-1:0] rs_fsum;   // F in full (stored as fstore below)
  logic [FwdCostW-1:0] rs_fmin;   // folded: min over the active lanes of rs_fsum, formed over the beats
  logic            v1_q, rev_in_ready;
  assign ce_r    = !v1_q || rev_in_ready;
  assign rs_fire = rs_valid && ce_r;

  if (RowsInterleave == 1) begin : g_raster
    // one beat (lane group) per cycle: F0 holds beat g0_q of a pixel; the pixel's per-pixel state
    // (the window, LR, the line buffer) advances with its last beat (pf0)
    logic ce_f, in_fire, f0, pf0, in_first;
    logic v0_q;
    logic [GW-1:0] gi_q, g0_q;   // beat index at the input and in F0
    assign ce_f       = ce_r;
    assign in_ready_o = ce_f && !tbl_busy;
    assign in_fire    = in_valid_i && in_ready_o;
    assign in_first   = gi_q == '0;
    assign f0         = v0_q && ce_f;
    assign pf0        = f0 && 32'(g0_q) == F - 1;
    if (F > 1) begin : g_beats
      always_ff @(posedge clk_i) begin
        if (!rst_ni) gi_q <= '0;
        else if (in_fire) gi_q <= (32'(gi_q) == F - 1) ? '0 : gi_q + GW'(1);
      end
    end else begin : g_one_beat
      assign gi_q = '0;
    end

    // position of the incoming pixel from its flags
    logic          row0_q, cur_row0;
    logic [XW-1:0] x_q, cur_x, fwd_raddr;
    assign cur_row0  = in_flags_i[csgm_pkg::FlagSof] ? 1'b1 : (in_flags_i[csgm_pkg::FlagSol] ? 1'b0 : row0_q);
    assign cur_x     = in_flags_i[csgm_pkg::FlagSol] ? '0 : x_q + XW'(1);
    assign fwd_raddr = in_flags_i[csgm_pkg::FlagEol] ? '0 : cur_x + XW'(1);
    always_ff @(posedge clk_i) begin
      if (!rst_ni) begin
        row0_q <= 1'b1;
        x_q    <= '0;
      end else if (in_fire && in_first) begin
        row0_q <= cur_row0;
        x_q    <= cur_x;
      end
    end

    // F0: the beat and the previous-row word at x+1
    logic [L*CostW-1:0]       c0_q;
    logic [CB-1:0]            cl0_q, cr0_q;
    logic [7:0]               g0_q8;
    logic                     sol0_q, eol0_q, row00_q;
    logic [XW-1:0]            x0_q;
    logic [LBW-1:0]           fwd_rd, fwd_wr;
    // the line-buffer write (F >= 2: a cycle after Q's last beat, when the minima are complete)
    logic                     fwd_we_in;
    logic [XW-1:0]            fwd_wa_in;
    logic [LBW-1:0]           fwd_wd_in;
    logic [NV*PathCostW-1:0]  mv_f;   // the vertical / diagonal units' lane minima (TL, T, TR)
    logic                     fwd_q2_busy;
    logic                     q2_fire, pq2;   // Q2 (F >= 2): Q's beat a ce_f cycle later
    logic [GW-1:0]            gq2;
    logic [DispCountW-1:0]    base0;   // d of the beat's lane 0
    always_ff @(posedge clk_i) begin
      if (!rst_ni) v0_q <= 1'b0;
      else if (ce_f) v0_q <= in_fire;
    end
    always_ff @(posedge clk_i) begin
      if (in_fire) begin
        c0_q    <= in_cost_i;
        cl0_q   <= in_cl_i;
        cr0_q   <= in_cr_i;
        g0_q8   <= in_grey_i;
        sol0_q  <= in_flags_i[csgm_pkg::FlagSol];
        eol0_q  <= in_flags_i[csgm_pkg::FlagEol];
        g0_q    <= gi_q;
      end
      if (in_fire && in_first) begin
        row00_q <= cur_row0;
        x0_q    <= cur_x;
      end
    end
    assign base0 = DispCountW'(32'(g0_q) * L);
    // Q (F >= 2): the beat one cycle after F0, in the vertical and diagonal path units' register
    // (their Stages = 2): the L-lane minimum, the running minimum, the line-buffer word and the
    // forward sum come from there, advancing with ce_f as F0 does.  F = 1: Q is F0.
    localparam int VS = (F > 1) ? 2 : 1;   // Stages of the T, TL, TR units
    localparam int VML = (F > 1) ? 1 : 0;  // their minima a cycle after L (MinLag)
    logic          q_v, q_fire, pq, eolq;
    logic [GW-1:0] gq;
    logic [7:0]    gq8;
    logic [CB-1:0] clq, crq;
    logic [XW-1:0] xq;
    if (F > 1) begin : g_q
      always_ff @(posedge clk_i) begin
        if (!rst_ni) q_v <= 1'b0;
        else if (ce_f) q_v <= f0;
      end
      always_ff @(posedge clk_i) begin
        if (f0) begin
          gq  <= g0_q;
          gq8 <= g0_q8;
          clq <= cl0_q;
          crq <= cr0_q;
          eolq <= eol0_q;
          xq  <= x0_q;
        end
      end
      assign q_fire = q_v && ce_f;
    end else begin : g_q_is_f0
      assign q_v    = v0_q;
      assign q_fire = f0;
      assign gq     = g0_q;
      assign gq8    = g0_q8;
      assign clq    = cl0_q;
      assign crq    = cr0_q;
      assign eolq   = eol0_q;
      assign xq     = x0_q;
    end
    assign pq = q_fire && 32'(gq) == F - 1;
    // the previous-row words: F = 1, word x+1 is read as pixel x enters; F >= 2 (read ahead), word
    // x+2 as the last beat of pixel x enters, and taken into nx as that beat leaves F0: pixel x+1's
    // beats then find their TR word in a register, and the P2e of every forward path is known (and
    // registered) as a pixel's first beat enters
    logic           fwd_re;
    logic [XW-1:0]  fwd_ra;
    logic [LBW-1:0] sh_rd, tr_src;   // the word shifted into the window at pf0; TR's word
    // the written word: F >= 2, from registers a cycle after the pixel's last beat (the path units'
    // minima do not reach the RAM input; the word is read for the next row, >= 3 pixels later)
    logic           fwd_we;
    logic [XW-1:0]  fwd_wa;
    logic [LBW-1:0] fwd_wd;
    csgm_line_wreg #(.Width(LBW), .XW(XW), .Reg(F > 1)) u_fwd_wreg (
      .clk_i, .rst_ni, .we_i(fwd_we_in), .waddr_i(fwd_wa_in), .wdata_i(fwd_wd_in),
      .we_o(fwd_we), .waddr_o(fwd_wa), .wdata_o(fwd_wd));
    csgm_ram_sdp #(.Depth(MaxWidth), .Width(LBW), .MemStyle(csgm_params_pkg::MemPathLines)) u_fwd_line (
      .clk_i,
      .we_i   (fwd_we),
      .waddr_i(LAW'(fwd_wa)),
      .wdata_i(fwd_wd),
      .re_i   (fwd_re),
      .raddr_i(LAW'(fwd_ra)),
      .rdata_o(fwd_rd)
    );
    if (F > 1) begin : g_read_ahead
      logic [LBW-1:0] nx_q;   // the word of x+1 for every beat of pixel x (taken at pf0 of x-1)
      logic [XW:0]    x2;
      assign x2     = {1'b0, x_q} + (XW+1)'(2);
      assign fwd_re = in_fire && 32'(gi_q) == F - 1;
      assign fwd_ra = (x2 >= {1'b0, width_i}) ? XW'(x2 - {1'b0, width_i}) : XW'(x2);
      always_ff @(posedge clk_i) begin
        if (pf0) nx_q <= fwd_rd;
      end
      assign sh_rd  = nx_q;
      assign tr_src = nx_q;   // from a register: the RAM output does not reach the path units
      logic unused_raddr;
      assign unused_raddr = ^fwd_raddr;
    end else begin : g_read_at_pixel
      assign fwd_re = in_fire && in_first;
      assign fwd_ra = fwd_raddr;
      assign sh_rd  = fwd_rd;
      assign tr_src = fwd_rd;
    end

    // previous-row window: *_r1 at x, *_r2 at x-1, the RAM word at x+1
    logic [7:0]    g_rd, g_r1_q;
    logic [PE-1:0] t_rd, t_r1_q;
    assign g_rd = sh_rd[NV*PE +: 8];
    assign t_rd = sh_rd[TOff +: PE];

    logic [PE-1:0] lr_q;   // L_LR of the previous pixel (and its minimum)
    logic [7:0]    gl_q;   // grey of the previous pixel
    logic [PVL-1:0] l_lr, l_t, p_t;
    logic [PathCostW-1:0] m_lr, m_t, lo_t, hi_t;
    logic [PV-1:0] v_lr, v_t;                 // the pixel's whole vectors (at its last beat)
    logic [PathCostW-1:0] n_lr, n_t;          // and their minima

    // the adaptive P2 of the forward paths: F = 1 from the pixel in F0; F >= 2 from the pixel whose
    // first beat enters (its predecessors' greys: the previous pixel in F0 or done, the previous
    // row's words in the window, in nx and at the RAM output), registered (fp2e)
    logic [NumPaths*PathCostW-1:0] fp2e;
    logic [7:0] st_lr, st_t, st_tl, st_tr;   // the steps' other grey value
    logic [7:0] st_g;                        // the grey of the stepping pixel
    if (F > 1) begin : g_p2e_reg
      logic [NumPaths*PathCostW-1:0] fp2e_q;
      assign st_g  = in_grey_i;
      assign st_lr = v0_q ? g0_q8 : gl_q;
      assign st_t  = v0_q ? g_read_ahead.nx_q[NV*PE +: 8] : g_r1_q;
      assign st_tr = fwd_rd[NV*PE +: 8];
      always_ff @(posedge clk_i) begin
        if (in_fire && in_first) fp2e_q <= p2e;
      end
      assign fp2e = fp2e_q;
    end else begin : g_p2e_now
      assign st_g  = g0_q8;
      assign st_lr = gl_q;
      assign st_t  = g_r1_q;
      assign st_tr = g_rd;
      assign fp2e  = p2e;
    end
    logic unused_fwd_words;   // fields of the two words and P2e ports not used on this side
    assign unused_fwd_words = ^{sh_rd, tr_src, fp2e};
    assign steps[PLR*8 +: 8] = absdiff(st_g, st_lr);
    assign steps[PT*8 +: 8]  = absdiff(st_g, st_t);

    csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_t (
      .vec_i(t_r1_q[PV-1:0]), .g_i(g0_q), .grp_o(p_t), .lo_o(lo_t), .hi_o(hi_t));
    // the vertical / diagonal units' candidates (F >= 2) as a beat enters F0: pend_f, the previous
    // pixel's last beat leaves F0 as this pixel's first enters (the words are then taken from the
    // registers' inputs)
    logic                 pend_f;
    logic [L*CW2-1:0]     cand_t;
    logic [PathCostW-1:0] pm_t;
    assign pend_f = in_first && v0_q && 32'(g0_q) == F - 1;
    if (VC) begin : g_t_cand
      csgm_entry_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .Groups(F), .GW(GW),
                        .W(CW2), .PE(PE)) u_ec_t (
        .clk_i, .en_i(in_fire), .g_i(gi_q), .pend_i(pend_f), .cur_i(t_r1_q), .nxt_i(t_rd), .p1_i,
        .num_disp_i, .cand_o(cand_t), .pmin_o(pm_t));
    end else begin : g_t_now
      assign cand_t = '0;
      assign pm_t   = t_r1_q[PV +: PathCostW];
      logic unused_pend_f;
      assign unused_pend_f = pend_f;
    end
    // the LR minimum: folded (F > 1), decoupled from the vector step (csgm_path_min), so the loop
    // through the register closes without the minimum tree; F = 1: from the path unit
    logic [PathCostW-1:0] m_prev_lr;
    if (EC) begin : g_lr_early
      // the candidates of the beat after the entering one (group ng): groups 0 .. 2 of L(x - 1)
      // from the accumulator (the register lr_q takes L(x - 1) only as its last beat leaves), the
      // others from lr_q
      logic [GW-1:0]        ng;
      logic [PV-1:0]        nvec;
      logic [PVL-1:0]       n_grp;
      logic [PathCostW-1:0] n_lo, n_hi;
      logic [L*CW2-1:0]     n_cand, cand_q, cand0_q;
      assign ng   = (32'(gi_q) == F - 1) ? '0 : gi_q + GW'(1);
      assign nvec = (ng <= GW'(1)) ? {lr_q[PV-1 -: PVL], v_lr[(F-1)*PVL-1:0]} : lr_q[PV-1:0];
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_n (
        .vec_i(nvec), .g_i(ng), .grp_o(n_grp), .lo_o(n_lo), .hi_o(n_hi));
      csgm_path_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .GW(GW), .W(CW2)) u_cand (
        .prev_i(n_grp), .lo_i(n_lo), .hi_i(n_hi), .g_i(ng), .hi_ok_i(1'b1), .p1_i, .num_disp_i,
        .cand_o(n_cand));
      always_ff @(posedge clk_i) begin
        if (in_fire) begin
          cand_q  <= n_cand;    // the entering beat's successor's
          cand0_q <= cand_q;    // the entering beat's, for the path stage
        end
      end
      csgm_path_min #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW),
                      .Lanes(L), .GW(GW), .CandIn(1'b1)) u_min_lr (
        .clk_i, .la_en_i(in_fire), .la_g_i(gi_q), .la_cost_i(in_cost_i), .la_prev_i('0),
        .la_lo_i('0), .la_hi_i('0), .la_cand_i(cand_q), .st_en_i(f0), .st_g_i(g0_q),
        .st_c_top_i('0), .st_hi_i('0), .st_valid_i(!sol0_q), .p1_i,
        .p2e_i(fp2e[PLR*PathCostW +: PathCostW]), .num_disp_i, .m_o(m_prev_lr));
      csgm_path_step #(.CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .W(CW2)) u_lr (
        .cost_i(c0_q), .cand_i(cand0_q), .prev_min_i(m_prev_lr),
        .p2e_i(fp2e[PLR*PathCostW +: PathCostW]), .valid_i(!sol0_q), .lane_base_i(base0),
        .num_disp_i, .l_o(l_lr));
      assign m_lr = '0;   // the accumulator's minimum is not needed (csgm_path_min's m is)
      logic [PathCostW-1:0] unused_lr_min;
      assign unused_lr_min = lr_q[PV +: PathCostW] ^ n_lr;
    end else begin : g_lr_sel
      logic [PVL-1:0]       p_lr;
      logic [PathCostW-1:0] lo_lr, hi_lr;
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_lr (
        .vec_i(lr_q[PV-1:0]), .g_i(g0_q), .grp_o(p_lr), .lo_o(lo_lr), .hi_o(hi_lr));
      if (F > 1) begin : g_lr_min
        logic [PVL-1:0]       la_sel, la_prev;
        logic [PathCostW-1:0] la_lo, la_hi;
        csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_la (
          .vec_i(lr_q[PV-1:0]), .g_i(gi_q), .grp_o(la_sel), .lo_o(la_lo), .hi_o(la_hi));
        // beat 0 enters while L_LR(x - 1) is being completed: its group 0 is in the accumulator
        assign la_prev = (gi_q == '0) ? v_lr[0 +: PVL] : la_sel;
        csgm_path_min #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW),
                        .Lanes(L), .GW(GW)) u_min_lr (
          .clk_i, .la_en_i(in_fire), .la_g_i(gi_q), .la_cost_i(in_cost_i), .la_prev_i(la_prev),
          .la_lo_i(la_lo), .la_hi_i(la_hi), .la_cand_i('0), .st_en_i(f0), .st_g_i(g0_q),
          .st_c_top_i(c0_q[(L-1)*CostW +: CostW]), .st_hi_i(hi_lr), .st_valid_i(!sol0_q), .p1_i,
          .p2e_i(fp2e[PLR*PathCostW +: PathCostW]), .num_disp_i, .m_o(m_prev_lr));
        logic [PathCostW-1:0] unused_lr_min;   // the path unit's own minimum is not needed
        assign unused_lr_min = lr_q[PV +: PathCostW] ^ n_lr;
      end else begin : g_lr_min_unit
        assign m_prev_lr = lr_q[PV +: PathCostW];
      end
      csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(1), .Lanes(L)) u_lr (
        .clk_i, .ce_i(f0),
        .cost_i(c0_q), .prev_i(p_lr), .cand_i('0), .prev_min_i(m_prev_lr),
        .lane_base_i(base0), .nb_lo_i(lo_lr), .nb_hi_i(hi_lr), .valid_i(!sol0_q),
        .p1_i, .p2e_i(fp2e[PLR*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_lr), .min_o(m_lr));
    end
    csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(VS), .Lanes(L),
                    .MinLag(VML), .CandIn(VC)) u_t (
      .clk_i, .ce_i(ce_f),
      .cost_i(c0_q), .prev_i(p_t), .cand_i(cand_t), .prev_min_i(pm_t),
      .lane_base_i(base0), .nb_lo_i(lo_t), .nb_hi_i(hi_t), .valid_i(!row00_q),
      .p1_i, .p2e_i(fp2e[PT*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_t), .min_o(m_t));
    csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_lr (
      .clk_i, .en_i(f0), .g_i(g0_q), .l_i(l_lr), .min_i(m_lr), .full_o(v_lr), .min_o(n_lr));
    csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_t (
      .clk_i, .en_i(q_fire), .g_i(gq), .l_i(l_t), .min_i(VML > 0 ? '0 : m_t), .full_o(v_t), .min_o(n_t));

    logic [L*FwdCostW-1:0] fsum;   // the beat's lanes of F (in Q)
    logic [PVL-1:0]        l_lr_s; // L_LR of the beat in Q
    if (F > 1) begin : g_lr_q
      logic [PVL-1:0] l_lr_q;
      always_ff @(posedge clk_i) begin
        if (f0) l_lr_q <= l_lr;
      end
      assign l_lr_s = l_lr_q;
    end else begin : g_lr_now
      assign l_lr_s = l_lr;
    end
    if (P8) begin : g_diag_fwd
      logic [7:0]    g_r2_q;
      logic [PE-1:0] tl_rd, tr_rd, tl_r1_q, tl_r2_q;
      logic [PVL-1:0] l_tl, l_tr, p_tl, p_tr;
      logic [PathCostW-1:0] m_tl, m_tr, lo_tl, hi_tl, lo_tr, hi_tr, n_tl, n_tr;
      logic [PV-1:0] v_tl, v_tr;
      assign tr_rd = tr_src[2*PE +: PE];
      assign tl_rd = sh_rd[0*PE +: PE];
      assign st_tl = (F > 1 && v0_q) ? g_r1_q : g_r2_q;
      assign steps[PTL*8 +: 8] = absdiff(st_g, st_tl);
      assign steps[PTR*8 +: 8] = absdiff(st_g, st_tr);
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_tl (
        .vec_i(tl_r2_q[PV-1:0]), .g_i(g0_q), .grp_o(p_tl), .lo_o(lo_tl), .hi_o(hi_tl));
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_tr (
        .vec_i(tr_rd[PV-1:0]), .g_i(g0_q), .grp_o(p_tr), .lo_o(lo_tr), .hi_o(hi_tr));
      logic [L*CW2-1:0]     cand_tl, cand_tr;
      logic [PathCostW-1:0] pm_tl, pm_tr;
      if (VC) begin : g_diag_cand
        csgm_entry_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .Groups(F), .GW(GW),
                          .W(CW2), .PE(PE)) u_ec_tl (
          .clk_i, .en_i(in_fire), .g_i(gi_q), .pend_i(pend_f), .cur_i(tl_r2_q), .nxt_i(tl_r1_q), .p1_i,
          .num_disp_i, .cand_o(cand_tl), .pmin_o(pm_tl));
        csgm_entry_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .Groups(F), .GW(GW),
                          .W(CW2), .PE(PE)) u_ec_tr (
          .clk_i, .en_i(in_fire), .g_i(gi_q), .pend_i(pend_f), .cur_i(tr_rd), .nxt_i(fwd_rd[2*PE +: PE]), .p1_i,
          .num_disp_i, .cand_o(cand_tr), .pmin_o(pm_tr));
      end else begin : g_diag_now
        assign cand_tl = '0;
        assign cand_tr = '0;
        assign pm_tl   = tl_r2_q[PV +: PathCostW];
        assign pm_tr   = tr_rd[PV +: PathCostW];
      end
      csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(VS), .Lanes(L),
                      .MinLag(VML), .CandIn(VC)) u_tl (
        .clk_i, .ce_i(ce_f),
        .cost_i(c0_q), .prev_i(p_tl), .cand_i(cand_tl), .prev_min_i(pm_tl),
        .lane_base_i(base0), .nb_lo_i(lo_tl), .nb_hi_i(hi_tl), .valid_i(!row00_q && !sol0_q),
        .p1_i, .p2e_i(fp2e[PTL*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_tl), .min_o(m_tl));
      csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(VS), .Lanes(L),
                      .MinLag(VML), .CandIn(VC)) u_tr (
        .clk_i, .ce_i(ce_f),
        .cost_i(c0_q), .prev_i(p_tr), .cand_i(cand_tr), .prev_min_i(pm_tr),
        .lane_base_i(base0), .nb_lo_i(lo_tr), .nb_hi_i(hi_tr), .valid_i(!row00_q && !eol0_q),
        .p1_i, .p2e_i(fp2e[PTR*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_tr), .min_o(m_tr));
      csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_tl (
        .clk_i, .en_i(q_fire), .g_i(gq), .l_i(l_tl), .min_i(VML > 0 ? '0 : m_tl), .full_o(v_tl), .min_o(n_tl));
      csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_tr (
        .clk_i, .en_i(q_fire), .g_i(gq), .l_i(l_tr), .min_i(VML > 0 ? '0 : m_tr), .full_o(v_tr), .min_o(n_tr));
      assign fwd_wr = {gq8, n_tr, v_tr, n_t, v_t, n_tl, v_tl};
      assign mv_f   = {m_tr, m_t, m_tl};
      always_ff @(posedge clk_i) begin
        if (pf0) begin
          g_r2_q  <= g_r1_q;
          tl_r2_q <= tl_r1_q;
          tl_r1_q <= tl_rd;
        end
      end
      always_comb begin
        for (int d = 0; d < L; d++) begin
          fsum[d*FwdCostW +: FwdCostW] = FwdCostW'(l_lr_s[d*PathCostW +: PathCostW]) +
                                         FwdCostW'(l_tl[d*PathCostW +: PathCostW]) +
                                         FwdCostW'(l_t[d*PathCostW +: PathCostW]) +
                                         FwdCostW'(l_tr[d*PathCostW +: PathCostW]);
        end
      end
    end else begin : g_axis_fwd
      logic unused_eol0;   // only TR needs the row end (and TL the step)
      assign unused_eol0 = eol0_q ^ (^st_tl) ^ (^st_tr);
      assign st_tl = '0;
      assign fwd_wr = {gq8, n_t, v_t};
      assign mv_f   = m_t;
      always_comb begin
        for (int d = 0; d < L; d++) begin
          fsum[d*FwdCostW +: FwdCostW] = FwdCostW'(l_lr_s[d*PathCostW +: PathCostW]) +
                                         FwdCostW'(l_t[d*PathCostW +: PathCostW]);
        end
      end
    end
    // the line-buffer word: F = 1 as Q's last beat leaves; F >= 2 a cycle later (Q2, one ce_f cycle
    // after Q, where the units' minima arrive: their trees' second half), with the running minima
    // of the word formed there and its other fields held from Q's last beat (the next pixel's last
    // beat is F >= 2 cycles later)
    if (F > 1) begin : g_fwd_min_lag
      logic                    q2_v;
      logic [LBW-1:0]          wh_q;
      logic [XW-1:0]           xh_q;
      logic [NV*PathCostW-1:0] nv2;
      always_ff @(posedge clk_i) begin
        if (!rst_ni) q2_v <= 1'b0;
        else if (ce_f) q2_v <= q_v;
      end
      always_ff @(posedge clk_i) begin
        if (ce_f) gq2 <= gq;
        if (pq) begin
          wh_q <= fwd_wr;   // (its minima fields are zero here: the accumulators' are not used)
          xh_q <= xq;
        end
      end
      assign q2_fire = q2_v && ce_f;
      csgm_run_min #(.Width(PathCostW), .N(NV), .Groups(F)) u_run_f (
        .clk_i, .en_i(q2_fire), .first_i(gq2 == '0), .min_i(mv_f), .min_o(nv2));
      always_comb begin
        fwd_wd_in = wh_q;
        for (int k = 0; k < NV; k++) fwd_wd_in[k*PE + PV +: PathCostW] = nv2[k*PathCostW +: PathCostW];
      end
      assign pq2       = q2_fire && 32'(gq2) == F - 1;
      assign fwd_we_in = pq2;
      assign fwd_wa_in = xh_q;
      assign fwd_q2_busy = q2_v;
    end else begin : g_fwd_min_now
      assign q2_fire   = 1'b0;
      assign pq2       = 1'b0;
      assign gq2       = '0;
      assign fwd_we_in = pq;
      assign fwd_wa_in = xq;
      assign fwd_wd_in = fwd_wr;
      assign fwd_q2_busy = 1'b0;
      logic unused_mv_f;
      assign unused_mv_f = (^mv_f) ^ q2_fire ^ pq2 ^ (^gq2);
    end
    // the pixel's F, and (lossy sums) its minimum over the active lanes as a running minimum of
    // each beat's L-lane minimum
    logic [FwdCostW-1:0] fmin_run;
    logic [MaxDisp*FwdCostW-1:0] f_full;
    if (FQ && F > 1) begin : g_fbmin
      // the beat's L-lane tree over two stages, as the units' minima: LVf / 2 levels in Q, the rest
      // and the running minimum in Q2
      localparam int LVf = (L > 1) ? $clog2(L) : 1;
      localparam int NpL = 1 << LVf;
      localparam int NRf = NpL >> (LVf / 2);   // nodes registered after Q's levels
      logic [FwdCostW-1:0] ft [1:2*NpL-1];
      logic [FwdCostW-1:0] fp_q [NRf];
      logic [FwdCostW-1:0] fs [1:2*NRf-1];
      logic [FwdCostW-1:0] fbmin;
      always_comb begin
        for (int i = 0; i < NpL; i++) begin
          ft[NpL + i] = (i < L && 32'(gq) * L + 32'(i) < 32'(num_disp_i)) ? fsum[(i % L)*FwdCostW +: FwdCostW] : '1;
        end
        for (int i = NpL - 1; i >= 1; i--) begin
          ft[i] = (i >= NRf && ft[2*i] < ft[2*i+1]) ? ft[2*i] : ft[2*i+1];
        end
      end
      always_ff @(posedge clk_i) begin
        if (ce_f) begin
          for (int k = 0; k < NRf; k++) fp_q[k] <= ft[NRf + k];
        end
      end
      always_comb begin
        for (int k = 0; k < NRf; k++) fs[NRf + k] = fp_q[k];
        for (int i = NRf - 1; i >= 1; i--) fs[i] = (fs[2*i] < fs[2*i+1]) ? fs[2*i] : fs[2*i+1];
        fbmin = fs[1];   // the Q2 beat's minimum
      end
      csgm_run_min #(.Width(FwdCostW), .N(1), .Groups(F)) u_run_fmin (
        .clk_i, .en_i(q2_fire), .first_i(gq2 == '0), .min_i(fbmin), .min_o(fmin_run));
    end else begin : g_no_fbmin
      assign fmin_run = '0;
    end
    logic [FwdCostW-1:0] unused_facc_min;   // (the running minimum is csgm_run_min's, in Q2)
    csgm_lane_acc #(.Width(FwdCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(FwdCostW)) u_acc_f (
      .clk_i, .en_i(q_fire), .g_i(gq), .l_i(fsum), .min_i('0), .full_o(f_full), .min_o(unused_facc_min));

    always_ff @(posedge clk_i) begin
      if (pf0) begin
        lr_q    <= {n_lr, v_lr};
        gl_q    <= g0_q8;
        g_r1_q  <= g_rd;
        t_r1_q  <= t_rd;
      end
    end
    if (FQ && F > 1) begin : g_z
      // Z (lossy sums, folded): the pixel's F registered after its last beat in Q, its minimum after
      // that beat in Q2 (Z is valid from there: the next pixel's F comes F >= 2 cycles after);
      // the subtract and clamp of the quantiser work from there
      logic z_v, eolz;
      logic [MaxDisp*FwdCostW-1:0] fz_q;
      logic [FwdCostW-1:0] mz_q;
      logic [7:0]    gz8;
      logic [CB-1:0] clz, crz;
      always_ff @(posedge clk_i) begin
        if (!rst_ni) z_v <= 1'b0;
        else if (ce_f) z_v <= pq2;
      end
      always_ff @(posedge clk_i) begin
        if (pq2) mz_q <= fmin_run;
        if (pq) begin
          fz_q <= f_full;
          gz8  <= gq8;
          clz  <= clq;
          crz  <= crq;
          eolz <= eolq;
        end
      end
      assign rs_valid  = z_v;
      assign rs_fsum   = fz_q;
      assign rs_fmin   = mz_q;
      assign rs_g      = gz8;
      assign rs_cl     = clz;
      assign rs_cr     = crz;
      assign rs_eol    = eolz;
      assign fwd_empty = !v0_q && !q_v && !z_v && !fwd_q2_busy;
    end else begin : g_no_z
      logic [FwdCostW-1:0] unused_fmin;
      assign unused_fmin = fmin_run;
      assign rs_valid  = q_v && 32'(gq) == F - 1;
      assign rs_fsum   = f_full;
      assign rs_fmin   = '0;
      assign rs_g      = gq8;
      assign rs_cl     = clq;
      assign rs_cr     = crq;
      assign rs_eol    = eolq;
      assign fwd_empty = !v0_q && !q_v && !fwd_q2_busy;
    end
  end else begin : g_wave
    // the K-row wavefront: path units LR (P), TL (Q), T (V), TR (R) of csgm_interleave_paths
    logic [4*8-1:0]         w_steps;
    logic [4*PathCostW-1:0] w_p2e;
    logic                   w_idle, w_ready;
    csgm_interleave_paths #(.MaxWidth(MaxWidth), .MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW),
                            .SumW(FwdCostW), .NumPaths(NumPaths), .StripeRows(StripeRows), .K(RowsInterleave),
                            .Skew(RowsSkew), .PathStages(PathStages), .XW(XW), .YW(YW), .DispCountW(DispCountW),
                            .PayW(8 + 2 * CB), .Passes(1'b0)) u_wave (
      .clk_i, .rst_ni, .width_i, .height_i, .num_disp_i, .p1_i, .steps_o(w_steps), .p2e_i(w_p2e),
      .in_valid_i(in_valid_i && !tbl_busy), .in_ready_o(w_ready), .in_cost_i, .in_grey_i,
      .in_pay_i({in_grey_i, in_cl_i, in_cr_i}),
      .out_valid_o(rs_valid), .out_ready_i(ce_r), .out_sum_o(rs_fsum), .out_pay_o({rs_g, rs_cl, rs_cr}),
      .idle_o(w_idle)
    );
    assign in_ready_o = w_ready && !tbl_busy;
    logic unused_in_flags;   // the interleave buffer counts positions itself
    assign unused_in_flags = ^in_flags_i;
    assign steps[PLR*8 +: 8] = w_steps[0*8 +: 8];
    assign steps[PT*8 +: 8]  = w_steps[2*8 +: 8];
    if (P8) begin : g_diag_ports
      assign steps[PTL*8 +: 8] = w_steps[1*8 +: 8];
      assign steps[PTR*8 +: 8] = w_steps[3*8 +: 8];
      assign w_p2e = {p2e[PTR*PathCostW +: PathCostW], p2e[PT*PathCostW +: PathCostW],
                      p2e[PTL*PathCostW +: PathCostW], p2e[PLR*PathCostW +: PathCostW]};
    end else begin : g_axis_ports
      logic [15:0] unused_steps;
      assign unused_steps = {w_steps[1*8 +: 8], w_steps[3*8 +: 8]};
      assign w_p2e = {PathCostW'(0), p2e[PT*PathCostW +: PathCostW], PathCostW'(0), p2e[PLR*PathCostW +: PathCostW]};
    end
    // the end of a row in raster order, for the tail below
    logic [XW-1:0] rx_q;
    always_ff @(posedge clk_i) begin
      if (!rst_ni) rx_q <= '0;
      else if (rs_fire) rx_q <= (rx_q == width_i - XW'(1)) ? '0 : rx_q + XW'(1);
    end
    assign rs_eol    = rx_q == width_i - XW'(1);
    assign rs_fmin   = '0;   // never folded: the quantiser forms its minimum
    assign fwd_empty = w_idle;
  end

  // F as stored: as it is, or quantised against its minimum over the active lanes
  logic [FBW-1:0] fstore;
  if (FQ) begin : g_fwd_quant
    localparam int Np = 1 << $clog2(MaxDisp);
    logic [FwdCostW-1:0] t [1:2*Np-1];
    logic [FwdCostW-1:0] fdiff, fm;
    always_comb begin
      for (int i = 0; i < Np; i++) begin
        t[Np + i] = (i < MaxDisp && 32'(i) < 32'(num_disp_i)) ? rs_fsum[(i % MaxDisp)*FwdCostW +: FwdCostW] : '1;
      end
      for (int i = Np - 1; i >= 1; i--) begin
        t[i] = (t[2*i] < t[2*i+1]) ? t[2*i] : t[2*i+1];
      end
      fm = (F > 1) ? rs_fmin : t[1];   // folded: formed over the beats (g_raster.g_z)
      fstore[MaxDisp*FwdBits +: FwdCostW] = fm;
      for (int d = 0; d < MaxDisp; d++) begin
        fdiff = (rs_fsum[d*FwdCostW +: FwdCostW] - fm) >> FwdShift;
        if (32'(d) >= 32'(num_disp_i))        fstore[d*FwdBits +: FwdBits] = '0;
        else if (fdiff > FwdCostW'((1 << FwdBits) - 1)) fstore[d*FwdBits +: FwdBits] = '1;
        else                                  fstore[d*FwdBits +: FwdBits] = fdiff[FwdBits-1:0];
      end
    end
  end else begin : g_fwd_full
    logic [FwdCostW-1:0] unused_rs_fmin;
    assign unused_rs_fmin = rs_fmin;
    assign fstore = rs_fsum;
  end

  // the lag L and the stored cR: dl_q[k] = cR(j-1-k) of the raster stream; at a row end the tail
  // takes the row's last words, tail_q[d] = cR(w-1-d)
  // (a per-frame constant from width_i: the tap of dl_q that crd takes is kept one-hot, lag_oh_q,
  // so no index arithmetic is on the path to the stripe-buffer input)
  logic [XW-1:0]      lag_q, lag_w;
  logic [DLN-1:0]     lag_oh_q;   // bit k: L = k + 1
  logic [DLN*CB-1:0]  dl_q, dl_d, tail_q;
  logic [CB-1:0]      crd;
  assign lag_w = (width_i - XW'(1) < XW'(MaxDisp - 1)) ? width_i - XW'(1) : XW'(MaxDisp - 1);
  always_ff @(posedge clk_i) begin
    lag_q <= lag_w;
    for (int k = 0; k < DLN; k++) lag_oh_q[k] <= lag_w == XW'(k + 1);
  end
  if (DLN > 1) begin : g_dl_shift
    assign dl_d = {dl_q[0 +: (DLN-1)*CB], rs_cr};
  end else begin : g_dl_one
    assign dl_d = rs_cr;
  end
  always_comb begin
    crd = (lag_q == '0) ? rs_cr : '0;
    for (int k = 0; k < DLN; k++) crd = crd | (lag_oh_q[k] ? dl_q[k*CB +: CB] : '0);
  end

  logic [SBW-1:0] sb_in_q;
  always_ff @(posedge clk_i) begin
    if (rs_fire) begin
      sb_in_q <= {rs_g, rs_cl, crd, fstore};
      dl_q    <= dl_d;
      if (rs_eol) tail_q <= dl_d;
    end
  end
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v1_q <= 1'b0;
    else if (ce_r) v1_q <= rs_valid;
  end

  // ---- stripe buffer -------------------------------------------------------------------------
  logic                        a_valid, ce_c, a_fire;
  logic                        ce_c0;   // the beat register C0 (F >= 2) takes a beat; F = 1: ce_c
  logic [SBW-1:0]              a_data;
  logic [XW-1:0]               a_x;
  logic [YW-1:0]               a_y;
  logic [csgm_pkg::FlagsW-1:0] a_flags;
  logic                        a_row0;
  logic                        unused_rd_fire;
  logic [XW-1:0]               unused_rd_x;
  csgm_stripe_rev #(.Width(SBW), .MaxWidth(MaxWidth), .StripeRows(StripeRows), .XW(XW), .YW(YW),
                    .WriteRaster(1'b1), .MemStyle(csgm_params_pkg::MemStripe)) u_stripe (
    .clk_i, .rst_ni, .width_i, .height_i,
    .in_valid_i(v1_q), .in_ready_o(rev_in_ready), .in_data_i(sb_in_q),
    .out_valid_o(a_valid), .out_ready_i(ce_c0 && c_last), .out_data_o(a_data), .out_x_o(a_x), .out_y_o(a_y),
    .out_flags_o(a_flags), .out_pass_row0_o(a_row0), .rd_fire_o(unused_rd_fire), .rd_x_o(unused_rd_x)
  );

  // ---- backward section ----------------------------------------------------------------------
  // RowsInterleave = 1: the path stage in backward order (g_bwd_raster); K > 1: every pass on the
  // K-row wavefront (g_bwd_wave, csgm_interleave_paths with Passes).  s_*: the sum and the
  // position in backward order, into the output register.
  logic out_valid_q, vc_q, ce_b, c_take, s_valid, bwd_empty;
  logic [L*AggCostW-1:0]       ssum;   // the beat's lanes of S
  logic [XW-1:0]               s_x;
  logic [YW-1:0]               s_y;
  logic [csgm_pkg::FlagsW-1:0] s_flags;
  assign ce_b   = !out_valid_q || out_ready_i;
  assign ce_c   = !vc_q || c_take;
  // lane folding: the stripe buffer's word of a pixel stays at its output for the pixel's F beats
  // (gc_q: the beat made from it next); it is taken (a_fire) with the last
  logic [GW-1:0] gc_q;
  logic          c_last, c_beat;
  assign c_last  = 32'(gc_q) == F - 1;
  assign c_beat  = a_valid && ce_c0;
  assign a_fire  = c_beat && c_last;
  if (F > 1) begin : g_c_beats
    always_ff @(posedge clk_i) begin
      if (!rst_ni) gc_q <= '0;
      else if (c_beat) gc_q <= c_last ? '0 : gc_q + GW'(1);
    end
  end else begin : g_c_one_beat
    assign gc_q = '0;
  end

  // C: the second cost unit (window of cR, see the header), one register stage
  logic [FBW-1:0]     a_fwd;
  logic [MaxDisp*FwdCostW-1:0] a_fexp;   // F, or F' = m + (Q << FwdShift) (0 above num_disp)
  logic [CB-1:0]      a_crd, a_cl;
  logic [7:0]         a_g;
  logic               a_sol;
  logic [MaxDisp*CB-1:0] win_q, win_d;
  logic [DLN*CB-1:0]  next_q;
  assign a_fwd = a_data[0 +: FBW];
  assign a_crd = a_data[FBW +: CB];
  assign a_cl  = a_data[FBW + CB +: CB];
  assign a_g   = a_data[FBW + 2*CB +: 8];
  assign a_sol = a_flags[csgm_pkg::FlagSol];   // x = w-1: a row starts
  if (FQ) begin : g_fwd_expand
    logic [FwdCostW-1:0] a_fmin;
    assign a_fmin = a_fwd[MaxDisp*FwdBits +: FwdCostW];
    always_comb begin
      for (int d = 0; d < MaxDisp; d++) begin
        a_fexp[d*FwdCostW +: FwdCostW] = (32'(d) < 32'(num_disp_i)) ?
            a_fmin + (FwdCostW'(a_fwd[d*FwdBits +: FwdBits]) << FwdShift) : '0;
      end
    end
  end else begin : g_fwd_as_is
    assign a_fexp = a_fwd;
  end

  // L - x (XW + 1 bits, negative: its top bit), one subtract for the window's compares with x
  logic [XW:0] lag_ax;
  assign lag_ax = {1'b0, lag_q} - {1'b0, a_x};
  for (genvar d = 0; d < MaxDisp; d++) begin : g_win
    if (d < MaxDisp - 1) begin : g_near
      // a row start: the collected words (the tail in the first row of a pass), then the read word
      assign win_d[d*CB +: CB] = !a_sol ? win_q[(d+1)*CB +: CB] :
                                 (XW'(d) < lag_q) ? (a_row0 ? tail_q[d*CB +: CB] : next_q[d*CB +: CB]) : a_crd;
    end else begin : g_far
      // the far end takes the read word while it is cR(x - (D-1)), then holds cR(0)
      assign win_d[d*CB +: CB] = (a_sol || lag_ax[XW] || lag_ax == '0) ? a_crd : win_q[d*CB +: CB];
    end
  end
  logic unused_win0;   // slot 0 is only ever replaced
  assign unused_win0 = ^win_q[0 +: CB];
  // x < L: the read word is window word L-1-x of the next row
  for (genvar k = 0; k < DLN; k++) begin : g_next
    always_ff @(posedge clk_i) begin
      if (a_fire && lag_ax == (XW+1)'(k + 1)) next_q[k*CB +: CB] <= a_crd;
    end
  end

  function automatic logic [CostW-1:0] popcount(input logic [CB-1:0] v);
    popcount = '0;
    for (int b = 0; b < CB; b++) popcount = popcount + CostW'(v[b]);
  endfunction
  // the beat's lanes: L popcounts on the window's group gc_q, and F' of those lanes
  logic [L*CB-1:0]       win_g;
  logic [L*FwdCostW-1:0] fexp_g;
  logic [CB-1:0]         unused_wlo, unused_whi;
  logic [FwdCostW-1:0]   unused_flo, unused_fhi;
  csgm_lane_sel #(.Width(CB), .Lanes(L), .Groups(F), .GW(GW)) u_sel_win (
    .vec_i(win_d), .g_i(gc_q), .grp_o(win_g), .lo_o(unused_wlo), .hi_o(unused_whi));
  csgm_lane_sel #(.Width(FwdCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_fexp (
    .vec_i(a_fexp), .g_i(gc_q), .grp_o(fexp_g), .lo_o(unused_flo), .hi_o(unused_fhi));
  logic [L*CostW-1:0] cost_a;
  always_comb begin
    for (int i = 0; i < L; i++) begin
      cost_a[i*CostW +: CostW] = (32'(gc_q) * L + 32'(i) < 32'(num_disp_i)) ? popcount(a_cl ^ win_g[i*CB +: CB]) : '0;
    end
  end

  // C0 (F >= 2): the beat's costs, F' and fields registered once more before the C registers, so
  // that the popcounts and the RL minimum's part of U (csgm_path_min, formed as a beat enters the
  // C registers) are in different cycles.  F = 1: wires.
  logic                        ci_valid, ci_take, ci_first;
  logic [L*CostW-1:0]          ci_cost;
  logic [L*FwdCostW-1:0]       ci_f;
  logic [GW-1:0]               ci_g;
  logic [7:0]                  ci_grey;
  logic [XW-1:0]               ci_x;
  logic [YW-1:0]               ci_y;
  logic [csgm_pkg::FlagsW-1:0] ci_flags;
  logic                        ci_row0;
  if (F > 1) begin : g_c0
    logic vc0_q;
    assign ce_c0 = !vc0_q || ce_c;
    always_ff @(posedge clk_i) begin
      if (!rst_ni) vc0_q <= 1'b0;
      else if (ce_c0) vc0_q <= a_valid;
    end
    always_ff @(posedge clk_i) begin
      if (c_beat) begin
        ci_cost  <= cost_a;
        ci_f     <= fexp_g;
        ci_g     <= gc_q;
        ci_grey  <= a_g;
        ci_x     <= a_x;
        ci_y     <= a_y;
        ci_flags <= a_flags;
        ci_row0  <= a_row0;
      end
    end
    assign ci_valid = vc0_q;
  end else begin : g_c0_wires
    assign ce_c0    = ce_c;
    assign ci_valid = a_valid;
    assign ci_cost  = cost_a;
    assign ci_f     = fexp_g;
    assign ci_g     = gc_q;
    assign ci_grey  = a_g;
    assign ci_x     = a_x;
    assign ci_y     = a_y;
    assign ci_flags = a_flags;
    assign ci_row0  = a_row0;
  end
  assign ci_take  = ci_valid && ce_c;
  assign ci_first = ci_take && ci_g == '0;   // (used where F >= 2: the backward P2e)
  logic unused_ci_first;
  assign unused_ci_first = ci_first;

  logic [L*CostW-1:0]          cb;
  logic [L*FwdCostW-1:0]       fb;
  logic [GW-1:0]               gb0;   // beat index of the path stage's beat
  logic [7:0]                  gb;
  logic [XW-1:0]               b0_x;
  logic [YW-1:0]               b0_y;
  logic [csgm_pkg::FlagsW-1:0] b0_flags;
  logic                        b0_row0;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) vc_q <= 1'b0;
    else if (ce_c) vc_q <= ci_valid;
  end
  always_ff @(posedge clk_i) begin
    if (a_fire) win_q <= win_d;
    if (ci_take) begin
      cb       <= ci_cost;
      fb       <= ci_f;
      gb0      <= ci_g;
      gb       <= ci_grey;
      b0_x     <= ci_x;
      b0_y     <= ci_y;
      b0_flags <= ci_flags;
      b0_row0  <= ci_row0;
    end
  end

  if (RowsInterleave == 1) begin : g_bwd_raster
    logic vb1_q, b0, pb0;
    assign c_take = ce_b;
    assign b0     = vc_q && ce_b;
    assign pb0    = b0 && 32'(gb0) == F - 1;   // the pixel's last beat
    // B1 (F >= 2): the beat in the B, BR, BL units' register (their Stages = 2, advancing with
    // ce_b): their minima, running minima and line-buffer word come from there.  F = 1: the path stage.
    localparam int BVS = (F > 1) ? 2 : 1;
    localparam int BML = (F > 1) ? 1 : 0;   // their minima a cycle after L (MinLag)
    logic [XW-1:0] x1_q;   // the beat's position in B1 (registered with the other B1 fields below)
    logic          bq_fire, pbq;
    logic [GW-1:0] gbq;
    logic [7:0]    gbq8;
    logic [XW-1:0] xbq;
    if (F > 1) begin : g_b1
      logic [GW-1:0] gb1_q;
      logic [7:0]    gbg1_q;
      always_ff @(posedge clk_i) begin
        if (b0) begin
          gb1_q  <= gb0;
          gbg1_q <= gb;
        end
      end
      assign bq_fire = vb1_q && ce_b;
      assign gbq     = gb1_q;
      assign gbq8    = gbg1_q;
      assign xbq     = x1_q;
    end else begin : g_b1_is_b0
      assign bq_fire = b0;
      assign gbq     = gb0;
      assign gbq8    = gb;
      assign xbq     = b0_x;
    end
    assign pbq = bq_fire && 32'(gbq) == F - 1;
    // the row-below line buffer: F = 1, word x-1 is read as pixel x's beat enters the C registers
    // (in step with it); F >= 2 (read ahead, as the forward section's), word x-2 as the last beat of
    // pixel x enters them, and taken into bnx as that beat leaves the path stage: BL's word comes from
    // a register, and the P2e of every backward path is known (and registered) as a pixel's first
    // beat enters the C registers
    logic           bwd_re;
    logic [XW-1:0]  bwd_ra;
    logic [LBW-1:0] bwd_rd, bwd_wr, bsh_rd, bl_src;   // the word shifted in at pb0; BL's word
    // the line-buffer write (F >= 2: a cycle after B1's last beat, when the minima are complete)
    logic                    bwd_we_in, bwd_b2_busy;
    logic [XW-1:0]           bwd_wa_in;
    logic [LBW-1:0]          bwd_wd_in;
    logic [NV*PathCostW-1:0] mv_b;   // the vertical / diagonal units' lane minima (BL, B, BR)
    logic [DispCountW-1:0] base_b;
    assign base_b    = DispCountW'(32'(gb0) * L);
    logic           bwd_we;
    logic [XW-1:0]  bwd_wa;
    logic [LBW-1:0] bwd_wd;
    csgm_line_wreg #(.Width(LBW), .XW(XW), .Reg(F > 1)) u_bwd_wreg (
      .clk_i, .rst_ni, .we_i(bwd_we_in), .waddr_i(bwd_wa_in), .wdata_i(bwd_wd_in),
      .we_o(bwd_we), .waddr_o(bwd_wa), .wdata_o(bwd_wd));
    csgm_ram_sdp #(.Depth(MaxWidth), .Width(LBW), .MemStyle(csgm_params_pkg::MemPathLines)) u_bwd_line (
      .clk_i,
      .we_i   (bwd_we),
      .waddr_i(LAW'(bwd_wa)),
      .wdata_i(bwd_wd),
      .re_i   (bwd_re),
      .raddr_i(LAW'(bwd_ra)),
      .rdata_o(bwd_rd)
    );
    if (F > 1) begin : g_bwd_read_ahead
      logic [LBW-1:0] bnx_q;   // the word of x-1 for every beat of pixel x (taken at pb0 of x+1)
      assign bwd_re = a_fire;
      // the word the next pixel in backward order needs: x - 2 modulo the width (width >= 5)
      assign bwd_ra = (a_x >= XW'(2)) ? a_x - XW'(2) : a_x + width_i - XW'(2);
      always_ff @(posedge clk_i) begin
        if (pb0) bnx_q <= bwd_rd;
      end
      assign bsh_rd = bnx_q;
      assign bl_src = bnx_q;   // from a register, as the forward section's
    end else begin : g_bwd_read_at_pixel
      assign bwd_re = c_beat && gc_q == '0;
      assign bwd_ra = (a_x == '0) ? width_i - XW'(1) : a_x - XW'(1);
      assign bsh_rd = bwd_rd;
      assign bl_src = bwd_rd;
    end
    // row-below window: *_r1 at x, *_r2 at x+1, the RAM word at x-1
    logic [7:0]    gb_rd, gb_r1_q;
    logic [PE-1:0] b_rd, b_r1_q;
    assign gb_rd = bsh_rd[NV*PE +: 8];
    assign b_rd  = bsh_rd[TOff +: PE];

    logic [PE-1:0] rl_q;
    logic [7:0]    gr_q;
    logic          sol_b, eol_b, below;
    assign sol_b = b0_flags[csgm_pkg::FlagSol];   // x = w-1
    assign eol_b = b0_flags[csgm_pkg::FlagEol];   // x = 0
    assign below = !b0_row0;                      // the row below belongs to this pass

    logic [PVL-1:0] l_rl, l_b, p_b;
    logic [PathCostW-1:0] m_rl, m_b, lo_b, hi_b, n_rl, n_b;
    logic [PV-1:0] v_rl, v_b;
    // the adaptive P2 of the backward paths: F = 1 from the beat in the path stage; F >= 2 from the
    // pixel whose first beat enters the C registers (ci_first; its predecessors' greys: the previous
    // pixel in the path stage or done, the row below's words in the window, in bnx and at the RAM
    // output), registered (bp2e)
    logic [NumPaths*PathCostW-1:0] bp2e;
    logic [7:0] sb_g, sb_rl, sb_b, sb_br, sb_bl;   // the stepping pixel's grey; the steps' other
    if (F > 1) begin : g_bp2e_reg
      logic [NumPaths*PathCostW-1:0] bp2e_q;
      assign sb_g  = ci_grey;
      assign sb_rl = vc_q ? gb : gr_q;
      assign sb_b  = vc_q ? g_bwd_read_ahead.bnx_q[NV*PE +: 8] : gb_r1_q;
      assign sb_bl = bwd_rd[NV*PE +: 8];
      always_ff @(posedge clk_i) begin
        if (ci_first) bp2e_q <= p2e;
      end
      assign bp2e = bp2e_q;
    end else begin : g_bp2e_now
      assign sb_g  = gb;
      assign sb_rl = gr_q;
      assign sb_b  = gb_r1_q;
      assign sb_bl = gb_rd;
      assign bp2e  = p2e;
    end
    logic unused_bwd_words;   // fields of the two words and P2e ports not used on this side
    assign unused_bwd_words = ^{bsh_rd, bl_src, bp2e, sb_br, sb_bl, gb_r1_q};
    assign steps[PRL*8 +: 8] = absdiff(sb_g, sb_rl);
    assign steps[PB*8 +: 8]  = absdiff(sb_g, sb_b);

    csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_b (
      .vec_i(b_r1_q[PV-1:0]), .g_i(gb0), .grp_o(p_b), .lo_o(lo_b), .hi_o(hi_b));
    // the vertical / diagonal units' candidates (F >= 2) as a beat enters the C registers, as the
    // forward section's (pend_b: the previous pixel's last beat leaves the path stage meanwhile)
    logic                 pend_b;
    logic [L*CW2-1:0]     cand_b;
    logic [PathCostW-1:0] pm_b;
    assign pend_b = ci_g == '0 && vc_q && 32'(gb0) == F - 1;
    if (VC) begin : g_b_cand
      csgm_entry_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .Groups(F), .GW(GW),
                        .W(CW2), .PE(PE)) u_ec_b (
        .clk_i, .en_i(ci_take), .g_i(ci_g), .pend_i(pend_b), .cur_i(b_r1_q), .nxt_i(b_rd), .p1_i,
        .num_disp_i, .cand_o(cand_b), .pmin_o(pm_b));
    end else begin : g_b_now
      assign cand_b = '0;
      assign pm_b   = b_r1_q[PV +: PathCostW];
      logic unused_pend_b;
      assign unused_pend_b = pend_b;
    end
    // the RL minimum: folded (F > 1), decoupled from the vector step as LR's (csgm_path_min); the
    // beat's part of U is formed as it enters the C registers, from the C it is given there
    logic [PathCostW-1:0] m_prev_rl;
    if (EC) begin : g_rl_early
      // the candidates of the beat after the entering one, as the forward section's
      logic [GW-1:0]        ng;
      logic [PV-1:0]        nvec;
      logic [PVL-1:0]       n_grp;
      logic [PathCostW-1:0] n_lo, n_hi;
      logic [L*CW2-1:0]     n_cand, cand_q, cand0_q;
      assign ng   = (32'(ci_g) == F - 1) ? '0 : ci_g + GW'(1);
      assign nvec = (ng <= GW'(1)) ? {rl_q[PV-1 -: PVL], v_rl[(F-1)*PVL-1:0]} : rl_q[PV-1:0];
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_n (
        .vec_i(nvec), .g_i(ng), .grp_o(n_grp), .lo_o(n_lo), .hi_o(n_hi));
      csgm_path_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .GW(GW), .W(CW2)) u_cand (
        .prev_i(n_grp), .lo_i(n_lo), .hi_i(n_hi), .g_i(ng), .hi_ok_i(1'b1), .p1_i, .num_disp_i,
        .cand_o(n_cand));
      always_ff @(posedge clk_i) begin
        if (ci_take) begin
          cand_q  <= n_cand;
          cand0_q <= cand_q;
        end
      end
      csgm_path_min #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW),
                      .Lanes(L), .GW(GW), .CandIn(1'b1)) u_min_rl (
        .clk_i, .la_en_i(ci_take), .la_g_i(ci_g), .la_cost_i(ci_cost), .la_prev_i('0),
        .la_lo_i('0), .la_hi_i('0), .la_cand_i(cand_q), .st_en_i(b0), .st_g_i(gb0),
        .st_c_top_i('0), .st_hi_i('0), .st_valid_i(!sol_b), .p1_i,
        .p2e_i(bp2e[PRL*PathCostW +: PathCostW]), .num_disp_i, .m_o(m_prev_rl));
      csgm_path_step #(.CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .W(CW2)) u_rl (
        .cost_i(cb), .cand_i(cand0_q), .prev_min_i(m_prev_rl),
        .p2e_i(bp2e[PRL*PathCostW +: PathCostW]), .valid_i(!sol_b), .lane_base_i(base_b),
        .num_disp_i, .l_o(l_rl));
      assign m_rl = '0;
      logic [PathCostW-1:0] unused_rl_min;
      assign unused_rl_min = rl_q[PV +: PathCostW] ^ n_rl;
    end else begin : g_rl_sel
      logic [PVL-1:0]       p_rl;
      logic [PathCostW-1:0] lo_rl, hi_rl;
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_rl (
        .vec_i(rl_q[PV-1:0]), .g_i(gb0), .grp_o(p_rl), .lo_o(lo_rl), .hi_o(hi_rl));
      if (F > 1) begin : g_rl_min
        logic [PVL-1:0]       la_sel, la_prev;
        logic [PathCostW-1:0] la_lo, la_hi;
        csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_la (
          .vec_i(rl_q[PV-1:0]), .g_i(ci_g), .grp_o(la_sel), .lo_o(la_lo), .hi_o(la_hi));
        assign la_prev = (ci_g == '0) ? v_rl[0 +: PVL] : la_sel;
        csgm_path_min #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW),
                        .Lanes(L), .GW(GW)) u_min_rl (
          .clk_i, .la_en_i(ci_take), .la_g_i(ci_g), .la_cost_i(ci_cost), .la_prev_i(la_prev),
          .la_lo_i(la_lo), .la_hi_i(la_hi), .la_cand_i('0), .st_en_i(b0), .st_g_i(gb0),
          .st_c_top_i(cb[(L-1)*CostW +: CostW]), .st_hi_i(hi_rl), .st_valid_i(!sol_b), .p1_i,
          .p2e_i(bp2e[PRL*PathCostW +: PathCostW]), .num_disp_i, .m_o(m_prev_rl));
        logic [PathCostW-1:0] unused_rl_min;
        assign unused_rl_min = rl_q[PV +: PathCostW] ^ n_rl;
      end else begin : g_rl_min_unit
        assign m_prev_rl = rl_q[PV +: PathCostW];
      end
      csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(1), .Lanes(L)) u_rl (
        .clk_i, .ce_i(b0),
        .cost_i(cb), .prev_i(p_rl), .cand_i('0), .prev_min_i(m_prev_rl),
        .lane_base_i(base_b), .nb_lo_i(lo_rl), .nb_hi_i(hi_rl), .valid_i(!sol_b),
        .p1_i, .p2e_i(bp2e[PRL*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_rl), .min_o(m_rl));
    end
    csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(BVS), .Lanes(L),
                    .MinLag(BML), .CandIn(VC)) u_b (
      .clk_i, .ce_i(ce_b),
      .cost_i(cb), .prev_i(p_b), .cand_i(cand_b), .prev_min_i(pm_b),
      .lane_base_i(base_b), .nb_lo_i(lo_b), .nb_hi_i(hi_b), .valid_i(below),
      .p1_i, .p2e_i(bp2e[PB*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_b), .min_o(m_b));
    csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_rl (
      .clk_i, .en_i(b0), .g_i(gb0), .l_i(l_rl), .min_i(m_rl), .full_o(v_rl), .min_o(n_rl));
    csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_b (
      .clk_i, .en_i(bq_fire), .g_i(gbq), .l_i(l_b), .min_i(BML > 0 ? '0 : m_b), .full_o(v_b), .min_o(n_b));

    // B1: the backward paths and F (the beat's lanes)
    logic [PVL-1:0]              l_rl1_q, l_b1;
    logic [L*FwdCostW-1:0]       f1_q;
    logic [YW-1:0]               y1_q;
    logic [csgm_pkg::FlagsW-1:0] flags1_q;
    always_ff @(posedge clk_i) begin
      if (pb0) begin
        rl_q     <= {n_rl, v_rl};
        gr_q     <= gb;
        gb_r1_q  <= gb_rd;
        b_r1_q   <= b_rd;
      end
      if (b0) begin
        l_rl1_q  <= l_rl;
        f1_q     <= fb;
        x1_q     <= b0_x;
        y1_q     <= b0_y;
        flags1_q <= b0_flags;
      end
    end

    // B's L in B1: F >= 2 the unit's own register, F = 1 registered here
    if (F > 1) begin : g_b1_unit
      assign l_b1 = l_b;
    end else begin : g_b1_reg
      logic [PVL-1:0] l_b1_q;
      always_ff @(posedge clk_i) begin
        if (b0) l_b1_q <= l_b;
      end
      assign l_b1 = l_b1_q;
    end

    // sum over the paths (lanes >= num_disp are 0: every path lane there is 0)
    if (P8) begin : g_diag_bwd
      logic [7:0]    gb_r2_q;
      logic [PE-1:0] br_rd, bl_rd, br_r1_q, br_r2_q;
      logic [PVL-1:0] l_br, l_bl, l_br1, l_bl1, p_br, p_bl;
      logic [PathCostW-1:0] m_br, m_bl, lo_br, hi_br, lo_bl, hi_bl, n_br, n_bl;
      logic [PV-1:0] v_br, v_bl;
      assign br_rd = bsh_rd[2*PE +: PE];
      assign bl_rd = bl_src[0*PE +: PE];
      assign sb_br = (F > 1 && vc_q) ? gb_r1_q : gb_r2_q;
      assign steps[PBR*8 +: 8] = absdiff(sb_g, sb_br);
      assign steps[PBL*8 +: 8] = absdiff(sb_g, sb_bl);
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_br (
        .vec_i(br_r2_q[PV-1:0]), .g_i(gb0), .grp_o(p_br), .lo_o(lo_br), .hi_o(hi_br));
      csgm_lane_sel #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW)) u_sel_bl (
        .vec_i(bl_rd[PV-1:0]), .g_i(gb0), .grp_o(p_bl), .lo_o(lo_bl), .hi_o(hi_bl));
      logic [L*CW2-1:0]     cand_br, cand_bl;
      logic [PathCostW-1:0] pm_br, pm_bl;
      if (VC) begin : g_diag_cand
        csgm_entry_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .Groups(F), .GW(GW),
                          .W(CW2), .PE(PE)) u_ec_br (
          .clk_i, .en_i(ci_take), .g_i(ci_g), .pend_i(pend_b), .cur_i(br_r2_q), .nxt_i(br_r1_q), .p1_i,
          .num_disp_i, .cand_o(cand_br), .pmin_o(pm_br));
        csgm_entry_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(L), .Groups(F), .GW(GW),
                          .W(CW2), .PE(PE)) u_ec_bl (
          .clk_i, .en_i(ci_take), .g_i(ci_g), .pend_i(pend_b), .cur_i(bl_rd), .nxt_i(bwd_rd[0*PE +: PE]), .p1_i,
          .num_disp_i, .cand_o(cand_bl), .pmin_o(pm_bl));
      end else begin : g_diag_now
        assign cand_br = '0;
        assign cand_bl = '0;
        assign pm_br   = br_r2_q[PV +: PathCostW];
        assign pm_bl   = bl_rd[PV +: PathCostW];
      end
      csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(BVS), .Lanes(L),
                    .MinLag(BML), .CandIn(VC)) u_br (
        .clk_i, .ce_i(ce_b),
        .cost_i(cb), .prev_i(p_br), .cand_i(cand_br), .prev_min_i(pm_br),
        .lane_base_i(base_b), .nb_lo_i(lo_br), .nb_hi_i(hi_br), .valid_i(below && !sol_b),
        .p1_i, .p2e_i(bp2e[PBR*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_br), .min_o(m_br));
      csgm_sgm_path #(.MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW), .DispCountW(DispCountW), .Stages(BVS), .Lanes(L),
                    .MinLag(BML), .CandIn(VC)) u_bl (
        .clk_i, .ce_i(ce_b),
        .cost_i(cb), .prev_i(p_bl), .cand_i(cand_bl), .prev_min_i(pm_bl),
        .lane_base_i(base_b), .nb_lo_i(lo_bl), .nb_hi_i(hi_bl), .valid_i(below && !eol_b),
        .p1_i, .p2e_i(bp2e[PBL*PathCostW +: PathCostW]), .num_disp_i, .l_o(l_bl), .min_o(m_bl));
      csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_br (
        .clk_i, .en_i(bq_fire), .g_i(gbq), .l_i(l_br), .min_i(BML > 0 ? '0 : m_br), .full_o(v_br), .min_o(n_br));
      csgm_lane_acc #(.Width(PathCostW), .Lanes(L), .Groups(F), .GW(GW), .MinW(PathCostW)) u_acc_bl (
        .clk_i, .en_i(bq_fire), .g_i(gbq), .l_i(l_bl), .min_i(BML > 0 ? '0 : m_bl), .full_o(v_bl), .min_o(n_bl));
      assign bwd_wr = {gbq8, n_br, v_br, n_b, v_b, n_bl, v_bl};
      assign mv_b   = {m_br, m_b, m_bl};
      always_ff @(posedge clk_i) begin
        if (pb0) begin
          gb_r2_q <= gb_r1_q;
          br_r2_q <= br_r1_q;
          br_r1_q <= br_rd;
        end
      end
      if (F > 1) begin : g_d1_unit   // BR's and BL's L in B1
        assign l_br1 = l_br;
        assign l_bl1 = l_bl;
      end else begin : g_d1_reg
        logic [PVL-1:0] l_br1_q, l_bl1_q;
        always_ff @(posedge clk_i) begin
          if (b0) begin
            l_br1_q <= l_br;
            l_bl1_q <= l_bl;
          end
        end
        assign l_br1 = l_br1_q;
        assign l_bl1 = l_bl1_q;
      end
      always_comb begin
        for (int d = 0; d < L; d++) begin
          ssum[d*AggCostW +: AggCostW] = AggCostW'(f1_q[d*FwdCostW +: FwdCostW]) +
                                         AggCostW'(l_rl1_q[d*PathCostW +: PathCostW]) +
                                         AggCostW'(l_br1[d*PathCostW +: PathCostW]) +
                                         AggCostW'(l_b1[d*PathCostW +: PathCostW]) +
                                         AggCostW'(l_bl1[d*PathCostW +: PathCostW]);
        end
      end
    end else begin : g_axis_bwd
      logic unused_eol_b;  // only BL needs the row end (and BR, BL the steps)
      assign unused_eol_b = eol_b;
      assign sb_br = '0;
      assign bwd_wr = {gbq8, n_b, v_b};
      assign mv_b   = m_b;
      always_comb begin
        for (int d = 0; d < L; d++) begin
          ssum[d*AggCostW +: AggCostW] = AggCostW'(f1_q[d*FwdCostW +: FwdCostW]) +
                                         AggCostW'(l_rl1_q[d*PathCostW +: PathCostW]) +
                                         AggCostW'(l_b1[d*PathCostW +: PathCostW]);
        end
      end
    end
    always_ff @(posedge clk_i) begin
      if (!rst_ni) vb1_q <= 1'b0;
      else if (ce_b) vb1_q <= b0;
    end
    // the line-buffer word: F = 1 as B1's last beat leaves; F >= 2 a cycle later (B2), as the
    // forward section's (Q2)
    if (F > 1) begin : g_bwd_min_lag
      logic                    b2_v, b2_fire;
      logic [GW-1:0]           gb2;
      logic [LBW-1:0]          wh_q;
      logic [XW-1:0]           xh_q;
      logic [NV*PathCostW-1:0] nv2;
      always_ff @(posedge clk_i) begin
        if (!rst_ni) b2_v <= 1'b0;
        else if (ce_b) b2_v <= vb1_q;
      end
      always_ff @(posedge clk_i) begin
        if (ce_b) gb2 <= gbq;
        if (pbq) begin
          wh_q <= bwd_wr;
          xh_q <= xbq;
        end
      end
      assign b2_fire = b2_v && ce_b;
      csgm_run_min #(.Width(PathCostW), .N(NV), .Groups(F)) u_run_b (
        .clk_i, .en_i(b2_fire), .first_i(gb2 == '0), .min_i(mv_b), .min_o(nv2));
      always_comb begin
        bwd_wd_in = wh_q;
        for (int k = 0; k < NV; k++) bwd_wd_in[k*PE + PV +: PathCostW] = nv2[k*PathCostW +: PathCostW];
      end
      assign bwd_we_in   = b2_fire && 32'(gb2) == F - 1;
      assign bwd_wa_in   = xh_q;
      assign bwd_b2_busy = b2_v;
    end else begin : g_bwd_min_now
      assign bwd_we_in   = pbq;
      assign bwd_wa_in   = xbq;
      assign bwd_wd_in   = bwd_wr;
      assign bwd_b2_busy = 1'b0;
      logic unused_mv_b;
      assign unused_mv_b = ^mv_b;
    end
    assign s_valid   = vb1_q;
    assign s_x       = x1_q;
    assign s_y       = y1_q;
    assign s_flags   = flags1_q;
    assign bwd_empty = !ci_valid && !vc_q && !vb1_q && !bwd_b2_busy;
  end else begin : g_bwd_wave
    // RL (P), BR (Q), B (V), BL (R); each stripe a pass (its first row: the bottom-up paths restart)
    localparam int BPW = MaxDisp * FwdCostW + XW + YW + csgm_pkg::FlagsW;   // F expanded (fb)
    logic [4*8-1:0]         w_steps;
    logic [4*PathCostW-1:0] w_p2e;
    logic [MaxDisp*FwdCostW-1:0] w_sum;
    logic [MaxDisp*FwdCostW-1:0] w_f;
    logic                   w_idle;
    csgm_interleave_paths #(.MaxWidth(MaxWidth), .MaxDisp(MaxDisp), .CostW(CostW), .PathCostW(PathCostW),
                            .SumW(FwdCostW), .NumPaths(NumPaths), .StripeRows(StripeRows), .K(RowsInterleave),
                            .Skew(RowsSkew), .PathStages(PathStages), .XW(XW), .YW(YW), .DispCountW(DispCountW),
                            .PayW(BPW), .Passes(1'b1)) u_wave (
      .clk_i, .rst_ni, .width_i, .height_i, .num_disp_i, .p1_i, .steps_o(w_steps), .p2e_i(w_p2e),
      .in_valid_i(vc_q), .in_ready_o(c_take), .in_cost_i(cb), .in_grey_i(gb),
      .in_pay_i({fb, b0_x, b0_y, b0_flags}),
      .out_valid_o(s_valid), .out_ready_i(ce_b), .out_sum_o(w_sum), .out_pay_o({w_f, s_x, s_y, s_flags}),
      .idle_o(w_idle)
    );
    assign bwd_empty = w_idle && !vc_q;
    logic unused_row0;   // the wavefront knows each pass's first row (and is never folded)
    assign unused_row0 = b0_row0 ^ (^gb0);
    assign steps[PRL*8 +: 8] = w_steps[0*8 +: 8];
    assign steps[PB*8 +: 8]  = w_steps[2*8 +: 8];
    if (P8) begin : g_diag_ports
      assign steps[PBR*8 +: 8] = w_steps[1*8 +: 8];
      assign steps[PBL*8 +: 8] = w_steps[3*8 +: 8];
      assign w_p2e = {p2e[PBL*PathCostW +: PathCostW], p2e[PB*PathCostW +: PathCostW],
                      p2e[PBR*PathCostW +: PathCostW], p2e[PRL*PathCostW +: PathCostW]};
    end else begin : g_axis_ports
      logic [15:0] unused_steps;
      assign unused_steps = {w_steps[1*8 +: 8], w_steps[3*8 +: 8]};
      assign w_p2e = {PathCostW'(0), p2e[PB*PathCostW +: PathCostW], PathCostW'(0), p2e[PRL*PathCostW +: PathCostW]};
    end
    // S = F + (RL + BR + B + BL)
    always_comb begin
      for (int d = 0; d < MaxDisp; d++) begin
        ssum[d*AggCostW +: AggCostW] = AggCostW'(w_f[d*FwdCostW +: FwdCostW]) + AggCostW'(w_sum[d*FwdCostW +: FwdCostW]);
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (ce_b) out_valid_q <= s_valid;
  end
  always_ff @(posedge clk_i) begin
    if (ce_b && s_valid) begin
      out_s_o     <= ssum;
      out_x_o     <= s_x;
      out_y_o     <= s_y;
      out_flags_o <= s_flags;
    end
  end
  assign out_valid_o = out_valid_q;

`ifndef SYNTHESIS
  csgm_stream_check #(.Width(L*AggCostW + XW + YW + csgm_pkg::FlagsW), .Name("aggregate out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_s_o, out_x_o, out_y_o, out_flags_o})
  );
  always_ff @(posedge clk_i) begin
    if (rst_ni && p2_build_i) assert (fwd_empty && !v1_q && !a_valid && bwd_empty && !out_valid_q)
      else $error("csgm_aggregate: P2 table rebuilt with a frame inside");
  end
`endif
endmodule

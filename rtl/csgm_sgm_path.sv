// Stage `sgm_path` (docs/fixed_point.md s4): one path step for every disparity lane.
//   m = min_k L(q, k);  L(p, d) = C(p, d) + min(L(q,d), L(q,d-1) + P1, L(q,d+1) + P1, m + P2e) - m
// and L(p, d) = C(p, d) where the predecessor q is not valid.  Lanes d >= num_disp are 0 and take
// no part in the neighbours or the minimum.  csgm_aggregate instantiates one unit per direction;
// it registers the outputs (the LR/RL recurrences close their loop through that register).
//
// Lane folding (Lanes < MaxDisp, docs/rtl.md "Lane folding"): the unit computes the Lanes lanes
// d = lane_base_i .. lane_base_i + Lanes - 1 of the step; nb_lo_i = L(q, lane_base_i - 1) and
// nb_hi_i = L(q, lane_base_i + Lanes) are the neighbours across the group's edges (used while
// they exist and are active), prev_min_i is the minimum over all D lanes of the predecessor, and
// min_o is the minimum over this group's active lanes only (all ones when it has none).  With
// Lanes = MaxDisp, lane_base_i = 0 and the neighbours unused: the unit of every lane at once.
//
// Stages = 1 (PathStages of every configuration with rows_interleave = 1): combinational,
// clk_i/ce_i unused.  Stages = 2 .. log2(MaxDisp) + 2: the step over that many cycles (Stages - 1
// registers, all advancing with ce_i; l_o/min_o are those of the inputs Stages - 1 enabled cycles
// earlier): 2 a register after L; 3 also after the candidates' first minimum level; more cut the
// minimum tree into Stages - 2 parts.  The K-row wavefront (RowsInterleave = K >= Stages)
// gives the recurrence the K cycles (docs/rtl.md).
// MinLag = 1 (the folded vertical and diagonal units, whose minimum is needed a row later): min_o
// MinLag more cycles after l_o (the minimum tree over one more stage; l_o not delayed).
// CandIn = 1 (the folded vertical and diagonal units): cand_i holds the candidates Ls(q, d) of the
// lanes (csgm_path_cand, formed a cycle earlier); prev_i, nb_lo_i, nb_hi_i and p1_i are unused.
module csgm_sgm_path #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int Stages     = csgm_params_pkg::PathStages,
  parameter int Lanes      = MaxDisp,  // lanes computed (a lane group of a folded core)
  parameter int MinLag     = 0,        // cycles of min_o after l_o (needs Stages >= 2)
  parameter bit CandIn     = 1'b0      // candidates given (cand_i)
) (
  input  logic                         clk_i,       // Stages > 1 only
  input  logic                         ce_i,        // Stages > 1 only: the registers advance
  input  logic [Lanes*CostW-1:0]       cost_i,
  input  logic [Lanes*PathCostW-1:0]   prev_i,
  input  logic [Lanes*(PathCostW+2)-1:0] cand_i,    // CandIn: Ls(q, d) of the lanes
  input  logic [PathCostW-1:0]         prev_min_i,
  input  logic [DispCountW-1:0]        lane_base_i, // d of lane 0 (0 unless folded)
  input  logic [PathCostW-1:0]         nb_lo_i,     // L(q, lane_base_i - 1) (folded)
  input  logic [PathCostW-1:0]         nb_hi_i,     // L(q, lane_base_i + Lanes) (folded)
  input  logic                         valid_i,     // the predecessor exists
  input  logic [PathCostW-1:0]         p1_i,
  input  logic [PathCostW-1:0]         p2e_i,       // P2 of this step (adaptive or not)
  input  logic [DispCountW-1:0]        num_disp_i,
  output logic [Lanes*PathCostW-1:0]   l_o,
  output logic [PathCostW-1:0]         min_o
);
  localparam int W  = PathCostW + 2;  // sums of two path-width values
  localparam int LV = $clog2(Lanes) > 0 ? $clog2(Lanes) : 1;
  localparam int Np = 1 << LV;
  localparam int TLS = (Stages >= 3) ? Stages - 2 : 1;  // stages of the tree that l_o waits for
  localparam int TSM = TLS + MinLag;                     // stages of the minimum tree
  localparam int TS  = (TSM < LV) ? TSM : LV;            // of them with a compare level

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (Stages < 1 || Stages > LV + 2) begin : g_stages_check
    $error("csgm_sgm_path: Stages must be 1 .. log2(Lanes) + 2");
  end
  if (MinLag < 0 || (MinLag > 0 && Stages < 2)) begin : g_lag_check
    $error("csgm_sgm_path: MinLag needs Stages >= 2");
  end
  if (Lanes < 1 || MaxDisp % Lanes != 0) begin : g_lanes_check
    $error("csgm_sgm_path: Lanes must divide MaxDisp");
  end
`endif
`endif

  // ---- A: the candidates, and the first level of their minimum ------------------------------
  // v(d) = min(min(L(q,d), L(q,d-1) + P1), min(L(q,d+1) + P1, m + P2e)) (the neighbour d+1 only
  // while d+1 < num_disp), and C - m ahead of L = (C - m) + v (modulo 2^W: the same L)
  logic [W-1:0] jump;
  logic [Lanes*W-1:0] m1a, m2a, cma;
  logic [PathCostW-1:0] lo_a, hi_a;   // the neighbours d-1, d+1 of each lane
  assign jump = W'(prev_min_i) + W'(p2e_i);
  always_comb begin
    for (int i = 0; i < Lanes; i++) begin
      m1a[i*W +: W] = CandIn ? cand_i[i*W +: W] : W'(prev_i[i*PathCostW +: PathCostW]);
      lo_a = (i >= 1) ? prev_i[((i >= 1) ? i - 1 : 0)*PathCostW +: PathCostW] : nb_lo_i;
      if (!CandIn && (i >= 1 || lane_base_i != '0)) begin
        if (W'(lo_a) + W'(p1_i) < m1a[i*W +: W]) m1a[i*W +: W] = W'(lo_a) + W'(p1_i);
      end
      m2a[i*W +: W] = jump;
      hi_a = (i + 1 < Lanes) ? prev_i[((i + 1 < Lanes) ? i + 1 : i)*PathCostW +: PathCostW] : nb_hi_i;
      if (!CandIn && 32'(lane_base_i) + 32'(i + 1) < 32'(MaxDisp)) begin
        if (32'(lane_base_i) + 32'(i + 1) < 32'(num_disp_i) && W'(hi_a) + W'(p1_i) < jump)
          m2a[i*W +: W] = W'(hi_a) + W'(p1_i);
      end
      cma[i*W +: W] = W'(cost_i[i*CostW +: CostW]) - W'(prev_min_i);
    end
  end

  // register A (Stages >= 3)
  logic [Lanes*W-1:0]       m1b, m2b, cmb;
  logic [Lanes*CostW-1:0]   cb;
  logic                     okb;
  logic [DispCountW-1:0]    baseb;
  logic [Lanes-1:0]         actb, actc;   // the active lanes (d < num_disp), for the tree
  if (Stages >= 3) begin : g_reg_a
    always_ff @(posedge clk_i) begin
      if (ce_i) begin
        m1b   <= m1a;
        m2b   <= m2a;
        cmb   <= cma;
        cb    <= cost_i;
        okb   <= valid_i;
        baseb <= lane_base_i;
      end
    end
  end else begin : g_wire_a
    assign m1b   = m1a;
    assign m2b   = m2a;
    assign cmb   = cma;
    assign cb    = cost_i;
    assign okb   = valid_i;
    assign baseb = lane_base_i;
  end

  // ---- B: L = (C - m) + v; v >= m always (every candidate is at least m), and L <= CostMax + P2 fits
  logic [Lanes*PathCostW-1:0] lb;
  logic [W-1:0] vb [Lanes];
  always_comb begin
    for (int i = 0; i < Lanes; i++) begin
      vb[i] = (m2b[i*W +: W] < m1b[i*W +: W]) ? m2b[i*W +: W] : m1b[i*W +: W];
      actb[i] = 32'(baseb) + 32'(i) < 32'(num_disp_i);
      if (!actb[i]) begin
        lb[i*PathCostW +: PathCostW] = '0;
      end else if (!okb) begin
        lb[i*PathCostW +: PathCostW] = PathCostW'(cb[i*CostW +: CostW]);
      end else begin
        lb[i*PathCostW +: PathCostW] = PathCostW'(cmb[i*W +: W] + vb[i]);
      end
    end
  end

  // register B (Stages >= 2): L
  logic [Lanes*PathCostW-1:0] lc;
  if (Stages >= 2) begin : g_reg_b
    always_ff @(posedge clk_i) begin
      if (ce_i) begin
        lc    <= lb;
        actc  <= actb;
      end
    end
  end else begin : g_wire_b
    assign lc    = lb;
    assign actc  = actb;
  end

  // ---- C: minimum over the active lanes, a binary tree in heap order -------------------------
  // Stages >= 3: the tree's LV compare levels over TS = Stages - 2 stages, level j in stage
  // ((j-1) TS) / LV; a register (tq) between two levels of different stages; L waits alongside.
  logic [PathCostW-1:0] t  [1:2*Np-1];
  logic [PathCostW-1:0] tq [1:2*Np-1];
  logic [PathCostW-1:0] ta, tb;
  always_comb begin
    for (int i = 0; i < Np; i++) begin
      t[Np + i] = (i < Lanes && actc[i % Lanes]) ? lc[(i % Lanes)*PathCostW +: PathCostW] : '1;
    end
    for (int j = 1; j <= LV; j++) begin
      for (int i = 0; i < (Np >> j); i++) begin
        ta = (j > 1 && ((j - 1) * TS) / LV != ((j - 2) * TS) / LV) ? tq[2 * ((Np >> j) + i)] : t[2 * ((Np >> j) + i)];
        tb = (j > 1 && ((j - 1) * TS) / LV != ((j - 2) * TS) / LV) ? tq[2 * ((Np >> j) + i) + 1] : t[2 * ((Np >> j) + i) + 1];
        t[(Np >> j) + i] = (ta < tb) ? ta : tb;
      end
    end
  end
  if (TS > 1) begin : g_tree_regs
    always_ff @(posedge clk_i) begin
      if (ce_i) begin
        for (int i = 1; i < 2 * Np; i++) tq[i] <= t[i];
      end
    end
  end else begin : g_tree_wires
    always_comb begin
      for (int i = 1; i < 2 * Np; i++) tq[i] = t[i];
    end
  end
  logic [Lanes*PathCostW-1:0] ld;
  csgm_delay #(.Width(Lanes * PathCostW), .Depth(TLS - 1)) u_l_delay (
    .clk_i, .ce_i, .d_i(lc), .q_o(ld));
  logic [PathCostW-1:0] troot, tmin;
  always_comb troot = t[1];  // in a process: Icarus 11 does not update a continuous assign from t[1]
  // a tree with fewer compare levels than stages: the rest as a delay of its root
  csgm_delay #(.Width(PathCostW), .Depth(TSM - TS)) u_min_delay (
    .clk_i, .ce_i, .d_i(troot), .q_o(tmin));
  always_comb begin
    l_o   = ld;
    min_o = tmin;
  end

  if (CandIn) begin : g_cand_in
    logic unused_prev;
    assign unused_prev = ^{prev_i, nb_lo_i, nb_hi_i, p1_i};
  end else begin : g_cand_here
    logic unused_cand;
    assign unused_cand = ^cand_i;
  end
  if (Stages == 1) begin : g_comb
    logic unused_clk;
    assign unused_clk = clk_i ^ ce_i;
  end
endmodule

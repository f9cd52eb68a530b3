// The minimum of a folded LR / RL recurrence, decoupled from the vector step (docs/plan_rtl.md,
// "The folded LR / RL loop"): with Ls(q, d) = min(L(q, d), L(q, d -+ 1) + P1) over the neighbours
// that exist and are active, L(p, d) = C(p, d) + min(Ls(q, d) - m(q), P2e), and so exactly
//   m(p) = min(U(p) - m(q), Cmin(p) + P2e),  U(p) = min_d (C(p, d) + Ls(q, d)),  Cmin(p) = min_d C(p, d)
// over the active lanes (m(p) = Cmin(p) where q does not exist).  U needs no m: each beat's part
// is formed as the beat enters the path stage (la_*, from its group of L(q), the neighbours across
// the group's edges, and its costs), except the one candidate of group 0 across its upper edge,
// which joins at the path stage (st_*: L(q, Lanes) is then in the state register).  The path stage
// keeps the running minima and registers m(p) with the pixel's last beat; the loop through m is a
// subtract and two minima.  Needs Groups >= 2 (group 0 of L(q) is complete when the next pixel's
// first beat enters).  m_o: m of the last pixel completed, the next pixel's predecessor minimum.
// CandIn = 1 (F >= 4, csgm_aggregate forms the candidates a beat ahead): la_cand_i is the entering
// beat's Ls(q, d) (csgm_path_cand, both edges included) and la_prev_i, la_lo_i, la_hi_i, st_c_top_i,
// st_hi_i are unused: the entry is a sum and the first levels of U's tree, and there is no edge
// candidate at the path stage.
module csgm_path_min #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int Lanes      = csgm_params_pkg::Lanes,
  parameter int GW         = ($clog2(MaxDisp / Lanes) > 0) ? $clog2(MaxDisp / Lanes) : 1,
  parameter bit CandIn     = 1'b0
) (
  input  logic                       clk_i,
  input  logic                       la_en_i,     // a beat enters the path stage
  input  logic [GW-1:0]              la_g_i,      // its index
  input  logic [Lanes*CostW-1:0]     la_cost_i,   // its costs
  input  logic [Lanes*PathCostW-1:0] la_prev_i,   // group la_g_i of L(q)
  input  logic [PathCostW-1:0]       la_lo_i,     // L(q, g Lanes - 1), used for g >= 1
  input  logic [PathCostW-1:0]       la_hi_i,     // L(q, g Lanes + Lanes), used for g >= 1
  input  logic [Lanes*(PathCostW+2)-1:0] la_cand_i, // CandIn: its Ls(q, d), both edges included
  input  logic                       st_en_i,     // the path stage's beat is done
  input  logic [GW-1:0]              st_g_i,      // its index
  input  logic [CostW-1:0]           st_c_top_i,  // its C(p, Lanes - 1) (used for g = 0)
  input  logic [PathCostW-1:0]       st_hi_i,     // L(q, Lanes) (used for g = 0)
  input  logic                       st_valid_i,  // q exists
  input  logic [PathCostW-1:0]       p1_i,
  input  logic [PathCostW-1:0]       p2e_i,
  input  logic [DispCountW-1:0]      num_disp_i,
  output logic [PathCostW-1:0]       m_o
);
  localparam int F  = MaxDisp / Lanes;
  localparam int W  = PathCostW + 2;
  localparam int LV = $clog2(Lanes) > 0 ? $clog2(Lanes) : 1;
  localparam int Np = 1 << LV;
  localparam int RL = LV / 2;     // levels of U's tree finished at the path stage
  localparam int NR = 1 << RL;    // partial minima of U registered per beat

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (F < 2 || MaxDisp % Lanes != 0) begin : g_param_check
    $error("csgm_path_min: Lanes must divide MaxDisp into at least two groups");
  end
`endif
`endif

  // ---- as the beat enters: its part of U (and of Cmin) ---------------------------------------
  // the candidates Ls(q, d): given (CandIn), or formed here without group 0's upper edge (e0 below)
  logic [Lanes*W-1:0] cand;
  if (CandIn) begin : g_cand_in
    assign cand = la_cand_i;
    logic unused_prev;
    assign unused_prev = ^{la_prev_i, la_lo_i, la_hi_i, st_c_top_i, st_hi_i};
  end else begin : g_cand_here
    csgm_path_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(Lanes), .GW(GW), .W(W)) u_cand (
      .prev_i(la_prev_i), .lo_i(la_lo_i), .hi_i(la_hi_i), .g_i(la_g_i), .hi_ok_i(la_g_i != '0),
      .p1_i, .num_disp_i, .cand_o(cand));
    logic unused_cand_in;
    assign unused_cand_in = ^la_cand_i;
  end
  logic [W-1:0]     ut [1:2*Np-1];
  logic [CostW-1:0] ct [1:2*Np-1];
  always_comb begin
    for (int i = 0; i < Np; i++) begin
      ut[Np + i] = '1;
      ct[Np + i] = '1;
      if (i < Lanes && 32'(la_g_i) * Lanes + 32'(i) < 32'(num_disp_i)) begin
        ut[Np + i] = W'(la_cost_i[(i % Lanes)*CostW +: CostW]) + cand[(i % Lanes)*W +: W];
        ct[Np + i] = la_cost_i[(i % Lanes)*CostW +: CostW];
      end
    end
    for (int i = Np - 1; i >= 1; i--) begin
      ut[i] = (ut[2*i] < ut[2*i+1]) ? ut[2*i] : ut[2*i+1];
      ct[i] = (ct[2*i] < ct[2*i+1]) ? ct[2*i] : ct[2*i+1];
    end
  end
  // registered: the NR nodes of U's tree RL levels below its root (the tree is split between
  // the entry and the path stage), and the beat's Cmin
  logic [W-1:0]     up_q [NR];
  logic [CostW-1:0] cm_q;
  always_ff @(posedge clk_i) begin
    if (la_en_i) begin
      for (int k = 0; k < NR; k++) up_q[k] <= ut[NR + k];
      cm_q <= ct[1];
    end
  end
  logic [W-1:0] us [1:2*NR-1];
  logic [W-1:0] um [1:2*NR-1];
  logic [W-1:0] u_q;    // the beat's part of U
  logic [W-1:0] um_q;   // and the same less m(q) (for the last beat: U's tree and m(q) in parallel)
  logic [PathCostW-1:0] m_q;
  always_comb begin
    for (int k = 0; k < NR; k++) begin
      us[NR + k] = up_q[k];
      um[NR + k] = up_q[k] - W'(m_q);   // no wrap: every node is >= m(q) (or all ones)
    end
    for (int i = NR - 1; i >= 1; i--) begin
      us[i] = (us[2*i] < us[2*i+1]) ? us[2*i] : us[2*i+1];
      um[i] = (um[2*i] < um[2*i+1]) ? um[2*i] : um[2*i+1];
    end
    u_q  = us[1];
    um_q = um[1];
  end

  // ---- at the path stage: the running minima and m(p) ----------------------------------------
  // Beat 0 (never the last: F >= 2) starts the running minima, with group 0's candidate across its
  // upper edge (e0); the last beat ends them into m(p) = min(U - m(q), Cmin + P2e), formed as
  // min(min(u - m(q), ur - m(q)), jump): the loop through m_q is a subtract ahead of U's last
  // levels and one minimum (no e0 in it); ur - m(q) and the jump are formed alongside.
  logic [W-1:0]         e0, ub0, u_d, u_last, ur_q, jump, rj;
  logic [PathCostW-1:0] mc;   // (m(p) fits PathCostW bits)
  logic [CostW-1:0]     cm_d, cm_last, cmr_q;
  always_comb begin
    e0      = (!CandIn && 32'(Lanes) < 32'(num_disp_i)) ? W'(st_c_top_i) + W'(st_hi_i) + W'(p1_i) : '1;
    ub0     = (e0 < u_q) ? e0 : u_q;
    u_last  = (u_q < ur_q) ? u_q : ur_q;
    cm_last = (cm_q < cmr_q) ? cm_q : cmr_q;
    u_d     = (st_g_i == '0) ? ub0 : u_last;
    cm_d    = (st_g_i == '0) ? cm_q : cm_last;
    jump    = W'(cm_last) + W'(p2e_i);
    rj      = (ur_q - W'(m_q) < jump) ? ur_q - W'(m_q) : jump;
    mc      = PathCostW'((um_q < rj) ? um_q : rj);
  end
  always_ff @(posedge clk_i) begin
    if (st_en_i) begin
      ur_q  <= u_d;
      cmr_q <= cm_d;
      if (32'(st_g_i) == F - 1) begin
        if (!st_valid_i) m_q <= PathCostW'(cm_last);
        else             m_q <= mc;
      end
    end
  end
  assign m_o = m_q;
endmodule

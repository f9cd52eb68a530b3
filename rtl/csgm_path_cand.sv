// The part of a path step that needs no minimum (docs/rtl.md "Lane folding"), for one lane group:
//   Ls(q, d) = min(L(q, d), L(q, d - 1) + P1, L(q, d + 1) + P1)
// over the neighbours that exist and are active (d >= 1; d + 1 < num_disp), for the lanes
// d = g Lanes .. g Lanes + Lanes - 1 of group g_i.  prev_i is that group of L(q); lo_i =
// L(q, g Lanes - 1) and hi_i = L(q, g Lanes + Lanes) are the neighbours across the group's edges;
// hi_ok_i = 0 leaves the upper one out (it joins later: csgm_path_min's edge candidate).  The step
// is then L(p, d) = (C(p, d) - m) + min(Ls(q, d), m + P2e) (csgm_path_step).  Combinational.
// Cand width PathCostW + 2, as csgm_sgm_path's and csgm_path_min's sums.
module csgm_path_cand #(
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int Lanes      = csgm_params_pkg::Lanes,
  parameter int GW         = 1,
  parameter int W          = PathCostW + 2
) (
  input  logic [Lanes*PathCostW-1:0] prev_i,
  input  logic [PathCostW-1:0]       lo_i,
  input  logic [PathCostW-1:0]       hi_i,
  input  logic [GW-1:0]              g_i,
  input  logic                       hi_ok_i,
  input  logic [PathCostW-1:0]       p1_i,
  input  logic [DispCountW-1:0]      num_disp_i,
  output logic [Lanes*W-1:0]         cand_o
);
  logic [W-1:0] c, nb;
  always_comb begin
    c  = '0;
    nb = '0;
    for (int i = 0; i < Lanes; i++) begin
      c  = W'(prev_i[i*PathCostW +: PathCostW]);
      nb = (i >= 1) ? W'(prev_i[((i >= 1) ? i - 1 : 0)*PathCostW +: PathCostW]) : W'(lo_i);
      if ((i >= 1 || g_i != '0) && nb + W'(p1_i) < c) c = nb + W'(p1_i);
      nb = (i + 1 < Lanes) ? W'(prev_i[((i + 1 < Lanes) ? i + 1 : 0)*PathCostW +: PathCostW]) : W'(hi_i);
      if ((i + 1 < Lanes || hi_ok_i) && 32'(g_i) * Lanes + 32'(i) + 1 < 32'(num_disp_i) &&
          nb + W'(p1_i) < c) c = nb + W'(p1_i);
      cand_o[i*W +: W] = c;
    end
  end
endmodule

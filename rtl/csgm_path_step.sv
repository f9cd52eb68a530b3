// The vector step of a path from its candidates (docs/rtl.md "Lane folding"): for the lanes
// d = lane_base_i .. lane_base_i + Lanes - 1,
//   L(p, d) = (C(p, d) - m) + min(Ls(q, d), m + P2e)   (modulo 2^W: the same L as csgm_sgm_path's)
// with Ls from csgm_path_cand and m = prev_min_i the predecessor's minimum; L(p, d) = C(p, d)
// where q does not exist, 0 for lanes d >= num_disp.  Combinational: the folded LR / RL units
// (F >= 4) form Ls a beat ahead, so their loop through m is a sum, a minimum and a sum.
module csgm_path_step #(
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int Lanes      = csgm_params_pkg::Lanes,
  parameter int W          = PathCostW + 2
) (
  input  logic [Lanes*CostW-1:0]     cost_i,
  input  logic [Lanes*W-1:0]         cand_i,
  input  logic [PathCostW-1:0]       prev_min_i,
  input  logic [PathCostW-1:0]       p2e_i,
  input  logic                       valid_i,
  input  logic [DispCountW-1:0]      lane_base_i,
  input  logic [DispCountW-1:0]      num_disp_i,
  output logic [Lanes*PathCostW-1:0] l_o
);
  logic [W-1:0] jump, v;
  assign jump = W'(prev_min_i) + W'(p2e_i);
  always_comb begin
    v = '0;
    for (int i = 0; i < Lanes; i++) begin
      v = (jump < cand_i[i*W +: W]) ? jump : cand_i[i*W +: W];
      if (32'(lane_base_i) + 32'(i) >= 32'(num_disp_i)) begin
        l_o[i*PathCostW +: PathCostW] = '0;
      end else if (!valid_i) begin
        l_o[i*PathCostW +: PathCostW] = PathCostW'(cost_i[i*CostW +: CostW]);
      end else begin
        l_o[i*PathCostW +: PathCostW] = PathCostW'(W'(cost_i[i*CostW +: CostW]) - W'(prev_min_i) + v);
      end
    end
  end
endmodule

// Stage `sgm_path` (docs/fixed_point.md s4): one path step for every disparity lane, combinational.
//   m = min_k L(q, k);  L(p, d) = C(p, d) + min(L(q,d), L(q,d-1) + P1, L(q,d+1) + P1, m + P2e) - m
// and L(p, d) = C(p, d) where the predecessor q is not valid.  Lanes d >= num_disp are 0 and take
// no part in the neighbours or the minimum.  csgm_aggregate instantiates one unit per direction;
// it registers the outputs (the LR/RL recurrences close their loop through that register).
module csgm_sgm_path #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW
) (
  input  logic [MaxDisp*CostW-1:0]     cost_i,
  input  logic [MaxDisp*PathCostW-1:0] prev_i,
  input  logic [PathCostW-1:0]         prev_min_i,
  input  logic                         valid_i,     // the predecessor exists
  input  logic [PathCostW-1:0]         p1_i,
  input  logic [PathCostW-1:0]         p2e_i,       // P2 of this step (adaptive or not)
  input  logic [DispCountW-1:0]        num_disp_i,
  output logic [MaxDisp*PathCostW-1:0] l_o,
  output logic [PathCostW-1:0]         min_o
);
  localparam int W  = PathCostW + 2;  // sums of two path-width values
  localparam int Np = 1 << $clog2(MaxDisp);

  logic [W-1:0] jump;
  logic [W-1:0] v [MaxDisp];
  assign jump = W'(prev_min_i) + W'(p2e_i);

  always_comb begin
    for (int d = 0; d < MaxDisp; d++) begin
      v[d] = W'(prev_i[d*PathCostW +: PathCostW]);
      if (d >= 1) begin
        if (W'(prev_i[(d-1)*PathCostW +: PathCostW]) + W'(p1_i) < v[d])
          v[d] = W'(prev_i[(d-1)*PathCostW +: PathCostW]) + W'(p1_i);
      end
      if (d + 1 < MaxDisp) begin
        if (32'(d + 1) < 32'(num_disp_i) &&
            W'(prev_i[(d+1)*PathCostW +: PathCostW]) + W'(p1_i) < v[d])
          v[d] = W'(prev_i[(d+1)*PathCostW +: PathCostW]) + W'(p1_i);
      end
      if (jump < v[d]) v[d] = jump;
    end
  end

  // L = C + v - m; v >= m always (every candidate is at least m), and L <= CostMax + P2 fits
  always_comb begin
    for (int d = 0; d < MaxDisp; d++) begin
      if (32'(d) >= 32'(num_disp_i)) begin
        l_o[d*PathCostW +: PathCostW] = '0;
      end else if (!valid_i) begin
        l_o[d*PathCostW +: PathCostW] = PathCostW'(cost_i[d*CostW +: CostW]);
      end else begin
        l_o[d*PathCostW +: PathCostW] =
            PathCostW'(W'(cost_i[d*CostW +: CostW]) + v[d] - W'(prev_min_i));
      end
    end
  end

  // minimum over the active lanes: a binary tree in heap order
  logic [PathCostW-1:0] t [1:2*Np-1];
  always_comb begin
    for (int i = 0; i < Np; i++) begin
      t[Np + i] = (i < MaxDisp && 32'(i) < 32'(num_disp_i)) ? l_o[(i % MaxDisp)*PathCostW +: PathCostW] : '1;
    end
    for (int i = Np - 1; i >= 1; i--) begin
      t[i] = (t[2*i] < t[2*i+1]) ? t[2*i] : t[2*i+1];
    end
    min_o = t[1];  // in the process: Icarus 11 does not update a continuous assign from t[1]
  end

endmodule

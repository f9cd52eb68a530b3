// The census cost of N lanes (docs/fixed_point.md s3), shared by csgm_cost (N = MaxDisp, lane 0 is
// d = 0) and csgm_cost_fold (N = Lanes, lane 0 is d = g * Lanes): lane i holds the disparity
// d = base_i + i and costs C = popcount(cl ^ cr[i]) for d < num_disp, 0 for d >= num_disp.
// Combinational.
module csgm_cost_lanes #(
  parameter int N          = csgm_params_pkg::MaxDisp,
  parameter int CensusBits = csgm_params_pkg::CensusBits,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW
) (
  input  logic [DispCountW-1:0]   base_i,      // disparity of lane 0
  input  logic [DispCountW-1:0]   num_disp_i,
  input  logic [CensusBits-1:0]   cl_i,        // the left word
  input  logic [N*CensusBits-1:0] cr_i,        // lane i: the right word of x - d (clamped)
  output logic [N*CostW-1:0]      cost_o
);
  function automatic logic [CostW-1:0] popcount(input logic [CensusBits-1:0] v);
    popcount = '0;
    for (int b = 0; b < CensusBits; b++) popcount = popcount + CostW'(v[b]);
  endfunction

  always_comb begin
    for (int i = 0; i < N; i++) begin
      cost_o[i*CostW +: CostW] = (32'(base_i) + 32'(i) < 32'(num_disp_i)) ?
                                 popcount(cl_i ^ cr_i[i*CensusBits +: CensusBits]) : '0;
    end
  end
endmodule

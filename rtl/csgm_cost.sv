// Stage `cost` (docs/fixed_point.md s3): C(x, y, d) = popcount(cL(x, y) ^ cR(max(x - d, 0), y)) for
// d < num_disp (lanes d >= num_disp are 0).  The right census words of the row sit in a shift
// register of MaxDisp slots; at the first pixel of a row every slot is loaded with cR(0, y), which
// is the left-border clamp.  One register stage.  The census words leave with the costs: the stripe
// buffer of csgm_aggregate keeps them instead of the costs.
module csgm_cost #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int CensusBits = csgm_params_pkg::CensusBits,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [DispCountW-1:0]       num_disp_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  logic [CensusBits-1:0]       in_cl_i,
  input  logic [CensusBits-1:0]       in_cr_i,
  input  logic [7:0]                  in_grey_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output logic [MaxDisp*CostW-1:0]    out_cost_o,
  output logic [CensusBits-1:0]       out_cl_o,
  output logic [CensusBits-1:0]       out_cr_o,
  output logic [7:0]                  out_grey_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
`ifndef SYNTHESIS
`ifndef __ICARUS__
  if ((1 << CostW) <= CensusBits) begin : g_width_check
    $error("csgm_cost: CostW too narrow for CensusBits");
  end
`endif
`endif

  logic ce, fire;
  assign ce         = !out_valid_o || out_ready_i;
  assign in_ready_o = ce;
  assign fire       = in_valid_i && ce;

  logic [CensusBits-1:0] sr_q [MaxDisp];
  logic [CensusBits-1:0] sr_d [MaxDisp];
  logic                  row_start;
  assign row_start = in_flags_i[csgm_pkg::FlagSol];

  always_comb begin
    sr_d[0] = in_cr_i;
    for (int d = 1; d < MaxDisp; d++) sr_d[d] = row_start ? in_cr_i : sr_q[d-1];
  end

  logic [MaxDisp*CensusBits-1:0] sr_v;
  always_comb begin
    for (int d = 0; d < MaxDisp; d++) sr_v[d*CensusBits +: CensusBits] = sr_d[d];
  end
  logic [MaxDisp*CostW-1:0] cost;
  csgm_cost_lanes #(.N(MaxDisp), .CensusBits(CensusBits), .CostW(CostW), .DispCountW(DispCountW)) u_lanes (
    .base_i(DispCountW'(0)), .num_disp_i, .cl_i(in_cl_i), .cr_i(sr_v), .cost_o(cost)
  );

  // one register per slot (generate: Verilator does not unroll long loops of array assignments)
  for (genvar d = 0; d < MaxDisp; d++) begin : g_sr
    always_ff @(posedge clk_i) begin
      if (fire) sr_q[d] <= sr_d[d];
    end
  end
  always_ff @(posedge clk_i) begin
    if (fire) begin
      out_cost_o  <= cost;
      out_cl_o    <= in_cl_i;
      out_cr_o    <= in_cr_i;
      out_grey_o  <= in_grey_i;
      out_flags_o <= in_flags_i;
    end
  end
  logic out_valid_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (ce) out_valid_q <= in_valid_i;
  end
  assign out_valid_o = out_valid_q;

`ifndef SYNTHESIS
  csgm_stream_check #(.Width(MaxDisp*CostW + 2*CensusBits + 8 + csgm_pkg::FlagsW), .Name("cost out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_cost_o, out_cl_o, out_cr_o, out_grey_o, out_flags_o})
  );
`endif
endmodule

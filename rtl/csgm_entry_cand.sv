// The candidates of a folded vertical or diagonal path step, formed as the beat enters the path
// stage (docs/rtl.md "Lane folding"): its group g_i of the predecessor's vector, from cur_i, or
// from nxt_i while the previous pixel's last beat is still in the path stage (pend_i: the words
// shift as that beat leaves), through csgm_path_cand (both edges), registered with the
// predecessor's minimum on en_i.  The path stage then only adds (csgm_sgm_path CandIn).
module csgm_entry_cand #(
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int Lanes      = csgm_params_pkg::Lanes,
  parameter int Groups     = 2,
  parameter int GW         = 1,
  parameter int W          = PathCostW + 2,
  parameter int PE         = (Groups * Lanes + 1) * PathCostW   // {minimum, vector}
) (
  input  logic                  clk_i,
  input  logic                  en_i,
  input  logic [GW-1:0]         g_i,
  input  logic                  pend_i,
  input  logic [PE-1:0]         cur_i,
  input  logic [PE-1:0]         nxt_i,
  input  logic [PathCostW-1:0]  p1_i,
  input  logic [DispCountW-1:0] num_disp_i,
  output logic [Lanes*W-1:0]    cand_o,
  output logic [PathCostW-1:0]  pmin_o
);
  localparam int PV = Groups * Lanes * PathCostW;
  logic [PE-1:0]             src;
  logic [Lanes*PathCostW-1:0] grp;
  logic [PathCostW-1:0]      lo, hi;
  logic [Lanes*W-1:0]        cand;
  assign src = pend_i ? nxt_i : cur_i;
  csgm_lane_sel #(.Width(PathCostW), .Lanes(Lanes), .Groups(Groups), .GW(GW)) u_sel (
    .vec_i(src[PV-1:0]), .g_i, .grp_o(grp), .lo_o(lo), .hi_o(hi));
  csgm_path_cand #(.PathCostW(PathCostW), .DispCountW(DispCountW), .Lanes(Lanes), .GW(GW), .W(W)) u_cand (
    .prev_i(grp), .lo_i(lo), .hi_i(hi), .g_i, .hi_ok_i(1'b1), .p1_i, .num_disp_i, .cand_o(cand));
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      cand_o <= cand;
      pmin_o <= src[PV +: PathCostW];
    end
  end
endmodule

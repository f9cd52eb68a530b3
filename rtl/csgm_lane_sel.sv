// Lane folding (docs/rtl.md "Lane folding"): the lane group g of a vector of Groups x Lanes lanes
// of Width bits, and the lanes just outside it, lo_o = lane g Lanes - 1 (0 for g = 0) and
// hi_o = lane (g + 1) Lanes (0 for the last group): the neighbours d - 1, d + 1 of a path step
// across the group's edges.  An AND-OR select (an index times a width in a part-select can become
// a multiply).  Groups = 1: the vector itself.
module csgm_lane_sel #(
  parameter int Width  = 8,
  parameter int Lanes  = 4,
  parameter int Groups = 1,
  parameter int GW     = 1    // bits of g_i
) (
  input  logic [Groups*Lanes*Width-1:0] vec_i,
  input  logic [GW-1:0]                 g_i,
  output logic [Lanes*Width-1:0]        grp_o,
  output logic [Width-1:0]              lo_o,
  output logic [Width-1:0]              hi_o
);
  localparam int GL = Lanes * Width;
  if (Groups == 1) begin : g_one
    logic unused_g;
    assign unused_g = ^g_i;
    assign grp_o = vec_i;
    assign lo_o  = '0;
    assign hi_o  = '0;
  end else begin : g_sel
    always_comb begin
      grp_o = '0;
      lo_o  = '0;
      hi_o  = '0;
      for (int k = 0; k < Groups; k++) begin
        grp_o = grp_o | ((32'(g_i) == k) ? vec_i[k*GL +: GL] : '0);
        if (k >= 1) lo_o = lo_o | ((32'(g_i) == k) ? vec_i[(k > 0 ? k*GL - Width : 0) +: Width] : '0);
        if (k + 1 < Groups) hi_o = hi_o | ((32'(g_i) == k) ? vec_i[(k + 1 < Groups ? (k+1)*GL : 0) +: Width] : '0);
      end
    end
  end
endmodule

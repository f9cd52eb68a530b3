// Lane folding (docs/rtl.md "Lane folding"): a stream of whole vectors (Groups x Lanes lanes of
// Width bits and a payload) as a beat stream of Groups beats per vector, beat g the lanes
// g Lanes .. g Lanes + Lanes - 1, the payload on every beat.  No register: the vector is taken when
// its last beat is.  Groups = 1: a wire.
module csgm_lanes_scatter #(
  parameter int Width  = 8,
  parameter int Lanes  = 4,
  parameter int Groups = 1,
  parameter int PayW   = 1
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,
  input  logic                          in_valid_i,
  output logic                          in_ready_o,
  input  logic [Groups*Lanes*Width-1:0] in_data_i,
  input  logic [PayW-1:0]               in_pay_i,
  output logic                          out_valid_o,
  input  logic                          out_ready_i,
  output logic [Lanes*Width-1:0]        out_data_o,
  output logic [PayW-1:0]               out_pay_o
);
  localparam int GW = (Groups > 1) ? $clog2(Groups) : 1;
  logic [GW-1:0] g_q;
  logic          last;
  assign last        = 32'(g_q) == Groups - 1;
  assign out_valid_o = in_valid_i;
  assign out_pay_o   = in_pay_i;
  assign in_ready_o  = out_ready_i && last;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) g_q <= '0;
    else if (in_valid_i && out_ready_i) g_q <= last ? '0 : g_q + GW'(1);
  end
  logic [Width-1:0] unused_lo, unused_hi;
  csgm_lane_sel #(.Width(Width), .Lanes(Lanes), .Groups(Groups), .GW(GW)) u_sel (
    .vec_i(in_data_i), .g_i(g_q), .grp_o(out_data_o), .lo_o(unused_lo), .hi_o(unused_hi));
endmodule

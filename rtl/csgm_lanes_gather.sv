// Lane folding (docs/rtl.md "Lane folding"): a beat stream (Groups beats of Lanes lanes per
// vector, the payload on every beat) back into whole vectors, one output register: the vector is
// complete, and leaves, with its last beat (whose payload it carries).  The first Groups - 1 beats
// of the next vector are taken while the output waits.
module csgm_lanes_gather #(
  parameter int Width  = 8,
  parameter int Lanes  = 4,
  parameter int Groups = 1,
  parameter int PayW   = 1
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,
  input  logic                          in_valid_i,
  output logic                          in_ready_o,
  input  logic [Lanes*Width-1:0]        in_data_i,
  input  logic [PayW-1:0]               in_pay_i,
  output logic                          out_valid_o,
  input  logic                          out_ready_i,
  output logic [Groups*Lanes*Width-1:0] out_data_o,
  output logic [PayW-1:0]               out_pay_o
);
  localparam int GW = (Groups > 1) ? $clog2(Groups) : 1;
  logic [GW-1:0] g_q;
  logic          last, fire, out_valid_q;
  logic [Groups*Lanes*Width-1:0] full;
  logic [0:0] unused_min;
  assign last       = 32'(g_q) == Groups - 1;
  assign in_ready_o = !last || !out_valid_q || out_ready_i;
  assign fire       = in_valid_i && in_ready_o;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) g_q <= '0;
    else if (fire) g_q <= last ? '0 : g_q + GW'(1);
  end
  csgm_lane_acc #(.Width(Width), .Lanes(Lanes), .Groups(Groups), .GW(GW), .MinW(1)) u_acc (
    .clk_i, .en_i(fire), .g_i(g_q), .l_i(in_data_i), .min_i(1'b0), .full_o(full), .min_o(unused_min));
  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (fire && last) out_valid_q <= 1'b1;
    else if (out_ready_i) out_valid_q <= 1'b0;
  end
  always_ff @(posedge clk_i) begin
    if (fire && last) begin
      out_data_o <= full;
      out_pay_o  <= in_pay_i;
    end
  end
  assign out_valid_o = out_valid_q;
endmodule

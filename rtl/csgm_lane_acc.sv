// Lane folding (docs/rtl.md "Lane folding"): a pixel's result arrives as Groups beats of Lanes
// lanes (beat g = lanes g Lanes .. g Lanes + Lanes - 1) with a partial minimum each.  The first
// Groups - 1 beats are kept (en_i: a beat done, g_i its index); at the last beat full_o is the whole
// vector (the kept beats and this beat's l_i) and min_o the minimum over all beats (MinW bits; the
// running minimum and this beat's min_i).  full_o and min_o are meant at the last beat only.
// Groups = 1: full_o = l_i, min_o = min_i.
module csgm_lane_acc #(
  parameter int Width  = 8,
  parameter int Lanes  = 4,
  parameter int Groups = 1,
  parameter int GW     = 1,
  parameter int MinW   = 1
) (
  input  logic                          clk_i,
  input  logic                          en_i,
  input  logic [GW-1:0]                 g_i,
  input  logic [Lanes*Width-1:0]        l_i,
  input  logic [MinW-1:0]               min_i,
  output logic [Groups*Lanes*Width-1:0] full_o,
  output logic [MinW-1:0]               min_o
);
  localparam int GL = Lanes * Width;
  if (Groups == 1) begin : g_one
    logic unused;
    assign unused = clk_i ^ en_i ^ (^g_i);
    assign full_o = l_i;
    assign min_o  = min_i;
  end else begin : g_acc
    logic [(Groups-1)*GL-1:0] acc_q;
    for (genvar k = 0; k < Groups - 1; k++) begin : g_keep
      always_ff @(posedge clk_i) begin
        if (en_i && 32'(g_i) == k) acc_q[k*GL +: GL] <= l_i;
      end
    end
    assign full_o = {l_i, acc_q};
    csgm_run_min #(.Width(MinW), .N(1), .Groups(Groups)) u_run (
      .clk_i, .en_i, .first_i(g_i == '0), .min_i, .min_o);
  end
endmodule

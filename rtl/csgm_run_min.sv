// Running minima over the beats of a folded pixel (docs/rtl.md "Lane folding"): N independent
// minima of Width bits; a beat with first_i starts them, every beat with en_i takes part, and
// min_o is the minimum over the pixel's beats so far, the current one included (at the pixel's
// last beat: its minimum).  Groups = 1 (not folded): min_o = min_i.
module csgm_run_min #(
  parameter int Width  = 8,
  parameter int N      = 1,
  parameter int Groups = 1
) (
  input  logic                 clk_i,
  input  logic                 en_i,
  input  logic                 first_i,
  input  logic [N*Width-1:0]   min_i,
  output logic [N*Width-1:0]   min_o
);
  if (Groups == 1) begin : g_one
    logic unused;
    assign unused = clk_i ^ en_i ^ first_i;
    assign min_o = min_i;
  end else begin : g_run
    logic [N*Width-1:0] rmin_q;
    always_ff @(posedge clk_i) begin
      if (en_i) rmin_q <= min_o;
    end
    always_comb begin
      for (int k = 0; k < N; k++) begin
        min_o[k*Width +: Width] = (first_i || min_i[k*Width +: Width] < rmin_q[k*Width +: Width]) ?
                                  min_i[k*Width +: Width] : rmin_q[k*Width +: Width];
      end
    end
  end
endmodule

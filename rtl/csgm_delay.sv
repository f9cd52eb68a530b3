// Delay line: Depth register stages on one clock enable, no reset, no taps, so Vivado and Yosys
// map it to shift-register LUTs (SRL16/SRLC32) instead of Depth flip-flops per bit.  Used for the
// wide side data (the cost vector S) that travels next to a pipelined computation.  Depth 0 is a
// wire.
module csgm_delay #(
  parameter int Width = 1,
  parameter int Depth = 1
) (
  input  logic             clk_i,
  input  logic             ce_i,
  input  logic [Width-1:0] d_i,
  output logic [Width-1:0] q_o
);
  if (Depth == 0) begin : g_wire
    logic unused_clk;
    assign unused_clk = clk_i ^ ce_i;
    assign q_o = d_i;
  end else if (Depth == 1) begin : g_reg
    always_ff @(posedge clk_i) begin
      if (ce_i) q_o <= d_i;
    end
  end else begin : g_line
    logic [Depth*Width-1:0] line_q;   // stage 0 in the low bits
    always_ff @(posedge clk_i) begin
      if (ce_i) line_q <= {line_q[(Depth-1)*Width-1:0], d_i};
    end
    assign q_o = line_q[(Depth-1)*Width +: Width];
  end
endmodule

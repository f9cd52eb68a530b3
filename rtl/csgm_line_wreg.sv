// The write port of a path line buffer (csgm_aggregate), registered or not: Reg = 1 holds the
// write (enable, address, word) for one cycle, so that the path units and their running minima end
// in these registers instead of the RAM input.  Used where the word is read back no earlier than a
// few pixels later (lane folding: the next row's read, >= 3 pixels on, docs/rtl.md).  Reg = 0: wires.
module csgm_line_wreg #(
  parameter int Width = 8,
  parameter int XW    = 8,
  parameter bit Reg   = 1'b1
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             we_i,
  input  logic [XW-1:0]    waddr_i,
  input  logic [Width-1:0] wdata_i,
  output logic             we_o,
  output logic [XW-1:0]    waddr_o,
  output logic [Width-1:0] wdata_o
);
  if (Reg) begin : g_reg
    logic             we_q;
    logic [XW-1:0]    waddr_q;
    logic [Width-1:0] wdata_q;
    always_ff @(posedge clk_i) begin
      if (!rst_ni) we_q <= 1'b0;
      else         we_q <= we_i;
    end
    always_ff @(posedge clk_i) begin
      if (we_i) begin
        waddr_q <= waddr_i;
        wdata_q <= wdata_i;
      end
    end
    assign we_o    = we_q;
    assign waddr_o = waddr_q;
    assign wdata_o = wdata_q;
  end else begin : g_wire
    logic unused;
    assign unused  = clk_i ^ rst_ni;
    assign we_o    = we_i;
    assign waddr_o = waddr_i;
    assign wdata_o = wdata_i;
  end
endmodule

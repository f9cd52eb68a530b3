// Adaptive-P2 table: p2e[k] = p2_adaptive ? max(P1, P2 / max(1, k)) : P2 for every intensity step
// k = |I(p) - I(q)| in 0..255 (docs/fixed_point.md s4), the same table as the model's P2Table.
// Built between frames after build_i: one entry issued per cycle into a pipelined restoring
// divider (csgm_divider, DivStages stages), then an entry register, so the table is complete
// 256 + DivStages + 1 cycles after build_i (266 for 9-bit path costs); busy_o is high until then and the core takes no pixel.
// NumPorts combinational read ports (registers, so every path unit of a pixel reads in parallel).
module csgm_p2_table #(
  parameter int PathCostW = csgm_params_pkg::PathCostW,
  parameter int NumPorts  = 8,
  parameter int DivStages = PathCostW   // register stages of the P2 / k division (one quotient bit each)
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,
  input  logic                          build_i,
  input  logic [PathCostW-1:0]          p1_i,
  input  logic [PathCostW-1:0]          p2_i,
  input  logic                          adaptive_i,
  output logic                          busy_o,
  input  logic [NumPorts*8-1:0]         step_i,   // |I(p) - I(q)| per port
  output logic [NumPorts*PathCostW-1:0] p2e_o
);
  localparam int Lat  = DivStages + 1;            // issue to write
  localparam int CntW = $clog2(256 + Lat + 1);

  logic [PathCostW-1:0] table_q [256];
  logic                 busy_q, busy_d;
  logic [CntW-1:0]      cnt_q, cnt_d;             // cycles since build_i
  logic                 issue;

  always_comb begin
    busy_d = busy_q;
    cnt_d  = cnt_q;
    if (build_i) begin
      busy_d = 1'b1;
      cnt_d  = '0;
    end else if (busy_q) begin
      cnt_d = cnt_q + CntW'(1);
      if (cnt_q == CntW'(255 + Lat)) busy_d = 1'b0;
    end
  end
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      cnt_q  <= '0;
    end else begin
      busy_q <= busy_d;
      cnt_q  <= cnt_d;
    end
  end
  assign issue = busy_q && !build_i && cnt_q < CntW'(256);

  // P2 / k: PathCostW-bit dividend, 8-bit divisor (k = 0 is replaced by P2 below)
  logic                 dv;
  logic [PathCostW-1:0] dq;
  logic [7:0]           dk;
  csgm_divider #(.NumW(PathCostW), .DenW(8), .QuotW(PathCostW), .Shift(0), .Stages(DivStages), .PayW(8)) u_div (
    .clk_i, .rst_ni, .ce_i(1'b1), .valid_i(issue), .num_i(p2_i), .den_i(cnt_q[7:0]), .pay_i(cnt_q[7:0]),
    .valid_o(dv), .quot_o(dq), .pay_o(dk)
  );
  logic [PathCostW-1:0] quot;
  assign quot = (dk == 8'd0) ? p2_i : dq;

  logic                 ev_q;
  logic [7:0]           ek_q;
  logic [PathCostW-1:0] entry_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) ev_q <= 1'b0;
    else         ev_q <= dv && !build_i;
  end
  always_ff @(posedge clk_i) begin
    ek_q    <= dk;
    entry_q <= !adaptive_i ? p2_i : ((quot > p1_i) ? quot : p1_i);
  end
  always_ff @(posedge clk_i) begin
    if (ev_q && !build_i) table_q[ek_q] <= entry_q;
  end
  assign busy_o = busy_q || build_i;

  for (genvar i = 0; i < NumPorts; i++) begin : g_ports
    assign p2e_o[i*PathCostW +: PathCostW] = table_q[step_i[i*8 +: 8]];
  end
endmodule

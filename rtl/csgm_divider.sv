// Restoring division over a pipeline: quot_o = floor(num_i / (den_i * 2^Shift)) when that fits in
// QuotW bits (the caller's ranges guarantee it), one quotient bit per step from the top:
//   rem = num; for i = QuotW-1 .. 0: if rem >= den << (i + Shift) { rem -= den << (i + Shift); q[i] = 1 }
// exactly the steps of docs/fixed_point.md (a zero divisor gives all ones; callers override it).
// The QuotW steps are spread over Stages register stages (ceil(QuotW / Stages) steps each, any
// stage left over only registers), so the latency is exactly Stages cycles on ce_i whatever QuotW
// is; Stages = 0 is combinational.  pay_i travels with its operands.
module csgm_divider #(
  parameter int NumW   = 16,
  parameter int DenW   = 8,
  parameter int QuotW  = 8,
  parameter int Shift  = 0,
  parameter int Stages = 4,
  parameter int PayW   = 1
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             ce_i,
  input  logic             valid_i,
  input  logic [NumW-1:0]  num_i,
  input  logic [DenW-1:0]  den_i,
  input  logic [PayW-1:0]  pay_i,
  output logic             valid_o,
  output logic [QuotW-1:0] quot_o,
  output logic [PayW-1:0]  pay_o
);
  // compare width: no step can overflow it
  localparam int CW  = ((NumW > DenW + QuotW + Shift) ? NumW : DenW + QuotW + Shift) + 1;
  localparam int NS  = (Stages == 0) ? 1 : Stages;
  localparam int Sps = (QuotW + NS - 1) / NS;   // steps per stage

  for (genvar s = 0; s < NS; s++) begin : g_st
    logic [NumW-1:0]  rem_in;
    logic [QuotW-1:0] q_in;
    logic [DenW-1:0]  den_in;
    logic [PayW-1:0]  pay_in;
    logic             v_in;
    if (s == 0) begin : g_first
      assign rem_in = num_i;  assign q_in = '0;  assign den_in = den_i;  assign pay_in = pay_i;  assign v_in = valid_i;
    end else begin : g_next
      assign rem_in = g_st[s-1].rem;  assign q_in = g_st[s-1].q;  assign den_in = g_st[s-1].den;
      assign pay_in = g_st[s-1].pay;  assign v_in = g_st[s-1].vld;
    end
    logic [NumW-1:0]  rem_d;
    logic [QuotW-1:0] q_d;
    always_comb begin
      rem_d = rem_in;
      q_d   = q_in;
      for (int k = 0; k < Sps; k++) begin
        // step s * Sps + k, quotient bit QuotW - 1 - (s * Sps + k)
        if (s * Sps + k < QuotW) begin
          if (CW'(rem_d) >= (CW'(den_in) << (QuotW - 1 - (s * Sps + k) + Shift))) begin
            rem_d = NumW'(CW'(rem_d) - (CW'(den_in) << (QuotW - 1 - (s * Sps + k) + Shift)));
            q_d[QuotW - 1 - (s * Sps + k)] = 1'b1;
          end
        end
      end
    end
    logic [NumW-1:0]  rem;
    logic [QuotW-1:0] q;
    logic [DenW-1:0]  den;
    logic [PayW-1:0]  pay;
    logic             vld;
    if (Stages != 0) begin : g_reg
      always_ff @(posedge clk_i) begin
        if (!rst_ni)   vld <= 1'b0;
        else if (ce_i) vld <= v_in;
      end
      always_ff @(posedge clk_i) begin
        if (ce_i) begin
          rem <= rem_d;
          q   <= q_d;
          den <= den_in;
          pay <= pay_in;
        end
      end
    end else begin : g_comb
      assign rem = rem_d;  assign q = q_d;  assign den = den_in;  assign pay = pay_in;  assign vld = v_in;
    end
  end

  assign valid_o = g_st[NS-1].vld;
  assign quot_o  = g_st[NS-1].q;
  assign pay_o   = g_st[NS-1].pay;
  logic unused_rem;
  assign unused_rem = ^{g_st[NS-1].rem, g_st[NS-1].den, (Stages == 0) ? {clk_i, rst_ni, ce_i} : 3'b0};
endmodule

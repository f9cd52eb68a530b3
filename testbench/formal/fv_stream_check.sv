// Formal wrapper of the protocol checker csgm_stream_check (docs/formal.md, jobs sc_sound and
// sc_complete): the checker raises an alarm exactly on the streams that break the valid/ready rule.
// run_formal.py reads the checker without SYNTHESIS (its checks are simulation-only code) and turns
// each `assert (...) else $error(...)` of its copy into a labelled assertion CHK_<n>.
//   sc_sound     (FV_SC_SOUND defined): A_proto assumes a stream that keeps the rule; the checker's
//                assertions CHK_* are the properties: it never raises a false alarm.
//   sc_complete  the checker's assertions become assumptions (chformal -assert2assume: the checker
//                stays silent); P_sc_rule asserts the rule: no violation passes unflagged.
// Every input is free (valid, ready, data, resets anywhere) apart from A_reset and, in sc_sound,
// A_proto.
`include "fv_macros.svh"

module fv_stream_check #(
  parameter int Width = 3
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             valid_i,
  input  logic             ready_i,
  input  logic [Width-1:0] data_i
);
  csgm_stream_check #(.Width(Width), .Name("fv")) dut (.clk_i, .rst_ni, .valid_i, .ready_i, .data_i);

  reg fv_pv = 1'b0;
  always @(posedge clk_i) fv_pv <= 1'b1;
  always @(*) if (!fv_pv) A_reset: assume (!rst_ni);

  // the rule, from the ports: a beat on offer (valid, not taken) out of reset must be offered again,
  // unchanged, in the next cycle unless that cycle is a reset
  reg             fv_offer;     // previous cycle: out of reset, valid and not ready
  reg [Width-1:0] fv_data;      // previous cycle's data
  always @(posedge clk_i) begin
    fv_offer <= rst_ni && valid_i && !ready_i;
    fv_data  <= data_i;
  end
  wire fv_drop   = fv_pv && rst_ni && fv_offer && !valid_i;
  wire fv_change = fv_pv && rst_ni && fv_offer && data_i != fv_data;

`ifdef FV_SC_SOUND
  always @(posedge clk_i) if (fv_pv) A_proto: assume (!fv_drop && !fv_change);
`else
  always @(posedge clk_i) begin
    // P_sc_rule: with the checker silent, the stream kept the rule in every cycle
    if (fv_pv) P_sc_rule: assert (!fv_drop && !fv_change);
  end
  // covers: a held beat, then taken; a beat on offer withdrawn by a reset (no alarm due)
  always @(posedge clk_i) begin
    if (fv_pv && rst_ni) `FV_COVER(C_sc_held_taken, fv_offer && valid_i && ready_i)
    if (fv_pv) `FV_COVER(C_sc_reset_offer, $past(rst_ni && valid_i && !ready_i) && !rst_ni && !valid_i)
  end
`endif
endmodule

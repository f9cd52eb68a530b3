// Formal wrapper of the output stage (csgm_median, which drives m_axis of csgm_top) for the BMC of
// testbench/formal/run_formal.py (job `out_stage`, docs/formal.md).  Parameters are overridden to
// a small frame buffer (MaxWidth, MaxHeight); every input is free except the assumptions A_*.
`include "fv_macros.svh"

module fv_out_stage #(
  parameter int MaxWidth = 8,
  parameter int MaxHeight = 8,
  parameter int XW = 4,
  parameter int YW = 4,
  parameter int MinSize = csgm_params_pkg::Min_width,
  parameter int LayersPerStage = 1,   // csgm_top's value (the median network: 9 register stages)
  parameter int PayW = 2   // the payload (24 bits in csgm_top) only travels along: 2 bits keep the BMC fast
) (
  input  logic          clk_i,
  input  logic          rst_ni,
  input  logic [XW-1:0] width_i,
  input  logic [YW-1:0] height_i,
  input  logic          median_i,
  input  logic          in_valid_i,
  input  logic [15:0]   in_word_i,
  input  logic [PayW-1:0] in_pay_i,
  input  logic          in_sof_i,
  input  logic          out_ready_i
);
  logic        in_ready, out_valid;
  logic [15:0] out_word;
  logic [PayW-1:0] out_pay;
  logic [3:0]  out_flags;
  csgm_median #(.MaxWidth(MaxWidth), .XW(XW), .YW(YW), .PayW(PayW), .LayersPerStage(LayersPerStage)) dut (
    .clk_i, .rst_ni, .width_i, .height_i, .median_i,
    .in_valid_i, .in_ready_o(in_ready), .in_word_i, .in_pay_i, .in_sof_i,
    .out_valid_o(out_valid), .out_ready_i, .out_word_o(out_word), .out_pay_o(out_pay),
    .out_flags_o(out_flags)
  );

  reg fv_pv = 1'b0;
  reg fv_rst_was;
  always @(posedge clk_i) begin
    fv_pv      <= 1'b1;
    fv_rst_was <= rst_ni;
  end
  wire fv_run = fv_pv && fv_rst_was && rst_ni;

  // A_reset: the proof starts in reset
  always @(*) if (!fv_pv) A_reset: assume (!rst_ni);
  // A_size: the runtime frame size is in range and changes only in reset (csgm_top changes it
  // only with an empty pipeline; P_cfg_only_idle of the framer job)
  always @(*) A_size: assume (32'(width_i) >= MinSize && 32'(width_i) <= MaxWidth &&
                              32'(height_i) >= MinSize && 32'(height_i) <= MaxHeight);
  // (combinational, on explicit registers: a clocked assumption would constrain the inputs of a
  // cycle only from the next one on, too late for the combinational helpers of the median props)
  reg [XW-1:0] fv_w_was;
  reg [YW-1:0] fv_h_was;
  reg          fv_m_was;
  always @(posedge clk_i) begin
    fv_w_was <= width_i; fv_h_was <= height_i; fv_m_was <= median_i;
  end
  always @(*) if (fv_pv && rst_ni)
    A_size_stable: assume (width_i == fv_w_was && height_i == fv_h_was && median_i == fv_m_was);

  wire in_fire  = in_valid_i && in_ready;
  wire out_fire = out_valid && out_ready_i;
  // observer: beats taken in minus beats sent out since reset (one up/down counter: far easier
  // for the BMC than two counters).  The output position and P_out_framing are in
  // csgm_median_props.svh, which sees the stage's internals for its helper invariants.
  reg [7:0]    n_held;
  always @(posedge clk_i) begin
    if (!rst_ni) begin
      n_held <= '0;
    end else begin
      if (in_fire && !out_fire) n_held <= n_held + 8'd1;
      if (!in_fire && out_fire) n_held <= n_held - 8'd1;
    end
  end

  always @(posedge clk_i) begin
    if (fv_run) begin
      // P_out_hold: m_axis rule: valid, data and sideband held while valid and not ready
      if ($past(out_valid && !out_ready_i))
        P_out_hold: assert (out_valid && $stable(out_word) && $stable(out_pay) && $stable(out_flags));
    end
    if (fv_pv && rst_ni) begin
      // P_no_beat_without_input: no output beat (nor one on offer) that an accepted input beat
      // does not account for: beats out never catch up with beats in
      if (out_valid) P_no_beat_without_input: assert (n_held != 8'd0);
      // P_out_le_in: never more beats out than in (the difference would wrap past 255)
      P_out_le_in: assert (n_held <= 8'd128);
    end
    if (fv_pv && !fv_rst_was) P_out_reset: assert (!out_valid);
  end

  // covers: a whole frame out, and a beat held under backpressure
  always @(posedge clk_i) begin
    if (fv_run) begin
      `FV_COVER(C_frame_out, out_fire && out_flags[csgm_pkg::FlagEof])
      `FV_COVER(C_held, $past(out_valid && !out_ready_i) && out_fire)
    end
  end
endmodule

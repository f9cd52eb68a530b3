// Stage `lr_check` (docs/fixed_point.md s8): right-view disparities from the same aggregated costs
// and the left-right consistency check, in backward order (each row x = w-1 .. 0).
//
// A window of MaxDisp running minima slides with x: at pixel x, slot j is the right pixel
// xr = x - j and takes S(x, j) ("<=": the later, lower d wins a tie); slot 0 is then final, dR(x).
// The left words wait MaxDisp-1 beats in a delay line, after which dR(x - d*) (d* < MaxDisp) is
// final and sits in a history of the last MaxDisp right disparities.  After the last pixel of a
// frame the stage makes MaxDisp-1 flush beats without input.  The history, the delay line, the
// check and the flush are csgm_lr_check_eval (shared with csgm_lr_check_fold); one beat is one
// step of it.
module csgm_lr_check #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int AggCostW   = csgm_params_pkg::AggCostW,
  parameter int DispIdxW   = csgm_params_pkg::DispIdxW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int XW         = csgm_params_pkg::XW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [DispCountW-1:0]       num_disp_i,
  input  logic                        lr_check_i,
  input  logic [3:0]                  lr_tol_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  csgm_pkg::disp_word_t        in_word_i,
  input  logic [DispIdxW-1:0]         in_dint_i,
  input  logic [7:0]                  in_conf_i,
  input  logic [MaxDisp*AggCostW-1:0] in_s_i,
  input  logic [XW-1:0]               in_x_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,
  output logic [7:0]                  out_conf_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int A  = AggCostW;

  logic ce, flushing, in_beat;
  assign in_ready_o = ce && !flushing;
  assign in_beat    = ce && !flushing && in_valid_i;

  // ---- right view: sliding window of running minima -----------------------------------------
  logic [A-1:0]        wb_q [MaxDisp];
  logic [DispIdxW-1:0] wd_q [MaxDisp];
  logic                wv_q [MaxDisp];
  logic [MaxDisp*A-1:0]        wb_n;
  logic [MaxDisp*DispIdxW-1:0] wd_n;
  logic [MaxDisp-1:0]          wv_n;
  for (genvar j = 0; j < MaxDisp; j++) begin : g_window
    // slot j after this pixel: the old slot j+1 (xr = x - j from x+1), nothing at a row start
    logic [A-1:0]        ob;
    logic [DispIdxW-1:0] od;
    logic                ov;
    if (j + 1 < MaxDisp) begin : g_shift
      assign ob = in_flags_i[csgm_pkg::FlagSol] ? '0 : wb_q[j+1];
      assign od = in_flags_i[csgm_pkg::FlagSol] ? '0 : wd_q[j+1];
      assign ov = !in_flags_i[csgm_pkg::FlagSol] && wv_q[j+1];
    end else begin : g_last
      assign ob = '0;
      assign od = '0;
      assign ov = 1'b0;
    end
    // the new candidate d = j is lower than every d in the old slot: entry 0, so it wins a tie
    logic unused_v, unused_p;
    csgm_argmin #(.N(2), .W(A), .IdxW(DispIdxW), .LevelsPerStage(0), .PayW(1)) u_min (
      .clk_i, .rst_ni, .ce_i(1'b0), .valid_i(1'b0),
      .val_i({ob, in_s_i[j*A +: A]}), .idx_i({od, DispIdxW'(j)}), .en_i({ov, 32'(j) < 32'(num_disp_i)}),
      .pay_i(1'b0), .valid_o(unused_v), .min_o(wb_n[j*A +: A]), .idx_o(wd_n[j*DispIdxW +: DispIdxW]),
      .any_o(wv_n[j]), .pay_o(unused_p)
    );
    // per-slot registers (generate: Verilator does not unroll long loops of array assignments)
    always_ff @(posedge clk_i) begin
      if (in_beat) begin
        wb_q[j] <= wb_n[j*A +: A];
        wd_q[j] <= wd_n[j*DispIdxW +: DispIdxW];
        wv_q[j] <= wv_n[j];
      end
    end
  end

  // history, delay line of the left words, check, output, flush: one step per beat
  csgm_lr_check_eval #(.MaxDisp(MaxDisp), .DispIdxW(DispIdxW), .XW(XW)) u_eval (
    .clk_i, .rst_ni, .lr_check_i, .lr_tol_i, .ce_o(ce), .flushing_o(flushing),
    .pix_i(in_beat), .flush_i(in_beat && in_flags_i[csgm_pkg::FlagEof]),
    .word_i(in_word_i), .dint_i(in_dint_i), .conf_i(in_conf_i), .x_i(in_x_i), .flags_i(in_flags_i),
    .dr_i(wd_n[0 +: DispIdxW]),
    .out_valid_o, .out_ready_i, .out_word_o, .out_conf_o, .out_flags_o
  );

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (MaxDisp < 2) begin : g_disp_check
    $error("csgm_lr_check: MaxDisp must be at least 2");
  end
`endif
  csgm_stream_check #(.Width(16 + 8 + csgm_pkg::FlagsW), .Name("lr_check out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_word_o, out_conf_o, out_flags_o})
  );
`endif
endmodule

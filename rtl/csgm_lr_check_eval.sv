// The per-pixel half of stage `lr_check` (docs/fixed_point.md s8), used by csgm_lr_check_fold: the history of the last MaxDisp final right disparities, the delay line of
// the left words (MaxDisp-1 steps), the check and the output register, and the flush after a
// frame.  The caller owns the window of running minima and gives one *step* per pixel: pix_i with
// the pixel's left word and dr_i = its final dR(x) (slot 0 of the window after the pixel).
// After flush_i the stage makes MaxDisp-1 flush steps without input (flushing_o high), so the
// last pixels leave the delay line.
//
// A step happens on pix_i (the caller gives it only with ce_o && !flushing_o) or, while
// flushing, on ce_o.  Latency: a pixel's word leaves MaxDisp-1 steps after its own step, plus
// two register stages (check, output).
module csgm_lr_check_eval #(
  parameter int MaxDisp  = csgm_params_pkg::MaxDisp,
  parameter int DispIdxW = csgm_params_pkg::DispIdxW,
  parameter int XW       = csgm_params_pkg::XW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic                        lr_check_i,
  input  logic [3:0]                  lr_tol_i,
  output logic                        ce_o,         // the pipeline may advance (output not held)
  output logic                        flushing_o,   // flush steps in progress: give no pix_i
  input  logic                        pix_i,        // a step with a pixel
  input  logic                        flush_i,      // start the flush (the frame's last pixel is in)
  input  csgm_pkg::disp_word_t        word_i,
  input  logic [DispIdxW-1:0]         dint_i,
  input  logic [7:0]                  conf_i,
  input  logic [XW-1:0]               x_i,
  input  logic [csgm_pkg::FlagsW-1:0] flags_i,
  input  logic [DispIdxW-1:0]         dr_i,         // dR(x) of the step's pixel
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,
  output logic [7:0]                  out_conf_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int K  = MaxDisp - 1;                        // delay of the left words
  localparam int LW = 16 + DispIdxW + 8 + XW + csgm_pkg::FlagsW;
  localparam int FW = (K > 1) ? $clog2(K + 1) : 1;

  logic ce, beat, flushing_q, flushing_d;
  logic [FW-1:0] fcnt_q, fcnt_d;
  assign ce         = !out_valid_o || out_ready_i;
  assign ce_o       = ce;
  assign flushing_o = flushing_q;
  assign beat       = pix_i || (ce && flushing_q);       // a step

  always_comb begin
    flushing_d = flushing_q;
    fcnt_d     = fcnt_q;
    if (flush_i) begin
      flushing_d = 1'b1;
      fcnt_d     = '0;
    end else if (beat && flushing_q) begin
      fcnt_d = fcnt_q + FW'(1);
      if (fcnt_q == FW'(K - 1)) flushing_d = 1'b0;
    end
  end
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      flushing_q <= 1'b0;
      fcnt_q     <= '0;
    end else begin
      flushing_q <= flushing_d;
      fcnt_q     <= fcnt_d;
    end
  end

  // history of final right disparities: hist[i] = dR of the step i steps ago (0 = this step)
  logic [DispIdxW-1:0] hist_q [K];
  logic [DispIdxW-1:0] hist_n [MaxDisp];
  always_comb begin
    hist_n[0] = dr_i;   // in flush steps a don't-care: no evaluated pixel refers to it
    for (int i = 1; i < MaxDisp; i++) hist_n[i] = hist_q[i-1];
  end
  for (genvar i = 0; i < K; i++) begin : g_hist
    always_ff @(posedge clk_i) begin
      if (beat) hist_q[i] <= hist_n[i];
    end
  end

  // ---- left words: delay line of K steps -----------------------------------------------------
  logic [LW-1:0] dl_q [K];
  logic          dv_q [K];
  for (genvar i = 0; i < K; i++) begin : g_delay
    logic [LW-1:0] d_in;
    logic          v_in;
    if (i == 0) begin : g_first
      assign d_in = {word_i, dint_i, conf_i, x_i, flags_i};
      assign v_in = pix_i;
    end else begin : g_next
      assign d_in = dl_q[i-1];
      assign v_in = dv_q[i-1];
    end
    always_ff @(posedge clk_i) begin
      if (beat) dl_q[i] <= d_in;
    end
    always_ff @(posedge clk_i) begin
      if (!rst_ni) dv_q[i] <= 1'b0;
      else if (beat) dv_q[i] <= v_in;
    end
  end

  // the pixel leaving the delay line
  logic [csgm_pkg::DispWordW-1:0] lw;
  logic [DispIdxW-1:0]         ld;
  logic [7:0]                  lc;
  logic [XW-1:0]               lx;
  logic [csgm_pkg::FlagsW-1:0] lf;
  assign {lw, ld, lc, lx, lf} = dl_q[K-1];

  // check stage: the leaving pixel and dR(x - d*), registered, so the compare with the tolerance
  // does not follow the window update of this step (hist_n[0])
  logic [MaxDisp*DispIdxW-1:0] hist_v;
  logic [DispIdxW-1:0]         dr, dr_at;
  always_comb begin
    for (int i = 0; i < MaxDisp; i++) hist_v[i*DispIdxW +: DispIdxW] = hist_n[i];
    dr_at = DispIdxW'(K) - ld;                              // d* <= K: always a slot of the history
    dr    = hist_v[32'(dr_at)*DispIdxW +: DispIdxW];        // dR(x - d*)
  end
  logic                        cv_q, cinv_q;
  logic [csgm_pkg::DispWordW-1:0] cw_q;
  logic [DispIdxW-1:0]         cd_q, cr_q;
  logic [7:0]                  cc_q;
  logic [csgm_pkg::FlagsW-1:0] cf_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) cv_q <= 1'b0;
    else if (ce) cv_q <= beat && dv_q[K-1];
  end
  always_ff @(posedge clk_i) begin
    if (beat && dv_q[K-1]) begin
      cw_q   <= lw;
      cd_q   <= ld;
      cr_q   <= dr;
      cc_q   <= lc;
      cf_q   <= lf;
      cinv_q <= lx < XW'(ld);   // the right pixel x - d* is outside the image
    end
  end

  logic [DispIdxW:0] dd;
  logic              bad;
  always_comb begin
    dd  = (cd_q > cr_q) ? {1'b0, cd_q - cr_q} : {1'b0, cr_q - cd_q};
    bad = cinv_q || dd > (DispIdxW+1)'(lr_tol_i);
  end

  logic out_valid_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (ce) out_valid_q <= cv_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && cv_q) begin
      out_word_o  <= (lr_check_i && cw_q != csgm_pkg::DispWordInvalid && bad) ? csgm_pkg::DispWordInvalid : cw_q;
      out_conf_o  <= cc_q;
      out_flags_o <= cf_q;
    end
  end
  assign out_valid_o = out_valid_q;

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (MaxDisp < 2) begin : g_disp_check
    $error("csgm_lr_check_eval: MaxDisp must be at least 2");
  end
`endif
`endif
endmodule

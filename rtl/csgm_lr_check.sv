// Stage `lr_check` (docs/fixed_point.md s8): right-view disparities from the same aggregated costs
// and the left-right consistency check, in backward order (each row x = w-1 .. 0).
//
// A window of MaxDisp running minima slides with x: at pixel x, slot j is the right pixel
// xr = x - j and takes S(x, j) ("<=": the later, lower d wins a tie); slot 0 is then final, dR(x).
// The left words wait MaxDisp-1 beats in a delay line, after which dR(x - d*) (d* < MaxDisp) is
// final and sits in a history of the last MaxDisp right disparities.  After the last pixel of a
// frame the stage makes MaxDisp-1 flush beats without input.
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
  localparam int K  = MaxDisp - 1;                        // delay of the left words
  localparam int LW = 16 + DispIdxW + 8 + XW + csgm_pkg::FlagsW;
  localparam int FW = (K > 1) ? $clog2(K + 1) : 1;

  logic ce, beat, flushing_q, flushing_d;
  logic [FW-1:0] fcnt_q, fcnt_d;
  assign ce         = !out_valid_o || out_ready_i;
  assign in_ready_o = ce && !flushing_q;
  assign beat       = ce && (flushing_q || in_valid_i);

  logic in_beat;
  assign in_beat = ce && !flushing_q && in_valid_i;

  always_comb begin
    flushing_d = flushing_q;
    fcnt_d     = fcnt_q;
    if (in_beat && in_flags_i[csgm_pkg::FlagEof]) begin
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

  // history of final right disparities: hist[i] = dR of the beat i beats ago (0 = this beat)
  logic [DispIdxW-1:0] hist_q [K];
  logic [DispIdxW-1:0] hist_n [MaxDisp];
  always_comb begin
    hist_n[0] = wd_n[0 +: DispIdxW];   // in flush beats a don't-care: no evaluated pixel refers to it
    for (int i = 1; i < MaxDisp; i++) hist_n[i] = hist_q[i-1];
  end
  for (genvar i = 0; i < K; i++) begin : g_hist
    always_ff @(posedge clk_i) begin
      if (beat) hist_q[i] <= hist_n[i];
    end
  end

  // ---- left words: delay line of K beats -----------------------------------------------------
  logic [LW-1:0] dl_q [K];
  logic          dv_q [K];
  for (genvar i = 0; i < K; i++) begin : g_delay
    logic [LW-1:0] d_in;
    logic          v_in;
    if (i == 0) begin : g_first
      assign d_in = {in_word_i, in_dint_i, in_conf_i, in_x_i, in_flags_i};
      assign v_in = in_beat;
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
  // does not follow the window update of this beat (hist_n[0])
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
    $error("csgm_lr_check: MaxDisp must be at least 2");
  end
`endif
  csgm_stream_check #(.Width(16 + 8 + csgm_pkg::FlagsW), .Name("lr_check out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_word_o, out_conf_o, out_flags_o})
  );
`endif
endmodule

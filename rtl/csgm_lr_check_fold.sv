// Stage `lr_check` for every F (issue 14, docs/rtl.md "Folded cost and LR check"; at F = 1 the
// unfolded stage, which replaced the former csgm_lr_check bit for bit and in its order: backward
// order, one word per pixel, MaxDisp-1 flush steps after the pixel with the end-of-frame flag), from a beat stream of
// F = MaxDisp / Lanes beats per pixel: beat g carries S(x, d) of d = g*Lanes .. g*Lanes + Lanes-1
// (lane i at [i*AggCostW +: AggCostW]) and the pixel's word, d*, confidence, x, flags repeated.
//
// Window of running minima (MaxDisp slots): slot j <- min(old slot j+1, S(x, j))
// for j < num_disp (old slot j+1 empty at a row start and for j = MaxDisp-1).  Beat g updates the
// slots g*L .. g*L+L-1 with L compares (csgm_argmin of 2, the unfolded module's tie rule: the new,
// lower d wins) and reads the old slots g*L+1 .. g*L+L, which no earlier beat of the pixel wrote.
// The slots sit in a ring that turns by L positions per beat: at beat g, ring position p holds slot
// (g*L + p) mod MaxDisp, so lane i always reads positions i+1 and writes position MaxDisp-L+i, with
// no multiplexer; at g = F-1 position L (slot 0, already new) is masked as the empty slot MaxDisp.
//
// Per pixel (csgm_lr_check_eval): one step on beat 0, with the left
// word and dR(x) = slot 0 after beat 0; the flush starts with the last beat of the end-of-frame
// pixel.  Schedule: one beat per cycle sustained (in_ready_o = the output not held and no flush),
// a pixel every F cycles.  Latency: a pixel's word leaves MaxDisp-1 steps after its beat 0, plus
// two register stages (counted in steps: the following pixels' beat 0s or
// the flush steps).
module csgm_lr_check_fold #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int Lanes      = csgm_params_pkg::Lanes,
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
  input  logic [Lanes*AggCostW-1:0]   in_s_i,
  input  logic [XW-1:0]               in_x_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,
  output logic [7:0]                  out_conf_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int A  = AggCostW;
  localparam int L  = Lanes;
  localparam int F  = MaxDisp / Lanes;                 // beats per pixel
  localparam int GW = (F > 1) ? $clog2(F) : 1;

  logic ce, flushing, in_beat, first, last;
  logic [GW-1:0] g_q;
  assign in_ready_o = ce && !flushing;
  assign in_beat    = ce && !flushing && in_valid_i;
  assign first      = g_q == '0;
  assign last       = g_q == GW'(F - 1);

  always_ff @(posedge clk_i) begin
    if (!rst_ni) g_q <= '0;
    else if (in_beat) g_q <= last ? '0 : g_q + GW'(1);
  end

  // ---- right view: the window of running minima, as a ring turning by L per beat -------------
  logic [MaxDisp*A-1:0]        rb_q, rb_d;    // position p at [p*A +: A]
  logic [MaxDisp*DispIdxW-1:0] rd_q, rd_d;
  logic [MaxDisp-1:0]          rv_q, rv_d;
  logic [L*A-1:0]        nb;
  logic [L*DispIdxW-1:0] nd;
  logic [L-1:0]          nv;
  logic [DispIdxW-1:0]   base;
  assign base = DispIdxW'(32'(g_q) * L);
  for (genvar i = 0; i < L; i++) begin : g_lane
    // the old slot g*L+i+1 (ring position i+1), empty at a row start and past the last slot
    logic [A-1:0]        ob;
    logic [DispIdxW-1:0] od;
    logic                ov;
    logic [DispIdxW-1:0] j;        // this lane's slot (disparity) g*L + i
    assign j = base + DispIdxW'(i);
    if (i + 1 < MaxDisp) begin : g_shift
      logic empty;
      if (i + 1 < L) begin : g_inner
        assign empty = in_flags_i[csgm_pkg::FlagSol];
      end else begin : g_edge       // position L: slot g*L+L, or (g = F-1) slot 0, already new
        assign empty = in_flags_i[csgm_pkg::FlagSol] || last;
      end
      assign ob = empty ? '0 : rb_q[(i+1)*A +: A];
      assign od = empty ? '0 : rd_q[(i+1)*DispIdxW +: DispIdxW];
      assign ov = !empty && rv_q[i+1];
    end else begin : g_one
      // F = 1: lane L-1 is slot MaxDisp-1, whose old slot MaxDisp is past the window
      assign ob = '0;
      assign od = '0;
      assign ov = 1'b0;
    end
    logic unused_v, unused_p;
    csgm_argmin #(.N(2), .W(A), .IdxW(DispIdxW), .LevelsPerStage(0), .PayW(1)) u_min (
      .clk_i, .rst_ni, .ce_i(1'b0), .valid_i(1'b0),
      .val_i({ob, in_s_i[i*A +: A]}), .idx_i({od, j}), .en_i({ov, 32'(j) < 32'(num_disp_i)}),
      .pay_i(1'b0), .valid_o(unused_v), .min_o(nb[i*A +: A]), .idx_o(nd[i*DispIdxW +: DispIdxW]),
      .any_o(nv[i]), .pay_o(unused_p)
    );
  end
  // turn the ring: position p takes position p+L; the beat's new slots go to the last L positions
  if (F > 1) begin : g_turn
    assign rb_d = {nb, rb_q[MaxDisp*A-1 : L*A]};
    assign rd_d = {nd, rd_q[MaxDisp*DispIdxW-1 : L*DispIdxW]};
    assign rv_d = {nv, rv_q[MaxDisp-1 : L]};
  end else begin : g_flat
    assign rb_d = nb;
    assign rd_d = nd;
    assign rv_d = nv;
  end
  // position 0 (the old slot g*L) is never read: no lane takes an old slot j, only j+1
  logic unused_pos0;
  assign unused_pos0 = ^{rb_q[0 +: A], rd_q[0 +: DispIdxW], rv_q[0]};
  always_ff @(posedge clk_i) begin
    if (in_beat) begin
      rb_q <= rb_d;
      rd_q <= rd_d;
      rv_q <= rv_d;
    end
  end

  // ---- per pixel: one step on beat 0 (dR(x) = lane 0 of beat 0, slot 0) ----------------------
  csgm_lr_check_eval #(.MaxDisp(MaxDisp), .DispIdxW(DispIdxW), .XW(XW)) u_eval (
    .clk_i, .rst_ni, .lr_check_i, .lr_tol_i, .ce_o(ce), .flushing_o(flushing),
    .pix_i(in_beat && first), .flush_i(in_beat && last && in_flags_i[csgm_pkg::FlagEof]),
    .word_i(in_word_i), .dint_i(in_dint_i), .conf_i(in_conf_i), .x_i(in_x_i), .flags_i(in_flags_i),
    .dr_i(nd[0 +: DispIdxW]),
    .out_valid_o, .out_ready_i, .out_word_o, .out_conf_o, .out_flags_o
  );

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (MaxDisp < 2) begin : g_disp_check
    $error("csgm_lr_check_fold: MaxDisp must be at least 2");
  end
  if (Lanes < 1 || F * Lanes != MaxDisp) begin : g_lanes_check
    $error("csgm_lr_check_fold: Lanes must divide MaxDisp");
  end
`endif
  csgm_stream_check #(.Width(16 + 8 + csgm_pkg::FlagsW), .Name("lr_check_fold out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_word_o, out_conf_o, out_flags_o})
  );
`endif
endmodule

// Stage `wta` (docs/fixed_point.md s7): winner takes all (equal cost: lowest disparity wins), the
// uniqueness test, the confidence and the fixed-point parabola subpixel step.  S is passed on for
// the right view of csgm_lr_check.  Pipeline (global stall): input register, argmin, second best
// and neighbours, then the two small restoring divisions (8-bit and 4-bit quotients) and the word.
module csgm_wta #(
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int AggCostW   = csgm_params_pkg::AggCostW,
  parameter int DispIdxW   = csgm_params_pkg::DispIdxW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int XW         = csgm_params_pkg::XW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [DispCountW-1:0]       num_disp_i,
  input  logic [6:0]                  uniqueness_i,  // percent, 0 = off
  input  logic                        subpixel_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  logic [MaxDisp*AggCostW-1:0] in_s_i,
  input  logic [XW-1:0]               in_x_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output logic [15:0]                 out_word_o,   // 16*d* + delta, or 0xFFFF
  output logic [DispIdxW-1:0]         out_dint_o,   // d* (also when the word is invalid)
  output logic [7:0]                  out_conf_o,
  output logic [MaxDisp*AggCostW-1:0] out_s_o,
  output logic [XW-1:0]               out_x_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o
);
  localparam int A  = AggCostW;
  localparam int Np = 1 << $clog2(MaxDisp);
  localparam int SW = MaxDisp * A;
  localparam int PW = XW + csgm_pkg::FlagsW;   // position and flags travel together

  logic ce;
  assign ce         = !out_valid_o || out_ready_i;
  assign in_ready_o = ce;

  // ---- stage 0: input register ---------------------------------------------------------------
  logic          v0_q;
  logic [SW-1:0] s0_q;
  logic [PW-1:0] p0_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v0_q <= 1'b0;
    else if (ce) v0_q <= in_valid_i;
  end
  always_ff @(posedge clk_i) begin
    if (ce && in_valid_i) begin
      s0_q <= in_s_i;
      p0_q <= {in_x_i, in_flags_i};
    end
  end

  // argmin over the active lanes, ties to the lower index: heap-ordered tree
  logic [A-1:0]        tv [1:2*Np-1];
  logic [DispIdxW-1:0] ti [1:2*Np-1];
  logic                te [1:2*Np-1];   // entry holds an active lane
  always_comb begin
    for (int i = 0; i < Np; i++) begin
      te[Np + i] = i < MaxDisp && 32'(i) < 32'(num_disp_i);
      tv[Np + i] = s0_q[(i % MaxDisp)*A +: A];
      ti[Np + i] = DispIdxW'(i % MaxDisp);
    end
    for (int i = Np - 1; i >= 1; i--) begin
      // the left child has the lower indices: it wins unless the right one is strictly smaller
      if (te[2*i] && (!te[2*i+1] || tv[2*i] <= tv[2*i+1])) begin
        tv[i] = tv[2*i];  ti[i] = ti[2*i];  te[i] = 1'b1;
      end else begin
        tv[i] = tv[2*i+1];  ti[i] = ti[2*i+1];  te[i] = te[2*i+1];
      end
    end
  end

  // ---- stage 1: winner known -----------------------------------------------------------------
  logic                v1_q;
  logic [SW-1:0]       s1_q;
  logic [PW-1:0]       p1_q;
  logic [A-1:0]        best1_q;
  logic [DispIdxW-1:0] bd1_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v1_q <= 1'b0;
    else if (ce) v1_q <= v0_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v0_q) begin
      s1_q    <= s0_q;
      p1_q    <= p0_q;
      best1_q <= tv[1];
      bd1_q   <= ti[1];
    end
  end

  // second best away from the winner's neighbours: min over |d - d*| >= 2
  logic [A-1:0] uv [1:2*Np-1];
  logic         ue [1:2*Np-1];
  always_comb begin
    for (int i = 0; i < Np; i++) begin
      ue[Np + i] = i < MaxDisp && 32'(i) < 32'(num_disp_i) &&
                   (32'(i) + 1 < 32'(bd1_q) || 32'(i) > 32'(bd1_q) + 1);
      uv[Np + i] = s1_q[(i % MaxDisp)*A +: A];
    end
    for (int i = Np - 1; i >= 1; i--) begin
      if (ue[2*i] && (!ue[2*i+1] || uv[2*i] <= uv[2*i+1])) begin
        uv[i] = uv[2*i];  ue[i] = 1'b1;
      end else begin
        uv[i] = uv[2*i+1];  ue[i] = ue[2*i+1];
      end
    end
  end
  // neighbours of the winner (valid only when 1 <= d* <= D-2)
  logic [A-1:0] sa, sb;
  logic         has_nb;
  always_comb begin
    sa = '0;
    sb = '0;
    for (int d = 0; d < MaxDisp; d++) begin
      if (d + 1 == 32'(bd1_q)) sa = s1_q[d*A +: A];
      if (d == 32'(bd1_q) + 1) sb = s1_q[d*A +: A];
    end
    has_nb = bd1_q != '0 && 32'(bd1_q) + 2 <= 32'(num_disp_i);
  end

  // ---- stage 2: second best, neighbours ------------------------------------------------------
  logic                v2_q;
  logic [SW-1:0]       s2v_q;
  logic [PW-1:0]       p2_q;
  logic [A-1:0]        best2_q, sec2_q, sa2_q, sb2_q;
  logic                sec_ok2_q, nb2_q;
  logic [DispIdxW-1:0] bd2_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) v2_q <= 1'b0;
    else if (ce) v2_q <= v1_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v1_q) begin
      s2v_q     <= s1_q;
      p2_q      <= p1_q;
      best2_q   <= best1_q;
      bd2_q     <= bd1_q;
      sec2_q    <= uv[1];
      sec_ok2_q <= ue[1];
      sa2_q     <= sa;
      sb2_q     <= sb;
      nb2_q     <= has_nb;
    end
  end

  // confidence: (255 * (S2 - S*)) / S2, quotient 0..255 (restoring division, 8 steps)
  localparam int CN = A + 8;
  logic [CN-1:0] cnum, crem;
  logic [7:0]    cq;
  logic [A-1:0]  gap;
  assign gap = sec2_q - best2_q;
  always_comb begin
    cnum = CN'(gap) * CN'(255);
    crem = cnum;
    cq   = '0;
    for (int i = 7; i >= 0; i--) begin
      if ((CN+8)'(crem) >= ((CN+8)'(sec2_q) << i)) begin
        crem  = CN'((CN+8)'(crem) - ((CN+8)'(sec2_q) << i));
        cq[i] = 1'b1;
      end
    end
  end
  logic [7:0] conf;
  assign conf = !sec_ok2_q ? 8'd255 : (sec2_q == '0 ? 8'd0 : cq);

  // uniqueness: invalid iff S2 exists and 100 * S* > (100 - U) * S2
  logic [A+7:0] lhs, rhs;
  logic         unique_ok;
  logic [6:0]   keep;
  assign keep      = 7'd100 - uniqueness_i;
  assign lhs       = (A+8)'(best2_q) * (A+8)'(100);
  assign rhs       = (A+8)'(sec2_q) * (A+8)'(keep);
  assign unique_ok = uniqueness_i == '0 || !sec_ok2_q || lhs <= rhs;

  // subpixel: den = a + b - 2c, q = (16 |a - b| + den) / (2 den), 0..8 (restoring division, 4 steps)
  localparam int SN = A + 6;
  logic [SN-1:0] den, diff, snum, srem;
  logic [3:0]    sq;
  logic          a_gt_b;
  logic [A-1:0]  amb, bma;
  assign amb = sa2_q - sb2_q;
  assign bma = sb2_q - sa2_q;
  always_comb begin
    den    = SN'(sa2_q) + SN'(sb2_q) - (SN'(best2_q) << 1);
    a_gt_b = sa2_q > sb2_q;
    diff   = a_gt_b ? SN'(amb) : SN'(bma);
    snum   = (diff << 4) + den;
    srem   = snum;
    sq     = '0;
    for (int i = 3; i >= 0; i--) begin
      if ((SN+5)'(srem) >= ((SN+5)'(den) << (i + 1))) begin
        srem  = SN'((SN+5)'(srem) - ((SN+5)'(den) << (i + 1)));
        sq[i] = 1'b1;
      end
    end
  end
  logic [15:0] word;
  always_comb begin
    word = {{(16-DispIdxW-4){1'b0}}, bd2_q, 4'd0};
    if (subpixel_i && nb2_q && den != '0) begin
      word = a_gt_b ? word + 16'(sq) : word - 16'(sq);
    end
    if (!unique_ok) word = 16'hFFFF;
  end

  // ---- output --------------------------------------------------------------------------------
  logic out_valid_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (ce) out_valid_q <= v2_q;
  end
  always_ff @(posedge clk_i) begin
    if (ce && v2_q) begin
      out_word_o  <= word;
      out_dint_o  <= bd2_q;
      out_conf_o  <= conf;
      out_s_o     <= s2v_q;
      {out_x_o, out_flags_o} <= p2_q;
    end
  end
  assign out_valid_o = out_valid_q;

`ifndef SYNTHESIS
  csgm_stream_check #(.Width(16 + DispIdxW + 8 + SW + PW), .Name("wta out")) u_check_out (
    .clk_i, .rst_ni, .valid_i(out_valid_o), .ready_i(out_ready_i),
    .data_i({out_word_o, out_dint_o, out_conf_o, out_s_o, out_x_o, out_flags_o})
  );
`endif
endmodule

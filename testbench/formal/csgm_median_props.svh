// Formal properties of the output stage csgm_median (docs/formal.md, job `out_stage`), read in the
// module's own scope: run_formal.py inserts `include "csgm_median_props.svh"` before the module's
// `endmodule` in its copy of the RTL (Yosys 0.23 has no `bind`), so rtl/csgm_median.sv itself never
// sees this file and Verilator, Icarus and synthesis are unaffected.
//
// P_out_framing: the output frames carry sof on their first beat and sol / eol / eof where width and
// height put them, for any input stream, any backpressure and resets anywhere (an observer counts the
// output handshakes: fm_ox, fm_oy).  A plain BMC of it needs more than 40 cycles to see a frame end
// through the 13-stage pipeline and its SAT problems double with every cycle (32 cycles: 6.5 s,
// 40: > 600 s); the H_* helpers below make it inductive, so ABC's pdr proves it for all depths.
// H_* are assertions like the P_* ones (checked, never assumed); they state where every beat in
// flight belongs:
//   H_front  the input schedule's counters stay in their documented ranges;
//   H_slot   the pipeline slots that hold an output pixel (v1 && has1, v2, vw, each registered layer
//            of the median network, the output register) hold consecutive raster positions,
//            the oldest one at the observer's position (fm_gp*: each slot's position, a ghost
//            register loaded with the slot's own enable);
//   H_next   the next pixel the schedule emits follows the youngest one in flight;
//   H_flags  the border flags of the window stage belong to the slot's position.

  reg fm_pv = 1'b0;
  reg fm_rst_was;
  always @(posedge clk_i) begin
    fm_pv      <= 1'b1;
    fm_rst_was <= rst_ni;
  end
  wire fm_ok = fm_pv && rst_ni;

  // ---- output observer: position of the next output beat (ports only) ----------------------------
  reg  [XW-1:0] fm_ox;
  reg  [YW-1:0] fm_oy;
  wire fm_oeol = fm_ox == width_i - XW'(1);
  wire fm_oeof = fm_oeol && fm_oy == height_i - YW'(1);
  always @(posedge clk_i) begin
    if (!rst_ni) begin
      fm_ox <= '0; fm_oy <= '0;
    end else if (out_valid_o && out_ready_i) begin
      fm_ox <= fm_oeol ? '0 : fm_ox + XW'(1);
      if (fm_oeol) fm_oy <= fm_oeof ? '0 : fm_oy + YW'(1);
    end
  end

  // ---- positions ----------------------------------------------------------------------------------
  function automatic [3:0] fm_flags(input [XW-1:0] x, input [YW-1:0] y, input [XW-1:0] w,
                                    input [YW-1:0] h);
    fm_flags[csgm_pkg::FlagSof] = x == '0 && y == '0;
    fm_flags[csgm_pkg::FlagSol] = x == '0;
    fm_flags[csgm_pkg::FlagEol] = x == w - XW'(1);
    fm_flags[csgm_pkg::FlagEof] = x == w - XW'(1) && y == h - YW'(1);
  endfunction
  // the raster position after (x, y), {y, x}
  function automatic [XW+YW-1:0] fm_succ(input [XW+YW-1:0] p, input [XW-1:0] w, input [YW-1:0] h);
    logic [XW-1:0] x;
    logic [YW-1:0] y;
    {y, x} = p;
    if (x != w - XW'(1)) fm_succ = {y, x + XW'(1)};
    else if (y != h - YW'(1)) fm_succ = {y + YW'(1), XW'(0)};
    else fm_succ = '0;
  endfunction

  // ---- ghost positions of the slots ---------------------------------------------------------------
  // the slots that can hold an output pixel, from the output backwards: the output register, the
  // registered network layers (last first), the window register (vw), stage 2 (v2), stage 1
  // (v1 && has1); each with its position {y, x} (stage 1: the stage's own xo1, yo1; the others a
  // ghost register loaded with the slot's own enable)
  localparam int FmNet = NetStages;
  localparam int FmS   = FmNet + 4;
  localparam int FmP   = XW + YW;
  reg [FmP-1:0]       fm_g2, fm_gw, fm_go;
  reg [FmNet*FmP-1:0] fm_gn;      // registered network layer k at [k*FmP +: FmP], first layer k = 0
  logic [FmNet-1:0]   fm_vn;      // their valid bits
  for (genvar l = 0; l < NetLayers; l++) begin : g_fm
    localparam bit Reg = ((l + 1) % LayersPerStage == 0) || l == NetLayers - 1;
    localparam int K = (l + 1) / LayersPerStage - (((l + 1) % LayersPerStage == 0) ? 1 : 0);
    if (Reg) begin : g_r
      assign fm_vn[K] = g_net[l].vld;
    end
  end
  always @(posedge clk_i) begin
    if (ce && v1_q) fm_g2 <= {yo1_q, xo1_q};
    if (ce && v2_q) fm_gw <= fm_g2;
    if (ce) fm_gn <= {fm_gn, fm_gw};    // shifts towards the last layer, the top bits drop
    if (ce && g_net[NetLayers-1].vld) fm_go <= fm_gn[(FmNet-1)*FmP +: FmP];
  end
  // the side delay line of the network (csgm_delay u_side): run_formal.py connects this wire to the
  // instance's register line after flatten (`connect -set`), stage k at [k*(16+PayW+FlagsW) +: ...],
  // the flags in its low bits
  localparam int FmSideW = 16 + PayW + csgm_pkg::FlagsW;
  wire [FmNet*FmSideW-1:0] fm_side_line;

  logic [FmS-1:0]     fm_sv;      // slot valid, slot 0 = the output register
  logic [FmS*FmP-1:0] fm_sp;      // slot position
  always_comb begin : fm_slots
    fm_sv[0] = out_valid_q;        fm_sp[0 +: FmP] = fm_go;
    for (int k = 0; k < FmNet; k++) begin
      fm_sv[FmNet - k] = fm_vn[k];  fm_sp[(FmNet - k)*FmP +: FmP] = fm_gn[k*FmP +: FmP];
    end
    fm_sv[FmNet + 1] = vw_q;            fm_sp[(FmNet + 1)*FmP +: FmP] = fm_gw;
    fm_sv[FmNet + 2] = v2_q;            fm_sp[(FmNet + 2)*FmP +: FmP] = fm_g2;
    fm_sv[FmNet + 3] = v1_q && has1_q;  fm_sp[(FmNet + 3)*FmP +: FmP] = {yo1_q, xo1_q};
  end
  // H_chain: walking from the output backwards, every valid slot holds the position after the
  // previous one, the first the observer's; the schedule's next output pixel follows the last
  logic           fm_chain_ok;
  logic [FmP-1:0] fm_next;
  always_comb begin : fm_chain
    logic [FmP-1:0] e;
    e = {fm_oy, fm_ox};
    fm_chain_ok = fm_ox < width_i && fm_oy < height_i;
    for (int i = 0; i < FmS; i++) begin
      if (fm_sv[i]) begin
        if (fm_sp[i*FmP +: FmP] != e) fm_chain_ok = 1'b0;
        e = fm_succ(e, width_i, height_i);
      end
    end
    fm_next = e;
  end
  // the flags each slot carries (from stage 2 on) belong to its position
  logic fm_flags_ok;
  always_comb begin : fm_fl
    fm_flags_ok = 1'b1;
    if (v2_q && {bot2_q, eol2_q, top2_q, left2_q} !=
                {fm_g2[FmP-1 -: YW] == height_i - YW'(1), fm_g2[XW-1:0] == width_i - XW'(1),
                 fm_g2[FmP-1 -: YW] == '0, fm_g2[XW-1:0] == '0}) fm_flags_ok = 1'b0;
    if (vw_q && fw_q != fm_flags(fm_gw[XW-1:0], fm_gw[FmP-1 -: YW], width_i, height_i))
      fm_flags_ok = 1'b0;
    for (int k = 0; k < FmNet; k++)
      if (fm_vn[k] && fm_side_line[k*FmSideW +: csgm_pkg::FlagsW] !=
                      fm_flags(fm_gn[k*FmP +: XW], fm_gn[k*FmP + XW +: YW], width_i, height_i))
        fm_flags_ok = 1'b0;
  end
  wire [YW:0] fm_h1 = (YW+1)'(height_i);

  // combinational assertions: Yosys checks them on the state of the same cycle (a clocked immediate
  // assertion is sampled into a register first, which would cost the induction one step)
  always @(*) begin
    if (fm_ok) begin
      H_front: assert (xi_q < width_i &&
                       (flush_q ? (yi_q == fm_h1 || (yi_q == fm_h1 + (YW+1)'(1) && xi_q == '0))
                                : yi_q < fm_h1));
      H_chain: assert (fm_chain_ok && (has_out ? {yo, xo} : FmP'(0)) == fm_next);
      H_flags: assert (fm_flags_ok);
      // P_out_framing: output frames leave with sof on the first beat, sol / eol / eof where the
      // size says
      if (out_valid_o)
        P_out_framing: assert (out_flags_o == fm_flags(fm_ox, fm_oy, width_i, height_i));
    end
  end

// Argmin tree: the minimum of the enabled entries and its index, with the one tie rule of the core
// (docs/fixed_point.md s7): equal cost, the entry at the lower position wins.  Callers order the
// entries by disparity (lowest first), so "lowest disparity wins" lives here and only here.  A
// disabled entry never wins; with no entry enabled, any_o is 0 (min_o and idx_o are then the last
// entry's, as an unbalanced tree of the same rule gives).
//
// Heap-ordered binary tree of compare-select nodes, a pipeline register after every
// LevelsPerStage levels and after the last (Latency = ceil(log2(N) / LevelsPerStage) cycles, all
// on ce_i, valid_i travelling with the data); LevelsPerStage = 0 is combinational (Latency 0).
// pay_i comes out with its result through a shift-register delay line.
module csgm_argmin #(
  parameter int N              = 16,
  parameter int W              = 12,
  parameter int IdxW           = 4,
  parameter int LevelsPerStage = 2,
  parameter int PayW           = 1,
  // derived, do not override
  parameter int Levels  = (N > 1) ? $clog2(N) : 0,
  parameter int Latency = (LevelsPerStage == 0) ? 0 : (Levels + LevelsPerStage - 1) / LevelsPerStage
) (
  input  logic              clk_i,
  input  logic              rst_ni,
  input  logic              ce_i,
  input  logic              valid_i,
  input  logic [N*W-1:0]    val_i,
  input  logic [N*IdxW-1:0] idx_i,
  input  logic [N-1:0]      en_i,
  input  logic [PayW-1:0]   pay_i,
  output logic              valid_o,
  output logic [W-1:0]      min_o,
  output logic [IdxW-1:0]   idx_o,
  output logic              any_o,
  output logic [PayW-1:0]   pay_o
);
  localparam int Np = 1 << Levels;   // leaves, padded with disabled entries

  logic [Np*W-1:0]    leaf_v;
  logic [Np*IdxW-1:0] leaf_i;
  logic [Np-1:0]      leaf_e;
  always_comb begin
    leaf_v = '0;
    leaf_i = '0;
    leaf_e = '0;
    leaf_v[N*W-1:0]    = val_i;
    leaf_i[N*IdxW-1:0] = idx_i;
    leaf_e[N-1:0]      = en_i;
  end

  // level l has Np >> l nodes; node k of level l is the winner of nodes 2k, 2k+1 of level l-1
  for (genvar l = 1; l <= Levels; l++) begin : g_lvl
    localparam int  M   = Np >> l;
    localparam bit  Reg = LevelsPerStage != 0 && (l % (LevelsPerStage == 0 ? 1 : LevelsPerStage) == 0 || l == Levels);
    logic [2*M*W-1:0]    pv;
    logic [2*M*IdxW-1:0] pi;
    logic [2*M-1:0]      pe;
    logic                pvld;
    if (l == 1) begin : g_leaves
      assign pv = leaf_v;  assign pi = leaf_i;  assign pe = leaf_e;  assign pvld = valid_i;
    end else begin : g_prev
      assign pv = g_lvl[l-1].v;  assign pi = g_lvl[l-1].ix;  assign pe = g_lvl[l-1].e;  assign pvld = g_lvl[l-1].vld;
    end
    logic [M*W-1:0]    v_d;
    logic [M*IdxW-1:0] ix_d;
    logic [M-1:0]      e_d;
    always_comb begin
      for (int k = 0; k < M; k++) begin
        // the left child has the lower positions: it wins unless the right one is strictly smaller
        if (pe[2*k] && (!pe[2*k+1] || pv[2*k*W +: W] <= pv[(2*k+1)*W +: W])) begin
          v_d[k*W +: W]       = pv[2*k*W +: W];
          ix_d[k*IdxW +: IdxW] = pi[2*k*IdxW +: IdxW];
          e_d[k]              = 1'b1;
        end else begin
          v_d[k*W +: W]       = pv[(2*k+1)*W +: W];
          ix_d[k*IdxW +: IdxW] = pi[(2*k+1)*IdxW +: IdxW];
          e_d[k]              = pe[2*k+1];
        end
      end
    end
    logic [M*W-1:0]    v;
    logic [M*IdxW-1:0] ix;
    logic [M-1:0]      e;
    logic              vld;
    if (Reg) begin : g_reg
      always_ff @(posedge clk_i) begin
        if (!rst_ni)   vld <= 1'b0;
        else if (ce_i) vld <= pvld;
      end
      always_ff @(posedge clk_i) begin
        if (ce_i) begin
          v  <= v_d;
          ix <= ix_d;
          e  <= e_d;
        end
      end
    end else begin : g_comb
      assign v = v_d;  assign ix = ix_d;  assign e = e_d;  assign vld = pvld;
    end
  end

  if (Levels == 0) begin : g_single
    assign valid_o = valid_i;
    assign min_o   = leaf_v[W-1:0];
    assign idx_o   = leaf_i[IdxW-1:0];
    assign any_o   = leaf_e[0];
  end else begin : g_root
    assign valid_o = g_lvl[Levels].vld;
    assign min_o   = g_lvl[Levels].v;
    assign idx_o   = g_lvl[Levels].ix;
    assign any_o   = g_lvl[Levels].e;
  end

  logic unused_ctl;   // a combinational tree has no register
  assign unused_ctl = (Latency == 0) ? (clk_i ^ rst_ni ^ ce_i) : 1'b0;

  csgm_delay #(.Width(PayW), .Depth(Latency)) u_pay (.clk_i, .ce_i, .d_i(pay_i), .q_o(pay_o));

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (N < 1 || LevelsPerStage < 0) begin : g_param_check
    $error("csgm_argmin: N must be at least 1 and LevelsPerStage at least 0");
  end
`endif
`endif
endmodule

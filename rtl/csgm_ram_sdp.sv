// Simple dual-port RAM, one clock, registered read, read-first on an address collision (a read and
// a write of the same address in the same cycle return the old word).  The one memory of the core:
// written in the template Yosys (memory_dff / memory_libmap) and Vivado infer.  No reset, no
// initial contents: every user writes before it reads.
//
// ReadLatency 1 (default): rdata_o is the word of the read enabled in the previous cycle and holds
// until the next read.  ReadLatency 2: one more output register (the block RAM's DOB_REG / the
// EBR's output register), loaded one cycle after the read, so the word of a read at cycle t is
// on rdata_o from t + 2; the clock-to-out of the RAM array then ends at a register.
// MemStyle chooses the memory (Vivado `ram_style`, honoured by Yosys's memory_libmap too):
// RamAuto (default: by size, as before), RamBlock, RamDistributed (LUT RAM), RamUltra
// (UltraRAM; Yosys: "huge"), RamRegisters (flip-flops).
module csgm_ram_sdp #(
  parameter int Depth       = 64,
  parameter int Width       = 8,
  parameter int ReadLatency = 1,
  parameter int MemStyle    = 0,   // 0 auto, 1 block, 2 distributed, 3 ultra, 4 registers
  // derived, do not override
  parameter int AddrW = (Depth > 1) ? $clog2(Depth) : 1
) (
  input  logic             clk_i,
  input  logic             we_i,
  input  logic [AddrW-1:0] waddr_i,
  input  logic [Width-1:0] wdata_i,
  input  logic             re_i,
  input  logic [AddrW-1:0] raddr_i,
  output logic [Width-1:0] rdata_o
);
  localparam int RamAuto = 0, RamBlock = 1, RamDistributed = 2, RamUltra = 3, RamRegisters = 4;
  logic [Width-1:0] rdata_q;

  // one array per style: the attribute must be a literal for Vivado
  if (MemStyle == RamBlock) begin : g_block
    (* ram_style = "block" *) logic [Width-1:0] mem_q [0:Depth-1];
    always_ff @(posedge clk_i) begin
      if (we_i) mem_q[waddr_i] <= wdata_i;
      if (re_i) rdata_q <= mem_q[raddr_i];
    end
  end else if (MemStyle == RamDistributed) begin : g_distributed
    (* ram_style = "distributed" *) logic [Width-1:0] mem_q [0:Depth-1];
    always_ff @(posedge clk_i) begin
      if (we_i) mem_q[waddr_i] <= wdata_i;
      if (re_i) rdata_q <= mem_q[raddr_i];
    end
  end else if (MemStyle == RamUltra) begin : g_ultra
    (* ram_style = "ultra" *) logic [Width-1:0] mem_q [0:Depth-1];
    always_ff @(posedge clk_i) begin
      if (we_i) mem_q[waddr_i] <= wdata_i;
      if (re_i) rdata_q <= mem_q[raddr_i];
    end
  end else if (MemStyle == RamRegisters) begin : g_registers
    (* ram_style = "registers" *) logic [Width-1:0] mem_q [0:Depth-1];
    always_ff @(posedge clk_i) begin
      if (we_i) mem_q[waddr_i] <= wdata_i;
      if (re_i) rdata_q <= mem_q[raddr_i];
    end
  end else begin : g_auto
    logic [Width-1:0] mem_q [0:Depth-1];
    always_ff @(posedge clk_i) begin
      if (we_i) mem_q[waddr_i] <= wdata_i;
      if (re_i) rdata_q <= mem_q[raddr_i];
    end
  end

  if (ReadLatency == 2) begin : g_outreg
    logic             re_q;
    logic [Width-1:0] rdata2_q;
    always_ff @(posedge clk_i) begin
      re_q <= re_i;
      if (re_q) rdata2_q <= rdata_q;
    end
    assign rdata_o = rdata2_q;
  end else begin : g_direct
    assign rdata_o = rdata_q;
  end

`ifndef SYNTHESIS
`ifndef __ICARUS__  // Icarus 11 has no elaboration-time $error
  if (Depth < 2) begin : g_depth_check
    $error("csgm_ram_sdp: Depth must be at least 2");
  end
  if (ReadLatency < 1 || ReadLatency > 2) begin : g_latency_check
    $error("csgm_ram_sdp: ReadLatency must be 1 or 2");
  end
  if (MemStyle < RamAuto || MemStyle > RamRegisters) begin : g_style_check
    $error("csgm_ram_sdp: MemStyle must be 0 (auto), 1 (block), 2 (distributed), 3 (ultra) or 4 (registers)");
  end
`endif
  always_ff @(posedge clk_i) begin
    if (we_i) assert (int'(waddr_i) < Depth) else $error("csgm_ram_sdp: write address %0d out of range", waddr_i);
    if (re_i) assert (int'(raddr_i) < Depth) else $error("csgm_ram_sdp: read address %0d out of range", raddr_i);
  end
`endif
endmodule

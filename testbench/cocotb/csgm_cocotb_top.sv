// The cocotb toplevel around csgm_axi_top: no ports, only variables the bus models drive.
// Why: Verilator 5.006 keeps a second, public copy of every port of the top module (scope
// csgm_axi_top, besides the real input in scope TOP) and re-assigns it from the input on every
// eval, so cocotb's VPI writes to csgm_axi_top's inputs were lost (arvalid written 1 reads 0 in the
// same time step; the reset edge never seen).  Variables with no driver in the design are written
// by VPI only and keep their value.  Same names as csgm_axi_top's ports (cocotbext-axi finds the
// buses by prefix).
module csgm_cocotb_top;
  // the inputs are written by cocotb only, the outputs read by it only
  /* verilator lint_off UNDRIVEN */
  /* verilator lint_off UNUSEDSIGNAL */
  localparam int AddrW = csgm_regs_pkg::CSGM_REGS_MIN_ADDR_WIDTH;
  logic clk_i, rst_ni;
  logic s_axil_awvalid, s_axil_awready, s_axil_wvalid, s_axil_wready, s_axil_bvalid, s_axil_bready;
  logic s_axil_arvalid, s_axil_arready, s_axil_rvalid, s_axil_rready;
  logic [AddrW-1:0] s_axil_awaddr, s_axil_araddr;
  logic [2:0] s_axil_awprot, s_axil_arprot;
  logic [31:0] s_axil_wdata, s_axil_rdata;
  logic [3:0] s_axil_wstrb;
  logic [1:0] s_axil_bresp, s_axil_rresp;
  logic s_axis_tvalid, s_axis_tready, s_axis_tuser, s_axis_tlast;
  logic [15:0] s_axis_tdata;
  logic m_axis_tvalid, m_axis_tready, m_axis_tlast;
  logic [15:0] m_axis_tdata;
  logic [24:0] m_axis_tuser;
  logic irq_o;

  /* verilator lint_on UNUSEDSIGNAL */
  /* verilator lint_on UNDRIVEN */

  csgm_axi_top u_dut (.*);
endmodule

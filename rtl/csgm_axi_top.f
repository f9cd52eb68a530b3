// csgm_axi_top (the core behind AXI4-Lite registers): the files it adds to csgm_top.f, in order.
// Tools read csgm_params_pkg.sv, csgm_top.f, then this list (testbench/axi/CMakeLists.txt,
// docs/integration.md).  regs/generated/ is written by scripts/regs/gen_regs.sh from
// regs/csgm_regs.rdl; regs/csgm_regs.vlt is the Verilator waiver for the generated code only.
regs/generated/csgm_regs_pkg.sv
regs/generated/csgm_regs.sv
csgm_axi_top.sv

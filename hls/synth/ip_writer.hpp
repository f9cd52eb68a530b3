// `csgm synth`, the Vivado IP packaging script: ip/package_ip.tcl packages csgm_axi_top (the core
// behind its AXI4-Lite registers, docs/integration.md) for Vivado's IP integrator with
// ipx::package_project: the AXI4-Lite slave s_axil, the AXI4-Stream slave s_axis and master
// m_axis, clk_i (associated with the three), rst_ni (active low), irq_o (level high), the register
// address block, and the HDL parameters of the configuration exposed (fixed: another
// configuration is another `csgm synth -c`).  Written next to the other flows by write_inputs().
#pragma once

#include <string>
#include <vector>

namespace csgm::synth {

struct IpInputs {
  std::string config;                // configuration name
  std::string description;           // its description
  std::string source_dir;            // the repository (rtl/ is read from it)
  std::string out_dir;               // the csgm synth folder (canonical)
  std::string params_pkg;            // the configuration's csgm_params_pkg.sv (copied into out_dir)
};

/// Writes out_dir/ip/package_ip.tcl and out_dir/ip/csgm_axi_top.f; appends them to files.  Returns
/// "" or what went wrong (a missing source, a parameter the packages do not define).
std::string write_ip_package(const IpInputs& in, std::vector<std::string>& files);

}  // namespace csgm::synth

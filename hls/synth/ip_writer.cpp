// csgm::synth::write_ip_package: ip/package_ip.tcl, the Vivado IP packaging of csgm_axi_top.
#include "ip_writer.hpp"
#include "synth_files.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <utility>

namespace fs = std::filesystem;

namespace csgm::synth {

namespace {

/// The value of `localparam [int] NAME = N;` in a package text, or -1.
long long localparam(const std::string& text, const std::string& name) {
  std::smatch m;
  if (std::regex_search(text, m, std::regex("localparam\\s+(int\\s+)?" + name + "\\s*=\\s*('h)?([0-9A-Fa-f]+)\\s*;")))
    return std::stoll(m[3].str(), nullptr, m[2].matched ? 16 : 10);
  return -1;
}

/// A tcl word in braces (the paths and texts here hold no braces or backslashes).
std::string br(const std::string& s) { return "{" + s + "}"; }

}  // namespace

std::string write_ip_package(const IpInputs& in, std::vector<std::string>& files) {
  const fs::path src(in.source_dir), rtl = src / "rtl", out = fs::path(in.out_dir) / "ip";
  std::vector<std::string> sources = {in.params_pkg};
  for (const char* list : {"csgm_top.f", "csgm_axi_top.f"}) {
    std::vector<fs::path> listed;
    const std::string e = read_source_list(rtl, list, listed);
    if (!e.empty()) return e;
    for (const fs::path& p : listed) sources.push_back(p.string());
  }
  std::string pkg, regs_pkg, top;
  if (!read_file(in.params_pkg, pkg)) return "cannot read " + in.params_pkg;
  const fs::path regs = rtl / "regs" / "generated" / "csgm_regs_pkg.sv";
  if (!read_file(regs, regs_pkg)) return "cannot read " + regs.string();
  if (!read_file(rtl / "csgm_axi_top.sv", top)) return "cannot read " + (rtl / "csgm_axi_top.sv").string();

  // the HDL parameters of csgm_axi_top, with this configuration's values from its packages
  struct Param {
    const char* name;
    long long value;
    const char* what;
  };
  const long long addr_w = localparam(regs_pkg, "CSGM_REGS_MIN_ADDR_WIDTH");
  const long long map_size = localparam(regs_pkg, "CSGM_REGS_SIZE");
  std::vector<Param> params = {
      {"MaxWidth", localparam(pkg, "MaxWidth"), "largest frame width (pixels)"},
      {"MaxHeight", localparam(pkg, "MaxHeight"), "largest frame height (lines)"},
      {"MaxDisp", localparam(pkg, "MaxDisp"), "largest number of disparities"},
      {"DispStep", localparam(pkg, "DispStep"), "num_disp granularity"},
      {"XW", localparam(pkg, "XW"), "width of a column index"},
      {"YW", localparam(pkg, "YW"), "width of a line index"},
      {"DispCountW", localparam(pkg, "DispCountW"), "width of num_disp"},
      {"PathCostW", localparam(pkg, "PathCostW"), "width of a path cost (P1, P2)"},
      {"AddrW", addr_w, "AXI4-Lite address bits"},
  };
  for (const Param& p : params) {
    if (p.value < 0) return std::string("parameter ") + p.name + " not found in the configuration's packages";
    if (!std::regex_search(top, std::regex(std::string("parameter\\s+int\\s+") + p.name + "\\b")))
      return std::string("rtl/csgm_axi_top.sv has no parameter ") + p.name + " (ip_writer.cpp lists it)";
  }
  if (map_size <= 0 || map_size > (1LL << addr_w)) return "csgm_regs_pkg.sv: register map size not found or above 2^AddrW";

  // the interfaces: name, bus (xilinx.com vlnv without _rtl / version), mode, logical -> physical
  struct Bus {
    const char* name;
    const char* vlnv;
    const char* mode;
    std::vector<std::pair<const char*, const char*>> ports;
    std::vector<std::pair<const char*, std::string>> bus_params;
  };
  const std::vector<Bus> buses = {
      {"s_axil", "xilinx.com:interface:aximm", "slave",
       {{"AWVALID", "s_axil_awvalid"}, {"AWREADY", "s_axil_awready"}, {"AWADDR", "s_axil_awaddr"},
        {"AWPROT", "s_axil_awprot"}, {"WVALID", "s_axil_wvalid"}, {"WREADY", "s_axil_wready"},
        {"WDATA", "s_axil_wdata"}, {"WSTRB", "s_axil_wstrb"}, {"BVALID", "s_axil_bvalid"},
        {"BREADY", "s_axil_bready"}, {"BRESP", "s_axil_bresp"}, {"ARVALID", "s_axil_arvalid"},
        {"ARREADY", "s_axil_arready"}, {"ARADDR", "s_axil_araddr"}, {"ARPROT", "s_axil_arprot"},
        {"RVALID", "s_axil_rvalid"}, {"RREADY", "s_axil_rready"}, {"RDATA", "s_axil_rdata"},
        {"RRESP", "s_axil_rresp"}},
       {{"PROTOCOL", "AXI4LITE"}, {"DATA_WIDTH", "32"}}},
      {"s_axis", "xilinx.com:interface:axis", "slave",
       {{"TVALID", "s_axis_tvalid"}, {"TREADY", "s_axis_tready"}, {"TDATA", "s_axis_tdata"},
        {"TUSER", "s_axis_tuser"}, {"TLAST", "s_axis_tlast"}},
       {{"TDATA_NUM_BYTES", "2"}, {"TUSER_WIDTH", "1"}, {"HAS_TLAST", "1"}, {"HAS_TREADY", "1"}}},
      {"m_axis", "xilinx.com:interface:axis", "master",
       {{"TVALID", "m_axis_tvalid"}, {"TREADY", "m_axis_tready"}, {"TDATA", "m_axis_tdata"},
        {"TUSER", "m_axis_tuser"}, {"TLAST", "m_axis_tlast"}},
       {{"TDATA_NUM_BYTES", "2"}, {"TUSER_WIDTH", "25"}, {"HAS_TLAST", "1"}, {"HAS_TREADY", "1"}}},
      {"clk_i", "xilinx.com:signal:clock", "slave", {{"CLK", "clk_i"}},
       {{"ASSOCIATED_BUSIF", "s_axil:s_axis:m_axis"}, {"ASSOCIATED_RESET", "rst_ni"}}},
      {"rst_ni", "xilinx.com:signal:reset", "slave", {{"RST", "rst_ni"}}, {{"POLARITY", "ACTIVE_LOW"}}},
      {"irq_o", "xilinx.com:signal:interrupt", "master", {{"INTERRUPT", "irq_o"}}, {{"SENSITIVITY", "LEVEL_HIGH"}}},
  };
  for (const Bus& b : buses)
    for (const auto& pm : b.ports)
      if (!std::regex_search(top, std::regex(std::string("\\b(input|output)\\s+(logic\\b|[A-Za-z_]\\w*::\\w+)[^\\n;]*\\b") + pm.second + "\\b")))
        return std::string("rtl/csgm_axi_top.sv has no port ") + pm.second + " (ip_writer.cpp maps it)";

  const std::string ip_name = "csgm_axi_top_" + in.config;
  std::ostringstream t;
  t << "# generated by csgm synth for configuration " << in.config << "; do not edit (run csgm synth again)\n"
    << "# Vivado IP packaging of csgm_axi_top (docs/integration.md, \"Packaging\"):\n"
    << "#   vivado -mode batch -source ip/package_ip.tcl [-tclargs IP_DIR]\n"
    << "# writes the IP (component.xml, the sources, the GUI file) into IP_DIR, by default\n"
    << "# ip/" << ip_name << "/ beside this file.  Use it from a project:\n"
    << "#   set_property ip_repo_paths IP_DIR [current_project]; update_ip_catalog\n"
    << "#   create_bd_cell -type ip -vlnv census-sgm:ip:" << ip_name << ":1.0 csgm_0\n"
    << "# The parameters are this configuration's (scripts/params/csgm_params.toml) and fixed: the\n"
    << "# sources read csgm_params_pkg.sv; another configuration is another `csgm synth -c NAME`.\n"
    << "set csgm_ip_dir [file dirname [file normalize [info script]]]\n"
    << "source [file join $csgm_ip_dir .. settings.tcl]\n"
    << "set csgm_ip_name " << ip_name << "\n"
    << "set csgm_ip_root [file join $csgm_ip_dir $csgm_ip_name]\n"
    << "if {[info exists argv] && [llength $argv] > 0} { set csgm_ip_root [file normalize [lindex $argv 0]] }\n"
    << "set csgm_ip_sources [list";
  for (const auto& s : sources) t << " \\\n    " << br(s);
  t << "]\n\n"
    << "# a project holding the sources, packaged as it is\n"
    << "create_project -force csgm_ip_pack [file join $csgm_ip_dir project] -part $csgm_part\n"
    << "add_files -norecurse $csgm_ip_sources\n"
    << "set_property file_type SystemVerilog [get_files $csgm_ip_sources]\n"
    << "set_property top csgm_axi_top [current_fileset]\n"
    << "update_compile_order -fileset sources_1\n"
    << "ipx::package_project -root_dir $csgm_ip_root -vendor census-sgm -library ip -taxonomy /Video_&_Image_Processing "
       "-import_files -set_current true -force\n"
    << "set core [ipx::current_core]\n"
    << "set_property name $csgm_ip_name $core\n"
    << "set_property version 1.0 $core\n"
    << "set_property display_name " << br("census-sgm stereo core (" + in.config + ")") << " $core\n"
    << "set_property description "
    << br("Census transform, stripe SGM, WTA, LR check, fill, median; AXI4-Lite registers, AXI4-Stream video. Configuration " +
          in.config + ": " + in.description)
    << " $core\n"
    << "set_property supported_families {zynq Production zynquplus Production artix7 Production kintex7 Production "
       "virtex7 Production kintexuplus Production virtexuplus Production} $core\n\n"
    << "# the bus interfaces: inferred from the port names, then named, completed and checked\n"
    << "ipx::infer_bus_interfaces xilinx.com:interface:aximm_rtl:1.0 $core\n"
    << "ipx::infer_bus_interfaces xilinx.com:interface:axis_rtl:1.0 $core\n"
    << "ipx::infer_bus_interfaces xilinx.com:signal:clock_rtl:1.0 $core\n"
    << "ipx::infer_bus_interfaces xilinx.com:signal:reset_rtl:1.0 $core\n"
    << "ipx::infer_bus_interfaces xilinx.com:signal:interrupt_rtl:1.0 $core\n"
    << "foreach bi [ipx::get_bus_interfaces -of_objects $core] {\n"
    << "  set pm [lindex [ipx::get_port_maps -of_objects $bi] 0]\n"
    << "  if {$pm eq {}} { continue }\n"
    << "  set phys [get_property physical_name $pm]\n"
    << "  foreach {pattern want} {s_axil_* s_axil s_axis_* s_axis m_axis_* m_axis clk_i clk_i rst_ni rst_ni irq_o irq_o} {\n"
    << "    if {[string match $pattern $phys] && [get_property name $bi] ne $want} { set_property name $want $bi }\n"
    << "  }\n"
    << "}\n"
    << "proc csgm_bus_if {core name vlnv mode ports params} {\n"
    << "  set bi [ipx::get_bus_interfaces $name -of_objects $core]\n"
    << "  if {$bi eq {}} {\n"
    << "    set bi [ipx::add_bus_interface $name $core]\n"
    << "    set_property abstraction_type_vlnv ${vlnv}_rtl:1.0 $bi\n"
    << "    set_property bus_type_vlnv ${vlnv}:1.0 $bi\n"
    << "  }\n"
    << "  set_property interface_mode $mode $bi\n"
    << "  foreach {logical physical} $ports {\n"
    << "    set pm [ipx::get_port_maps $logical -of_objects $bi]\n"
    << "    if {$pm eq {}} { set pm [ipx::add_port_map $logical $bi] }\n"
    << "    set_property physical_name $physical $pm\n"
    << "  }\n"
    << "  foreach {pname value} $params {\n"
    << "    set p [ipx::get_bus_parameters $pname -of_objects $bi]\n"
    << "    if {$p eq {}} { set p [ipx::add_bus_parameter $pname $bi] }\n"
    << "    set_property value $value $p\n"
    << "  }\n"
    << "  return $bi\n"
    << "}\n";
  for (const Bus& b : buses) {
    t << "csgm_bus_if $core " << b.name << " " << b.vlnv << " " << b.mode << " {";
    for (size_t i = 0; i < b.ports.size(); ++i) t << (i ? " " : "") << b.ports[i].first << " " << b.ports[i].second;
    t << "} {";
    for (size_t i = 0; i < b.bus_params.size(); ++i)
      t << (i ? " " : "") << b.bus_params[i].first << " " << br(b.bus_params[i].second);
    t << "}\n";
  }
  t << "\n# the register map behind s_axil (docs/integration_regs.md)\n"
    << "set mm [ipx::get_memory_maps s_axil -of_objects $core]\n"
    << "if {$mm eq {}} { set mm [ipx::add_memory_map s_axil $core] }\n"
    << "set_property slave_memory_map_ref s_axil [ipx::get_bus_interfaces s_axil -of_objects $core]\n"
    << "set ab [ipx::get_address_blocks regs -of_objects $mm]\n"
    << "if {$ab eq {}} { set ab [ipx::add_address_block regs $mm] }\n"
    << "set_property range " << (1LL << addr_w) << " $ab\n"
    << "set_property width 32 $ab\n"
    << "set_property usage register $ab\n\n"
    << "# the HDL parameters, shown with this configuration's values and not editable\n"
    << "proc csgm_param {core name value text} {\n"
    << "  set p [ipx::get_user_parameters $name -of_objects $core]\n"
    << "  if {$p eq {}} { set p [ipx::add_user_parameter $name $core] }\n"
    << "  set_property value_resolve_type user $p\n"
    << "  set_property value $value $p\n"
    << "  set_property description $text $p\n"
    << "  set_property enablement_value false $p\n"
    << "  set hp [ipx::get_hdl_parameters $name -of_objects $core]\n"
    << "  if {$hp eq {}} { set hp [ipx::add_hdl_parameter $name $core] }\n"
    << "  set_property value $value $hp\n"
    << "}\n";
  for (const Param& p : params) t << "csgm_param $core " << p.name << " " << p.value << " " << br(p.what) << "\n";
  t << "\nipx::create_xgui_files $core\n"
    << "ipx::update_checksums $core\n"
    << "ipx::check_integrity $core\n"
    << "ipx::save_core $core\n"
    << "close_project\n"
    << "puts \"package_ip: census-sgm:ip:$csgm_ip_name:1.0 in $csgm_ip_root\"\n";

  std::ostringstream fl;
  fl << "// generated by csgm synth for configuration " << in.config
     << ": the sources of csgm_axi_top (the configuration package, rtl/csgm_top.f, rtl/csgm_axi_top.f)\n";
  for (const auto& s : sources) fl << s << "\n";

  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return "cannot create " + out.string() + ": " + ec.message();
  for (const auto& [name, text] : {std::pair<const char*, std::string>{"package_ip.tcl", t.str()},
                                   std::pair<const char*, std::string>{"csgm_axi_top.f", fl.str()}}) {
    const fs::path p = out / name;
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    if (!f || !(f << text) || !f.flush()) return "cannot write " + p.string();
    files.push_back(p.string());
  }
  return "";
}

}  // namespace csgm::synth

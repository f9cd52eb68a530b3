#!/usr/bin/tclsh
# Runs ip/package_ip.tcl (written by `csgm synth`) in tclsh with the Vivado commands it calls
# stubbed by a small model of the IP packager's objects (bus interfaces, port maps, bus parameters,
# memory maps, address blocks, user / HDL parameters), then checks what it built against the RTL:
#   - the project: the part of the configuration, the sources (existing files, the configuration
#     package first, csgm_axi_top.sv and the register block among them), the top csgm_axi_top;
#   - ipx::package_project, ipx::infer_bus_interfaces for AXI-MM, AXI-Stream, clock, reset, interrupt;
#   - exactly the interfaces s_axil (aximm slave, AXI4LITE, its 19 signals), s_axis (axis slave),
#     m_axis (axis master), clk_i (associated with the three and rst_ni), rst_ni (active low),
#     irq_o (level high), each port of csgm_axi_top.sv mapped exactly once;
#   - the register address block of s_axil (covers CSGM_REGS_SIZE, 32 bits);
#   - every `parameter int` of csgm_axi_top a user parameter with the configuration's value
#     (csgm_params_pkg.sv / csgm_regs_pkg.sv), not editable; then check_integrity, save_core.
# Twice: with an inference that finds nothing (the script must create everything) and with one
# that finds the interfaces under other names with some signals (the script must rename and
# complete them, and never add a second interface on the same ports).
# Usage: tclsh check_package_ip.tcl DIR SOURCE_DIR PART.  Exit 0 when every check passed.
if {[llength $argv] != 3} {
  puts stderr "usage: check_package_ip.tcl DIR SOURCE_DIR PART"
  exit 2
}
lassign $argv dir src part
set script [file join $dir ip package_ip.tcl]
set failures 0
set checks 0
proc check {cond what} {
  incr ::checks
  if {![uplevel 1 [list expr $cond]]} {
    incr ::failures
    puts "FAIL: $what"
  }
}
proc slurp {f} {
  set fh [open $f r]
  set t [read $fh]
  close $fh
  return $t
}
if {![file exists $script]} {
  puts "FAIL: $script missing"
  exit 1
}

# ---- what the RTL and the packages say --------------------------------------------------------
set top_sv [slurp [file join $src rtl csgm_axi_top.sv]]
set ports {}
foreach line [split $top_sv \n] {
  if {[regexp {^\s*(input|output)\s+(?:logic\y|[A-Za-z_][A-Za-z0-9_]*::[A-Za-z_][A-Za-z0-9_]*)[^/]*?([A-Za-z_][A-Za-z0-9_]*)\s*,?\s*(//.*)?$} $line -> dir_ name]} {
    lappend ports $name
  }
}
set hdl_params {}
foreach {all name} [regexp -all -inline {parameter\s+int\s+([A-Za-z_][A-Za-z0-9_]*)\s*=} $top_sv] {
  lappend hdl_params $name
}
check {[llength $ports] == 32} "csgm_axi_top.sv: [llength $ports] ports read, expected 32: $ports"
check {[llength $hdl_params] >= 9} "csgm_axi_top.sv: parameters read: $hdl_params"
set pkg [slurp [file join $dir csgm_params_pkg.sv]]
set regs_pkg [slurp [file join $src rtl regs generated csgm_regs_pkg.sv]]
proc pkg_value {text name} {
  if {[regexp "localparam\\s+(?:int\\s+)?$name\\s*=\\s*('h)?(\[0-9A-Fa-f\]+)\\s*;" $text -> hex v]} {
    return [expr {$hex ne {} ? "0x$v" + 0 : $v}]
  }
  return {}
}
set map_size [pkg_value $regs_pkg CSGM_REGS_SIZE]
check {$map_size ne {} && $map_size > 0} "csgm_regs_pkg.sv: CSGM_REGS_SIZE not read"

# ---- the stub packager ------------------------------------------------------------------------
namespace eval ipx {}
proc reset_model {mode} {
  global obj_kind obj_parent prop calls next_id infer_mode
  array unset obj_kind
  array unset obj_parent
  array unset prop
  set calls {}
  set next_id 0
  set infer_mode $mode
}
proc new_obj {kind parent name} {
  global obj_kind obj_parent prop next_id
  set o "obj[incr next_id]"
  set obj_kind($o) $kind
  set obj_parent($o) $parent
  set prop($o,name) $name
  return $o
}
proc objs {kind parent {pattern *}} {
  global obj_kind obj_parent prop
  set out {}
  foreach o [lsort -dictionary [array names obj_kind]] {
    if {$obj_kind($o) eq $kind && $obj_parent($o) eq $parent && [string match $pattern $prop($o,name)]} { lappend out $o }
  }
  return $out
}
proc record {args} { lappend ::calls $args }
# getter / adder pairs of the ipx:: objects: get_X ?pattern? -of_objects PARENT, add_X NAME PARENT
foreach {getter adder kind} {get_bus_interfaces add_bus_interface bi get_port_maps add_port_map pm
                             get_bus_parameters add_bus_parameter bp get_memory_maps add_memory_map mm
                             get_address_blocks add_address_block ab get_user_parameters add_user_parameter up
                             get_hdl_parameters add_hdl_parameter hp} {
  proc ipx::$getter {args} [string map [list @K@ $kind] {
    set i [lsearch $args -of_objects]
    if {$i < 0} { error "ipx getter without -of_objects: $args" }
    set parent [lindex $args [expr {$i + 1}]]
    set rest [lreplace $args $i [expr {$i + 1}]]
    set pattern [expr {[llength $rest] ? [lindex $rest 0] : "*"}]
    return [objs @K@ $parent $pattern]
  }]
  proc ipx::$adder {name parent} [string map [list @K@ $kind @A@ $adder] {
    if {[llength [objs @K@ $parent $name]]} { error "ERROR: \[IP_Flow 19-...\] @A@: '$name' exists already" }
    record ipx::@A@ $name $parent
    return [new_obj @K@ $parent $name]
  }]
}
proc set_property {args} {
  # set_property [-dict] NAME VALUE OBJECTS
  lassign $args name value objects
  record set_property $name $value $objects
  foreach o $objects {
    if {[info exists ::obj_kind($o)] || $o eq "core"} {
      if {$name eq "name" && [info exists ::obj_kind($o)]} {
        if {[llength [objs $::obj_kind($o) $::obj_parent($o) $value]]} { error "ERROR: rename to existing name $value" }
      }
      set ::prop($o,$name) $value
    }
  }
}
proc get_property {name o} {
  if {![info exists ::prop($o,$name)]} { return {} }
  return $::prop($o,$name)
}
proc ipx::current_core {} { return core }
proc ipx::package_project {args} {
  record ipx::package_project {*}$args
  # Vivado turns the top's HDL parameters into user and HDL parameters (defaults of the HDL)
  if {$::infer_mode eq "vivado"} {
    foreach p $::hdl_params {
      new_obj up core $p
      set o [new_obj hp core $p]
      set ::prop($o,value) 1
    }
  }
}
proc ipx::infer_bus_interfaces {vlnv core} {
  record ipx::infer_bus_interfaces $vlnv $core
  if {$::infer_mode ne "vivado"} { return }
  # another naming, a partial port map: what package_ip.tcl must rename and complete
  set found [dict create \
    xilinx.com:interface:aximm_rtl:1.0 {S_AXIL {AWVALID s_axil_awvalid RDATA s_axil_rdata} slave xilinx.com:interface:aximm} \
    xilinx.com:interface:axis_rtl:1.0 {S_AXIS {TVALID s_axis_tvalid} slave xilinx.com:interface:axis M_AXIS {TDATA m_axis_tdata TVALID m_axis_tvalid} master xilinx.com:interface:axis} \
    xilinx.com:signal:clock_rtl:1.0 {CLK_I {CLK clk_i} slave xilinx.com:signal:clock} \
    xilinx.com:signal:reset_rtl:1.0 {RST_NI {RST rst_ni} slave xilinx.com:signal:reset} \
    xilinx.com:signal:interrupt_rtl:1.0 {} ]
  foreach {name maps mode bus} [dict get $found $vlnv] {
    set bi [new_obj bi core $name]
    set ::prop($bi,interface_mode) $mode
    set ::prop($bi,bus_type_vlnv) $bus:1.0
    set ::prop($bi,abstraction_type_vlnv) ${bus}_rtl:1.0
    foreach {l p} $maps {
      set pm [new_obj pm $bi $l]
      set ::prop($pm,physical_name) $p
    }
  }
}
foreach c {create_project add_files update_compile_order ipx::create_xgui_files ipx::update_checksums
           ipx::check_integrity ipx::save_core close_project} {
  proc $c {args} "record $c {*}\$args"
}
proc get_files {args} { return [lindex $args end] }
proc current_fileset {} { return sources_1 }
proc called {cmd} {
  set out {}
  foreach c $::calls { if {[lindex $c 0] eq $cmd} { lappend out $c } }
  return $out
}

# ---- run it, check it ------------------------------------------------------------------------
proc run_script {mode tclargs} {
  reset_model $mode
  set ::argv $tclargs
  set ::argc [llength $tclargs]
  if {[catch {uplevel #0 [list source $::script]} msg]} {
    check 0 "$mode: package_ip.tcl stopped: $msg"
    return 0
  }
  return 1
}

foreach mode {none vivado} {
  set root [file join $dir ip elsewhere_$mode]
  if {![run_script $mode [list $root]]} { continue }
  # project and sources
  set cp [called create_project]
  check {[llength $cp] == 1 && [lindex [lindex $cp 0] [expr {[lsearch [lindex $cp 0] -part] + 1}]] eq $part} "$mode: create_project -part $part: $cp"
  set af [called add_files]
  set files [lindex [lindex $af 0] end]
  check {[llength $af] == 1 && [llength $files] >= 20} "$mode: add_files once with the sources: $af"
  check {[file tail [lindex $files 0]] eq "csgm_params_pkg.sv"} "$mode: the configuration package is not first: [lindex $files 0]"
  foreach f $files { check {[file exists $f]} "$mode: source $f does not exist" }
  foreach need {csgm_axi_top.sv csgm_regs.sv csgm_regs_pkg.sv csgm_top.sv csgm_pkg.sv} {
    check {[lsearch -glob $files */$need] >= 0} "$mode: $need not among the sources"
  }
  check {[lsearch -exact $::calls {set_property top csgm_axi_top sources_1}] >= 0} "$mode: top is not csgm_axi_top"
  set pp [lindex [called ipx::package_project] 0]
  check {[llength $pp] > 0} "$mode: no ipx::package_project"
  foreach {opt want} [list -root_dir $root -vendor census-sgm -library ip] {
    set i [lsearch $pp $opt]
    check {$i >= 0 && [lindex $pp [expr {$i + 1}]] eq $want} "$mode: ipx::package_project $opt is not $want: $pp"
  }
  check {[lsearch $pp -import_files] >= 0} "$mode: ipx::package_project without -import_files"
  foreach v {xilinx.com:interface:aximm_rtl:1.0 xilinx.com:interface:axis_rtl:1.0 xilinx.com:signal:clock_rtl:1.0
             xilinx.com:signal:reset_rtl:1.0 xilinx.com:signal:interrupt_rtl:1.0} {
    check {[lsearch -exact $::calls [list ipx::infer_bus_interfaces $v core]] >= 0} "$mode: no ipx::infer_bus_interfaces $v"
  }
  # interfaces
  set names {}
  set mapped {}
  foreach bi [objs bi core] {
    lappend names [get_property name $bi]
    foreach pm [objs pm $bi] { lappend mapped [get_property physical_name $pm] }
  }
  check {[lsort $names] eq [lsort {s_axil s_axis m_axis clk_i rst_ni irq_o}]} "$mode: bus interfaces are $names"
  check {[lsort $mapped] eq [lsort $ports]} "$mode: ports mapped [lsort $mapped], ports of csgm_axi_top [lsort $ports]"
  foreach p $mapped { check {[lsearch -exact $ports $p] >= 0} "$mode: $p is mapped but is no port of csgm_axi_top" }
  set want {
    s_axil xilinx.com:interface:aximm:1.0 slave {AWVALID AWREADY AWADDR AWPROT WVALID WREADY WDATA WSTRB BVALID BREADY BRESP ARVALID ARREADY ARADDR ARPROT RVALID RREADY RDATA RRESP} {PROTOCOL AXI4LITE}
    s_axis xilinx.com:interface:axis:1.0 slave {TVALID TREADY TDATA TUSER TLAST} {}
    m_axis xilinx.com:interface:axis:1.0 master {TVALID TREADY TDATA TUSER TLAST} {}
    clk_i xilinx.com:signal:clock:1.0 slave {CLK} {ASSOCIATED_RESET rst_ni}
    rst_ni xilinx.com:signal:reset:1.0 slave {RST} {POLARITY ACTIVE_LOW}
    irq_o xilinx.com:signal:interrupt:1.0 master {INTERRUPT} {SENSITIVITY LEVEL_HIGH}
  }
  foreach {name bus bmode logical bparams} $want {
    set bi [objs bi core $name]
    if {[llength $bi] != 1} { continue }
    check {[get_property bus_type_vlnv $bi] eq $bus} "$mode: $name bus type [get_property bus_type_vlnv $bi], expected $bus"
    check {[get_property abstraction_type_vlnv $bi] eq [string map {:1.0 _rtl:1.0} $bus]} "$mode: $name abstraction [get_property abstraction_type_vlnv $bi]"
    check {[get_property interface_mode $bi] eq $bmode} "$mode: $name mode [get_property interface_mode $bi], expected $bmode"
    set ls {}
    foreach pm [objs pm $bi] {
      lappend ls [get_property name $pm]
      set phys [get_property physical_name $pm]
      # the logical signal and the port agree: s_axil_awvalid is AWVALID, clk_i is CLK
      if {[string match s_axil_* $phys] || [string match *_axis_* $phys]} {
        check {[string toupper [lindex [split $phys _] end]] eq [get_property name $pm]} "$mode: $name maps [get_property name $pm] to $phys"
      }
    }
    check {[lsort $ls] eq [lsort $logical]} "$mode: $name signals [lsort $ls], expected [lsort $logical]"
    foreach {bp value} $bparams {
      set o [objs bp $bi $bp]
      check {[llength $o] == 1 && [get_property value $o] eq $value} "$mode: $name bus parameter $bp is not $value"
    }
  }
  set clk [objs bi core clk_i]
  set assoc [split [get_property value [objs bp $clk ASSOCIATED_BUSIF]] :]
  check {[lsort $assoc] eq [lsort {s_axil s_axis m_axis}]} "$mode: clk_i ASSOCIATED_BUSIF is $assoc"
  # the register map
  set mm [objs mm core s_axil]
  check {[llength $mm] == 1} "$mode: no memory map s_axil"
  check {[get_property slave_memory_map_ref [objs bi core s_axil]] eq "s_axil"} "$mode: s_axil has no slave_memory_map_ref"
  set ab [objs ab $mm]
  check {[llength $ab] == 1 && [get_property range $ab] >= $map_size && [get_property width $ab] == 32} "$mode: address block: [llength $ab], range [get_property range $ab] < $map_size?"
  # parameters
  foreach p $hdl_params {
    set want_v [expr {$p eq "AddrW" ? [pkg_value $regs_pkg CSGM_REGS_MIN_ADDR_WIDTH] : [pkg_value $pkg $p]}]
    set up [objs up core $p]
    set hp [objs hp core $p]
    check {$want_v ne {}} "$mode: $p has no value in the packages"
    check {[llength $up] == 1 && [get_property value $up] eq $want_v} "$mode: user parameter $p is [expr {[llength $up] ? [get_property value $up] : {missing}}], expected $want_v"
    check {[llength $up] == 1 && [get_property enablement_value $up] eq "false"} "$mode: user parameter $p is editable"
    check {[llength $hp] == 1 && [get_property value $hp] eq $want_v} "$mode: HDL parameter $p is not $want_v"
  }
  # the end: integrity checked, then saved, then the project closed
  set order {}
  foreach c $::calls {
    if {[lindex $c 0] in {ipx::create_xgui_files ipx::check_integrity ipx::save_core close_project}} { lappend order [lindex $c 0] }
  }
  check {$order eq {ipx::create_xgui_files ipx::check_integrity ipx::save_core close_project}} "$mode: closing calls $order"
}
# without -tclargs: the IP lands beside the script
if {[run_script none {}]} {
  set pp [lindex [called ipx::package_project] 0]
  set i [lsearch $pp -root_dir]
  check {[file dirname [lindex $pp [expr {$i + 1}]]] eq [file normalize [file join $dir ip]]} "default root_dir [lindex $pp [expr {$i + 1}]]"
}

if {$failures} {
  puts "check_package_ip: $failures of $checks checks failed"
  exit 1
}
puts "check_package_ip: $checks checks passed ($dir)"

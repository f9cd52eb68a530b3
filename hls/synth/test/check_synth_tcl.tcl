#!/usr/bin/tclsh
# Checks the tcl files `csgm synth` wrote (CTest SynthInputs.<config>.Tcl, label hls):
#   1. every .tcl / .xdc file is complete tcl (info complete) and no @PLACEHOLDER@ is left in any file;
#   2. settings.tcl, hls/run_hls.tcl (default steps, -tclargs steps, a bad step),
#      rtl/vivado_synth.tcl (default part, -tclargs xc7), hls/directives.tcl and rtl/csgm_top_ooc.xdc
#      run in a fresh interpreter each, with the vendor commands stubbed: every call is recorded and
#      the calls are checked (part, clock, top, files that exist, steps);
#   3. every file of rtl/csgm_top.f exists, the configuration package first.
# Usage: tclsh check_synth_tcl.tcl DIR CONFIG CAMEL PART_XCUP PART_XC7 CLOCK_NS RTL_TOP
# Exit status 0 when every check passed; the failed checks are printed.
if {[llength $argv] != 7} {
  puts stderr "usage: check_synth_tcl.tcl DIR CONFIG CAMEL PART_XCUP PART_XC7 CLOCK_NS RTL_TOP"
  exit 2
}
lassign $argv dir config camel part_xcup part_xc7 clock_ns rtl_top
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
proc files_below {d} {
  set out {}
  foreach f [glob -nocomplain -directory $d *] {
    if {[file isdirectory $f]} { lappend out {*}[files_below $f] } else { lappend out $f }
  }
  return $out
}

# ---- 1. syntax and placeholders -----------------------------------------------------------
set all [files_below $dir]
set tclfiles {}
foreach f $all {
  if {[string match *.dcp $f] || [string match */include/* $f]} { continue }
  set t [slurp $f]
  check {![regexp {@[A-Z][A-Z0-9_]*@} $t]} "[file tail $f]: placeholder left: [regexp -inline {@[A-Z][A-Z0-9_]*@} $t]"
  if {[string match *.tcl $f] || [string match *.xdc $f]} {
    lappend tclfiles $f
    check {[info complete $t]} "[file tail $f]: not complete tcl"
  }
}
foreach need {settings.tcl csgm_params.tcl hls/run_hls.tcl hls/directives.tcl rtl/vivado_synth.tcl rtl/csgm_top_ooc.xdc} {
  check {[file exists [file join $dir $need]]} "$need missing"
}
check {[llength $tclfiles] >= 6} "fewer than 6 tcl/xdc files: $tclfiles"

# ---- 2. run the flows with stubbed vendor commands ------------------------------------------
set vendor {open_project set_top add_files open_solution set_part create_clock csim_design csynth_design
            cosim_design export_design set_clock_uncertainty config_compile config_dataflow config_rtl
            config_export read_verilog read_xdc synth_design report_utilization report_timing_summary
            write_checkpoint get_ports}
# run SCRIPT with ARGV in a fresh interpreter; returns {error_or_empty calls interp}
proc run_flow {script args_} {
  set i [interp create]
  $i eval {
    set ::calls {}
    proc unknown {args} { lappend ::calls $args; return "" }
    proc get_ports {p} { lappend ::calls [list get_ports $p]; return "port:$p" }
    proc exit {args} { lappend ::calls [list exit {*}$args] }
  }
  $i eval [list set argv $args_]
  $i eval [list set argc [llength $args_]]
  set err ""
  if {[catch {$i eval [list source $script]} e]} { set err $e }
  return [list $err [$i eval {set ::calls}] $i]
}
proc calls_named {calls name} {
  set out {}
  foreach c $calls { if {[lindex $c 0] eq $name} { lappend out $c } }
  return $out
}
proc opt {call name} {
  set k [lsearch -exact $call $name]
  return [expr {$k < 0 ? "" : [lindex $call [expr {$k + 1}]]}]
}
proc only_vendor {calls what} {
  foreach c $calls {
    check {[lsearch -exact $::vendor [lindex $c 0]] >= 0 || [lindex $c 0] eq "exit"} "$what: unexpected command '[lindex $c 0]'"
  }
}

# settings.tcl
lassign [run_flow [file join $dir settings.tcl] {}] err calls i
check {$err eq ""} "settings.tcl: $err"
check {[$i eval {set csgm_part}] eq $part_xcup} "settings.tcl: csgm_part [$i eval {set csgm_part}] != $part_xcup"
check {[$i eval {set csgm_part_xc7}] eq $part_xc7} "settings.tcl: csgm_part_xc7 != $part_xc7"
check {[$i eval {set csgm_clock_ns}] == $clock_ns} "settings.tcl: clock [$i eval {set csgm_clock_ns}] != $clock_ns"
check {[$i eval {set csgm_config}] eq $config} "settings.tcl: csgm_config != $config"
check {[$i eval {set csgm_hls_config}] eq $camel} "settings.tcl: csgm_hls_config != $camel"
check {[$i eval {set csgm_rtl_top}] eq $rtl_top} "settings.tcl: csgm_rtl_top != $rtl_top"
check {[string first "-DCSGM_HLS_CONFIG=$camel" [$i eval {set csgm_hls_cflags}]] >= 0} "settings.tcl: cflags miss -DCSGM_HLS_CONFIG=$camel"
set srcdir [$i eval {set csgm_source_dir}]
check {[file exists [file join $srcdir hls top csgm_top.cpp]]} "settings.tcl: csgm_source_dir $srcdir has no hls/top/csgm_top.cpp"
foreach inc [regexp -all -inline {\-I(\S+)} [$i eval {set csgm_hls_cflags}]] {
  if {[string match -I* $inc]} { check {[file isdirectory [string range $inc 2 end]]} "settings.tcl: include folder $inc missing" }
}
interp delete $i

# run_hls.tcl, default steps
lassign [run_flow [file join $dir hls run_hls.tcl] {}] err calls i
check {$err eq ""} "run_hls.tcl: $err"
only_vendor $calls run_hls.tcl
check {[llength [calls_named $calls open_project]] == 1} "run_hls.tcl: open_project"
check {[lindex [lindex [calls_named $calls set_top] 0] 1] eq "csgm_top"} "run_hls.tcl: set_top csgm_top"
set adds [calls_named $calls add_files]
check {[llength $adds] == 2} "run_hls.tcl: two add_files (top, testbench): $adds"
foreach a $adds {
  set files [expr {[lindex $a 1] eq "-tb" ? [lindex $a 2] : [lindex $a 1]}]
  foreach f $files {
    check {[file exists $f]} "run_hls.tcl: add_files $f does not exist"
  }
  check {[string first "-DCSGM_HLS_CONFIG=$camel" [opt $a -cflags]] >= 0} "run_hls.tcl: add_files $files without -DCSGM_HLS_CONFIG=$camel"
  if {[lindex $a 1] eq "-tb"} {
    check {[lsearch -glob $files *hls/tb/csgm_top_tb.cpp] >= 0 && [lsearch -glob $files *model/ref/reference.cpp] >= 0} "run_hls.tcl: the testbench files miss csgm_top_tb.cpp or the reference: $files"
  } else {
    check {[string first "-std=c++14" [opt $a -cflags]] >= 0} "run_hls.tcl: the top is not compiled as C++14"
  }
}
check {[lindex [lindex [calls_named $calls set_part] 0] 1] eq $part_xcup} "run_hls.tcl: set_part $part_xcup"
check {[opt [lindex [calls_named $calls create_clock] 0] -period] == $clock_ns} "run_hls.tcl: create_clock -period $clock_ns"
check {[llength [calls_named $calls csim_design]] == 1 && [llength [calls_named $calls csynth_design]] == 1} "run_hls.tcl: default steps csim csynth"
check {[llength [calls_named $calls cosim_design]] == 0 && [llength [calls_named $calls export_design]] == 0} "run_hls.tcl: no cosim/export by default"
check {[llength [calls_named $calls config_dataflow]] == 1} "run_hls.tcl: directives.tcl not sourced"
check {[lsearch -exact [lindex [calls_named $calls set_clock_uncertainty] 0] 12.5%] >= 0} "directives: set_clock_uncertainty"
interp delete $i
# run_hls.tcl -tclargs cosim export
lassign [run_flow [file join $dir hls run_hls.tcl] {cosim export}] err calls i
check {$err eq ""} "run_hls.tcl cosim export: $err"
check {[llength [calls_named $calls csim_design]] == 0 && [llength [calls_named $calls csynth_design]] == 0} "run_hls.tcl -tclargs cosim export: csim/csynth ran"
check {[llength [calls_named $calls cosim_design]] == 1 && [llength [calls_named $calls export_design]] == 1} "run_hls.tcl -tclargs cosim export: cosim/export missing"
interp delete $i
# a bad step is an error
lassign [run_flow [file join $dir hls run_hls.tcl] {csynthh}] err calls i
check {[string match "*unknown step*" $err]} "run_hls.tcl -tclargs csynthh: no error ($err)"
check {[llength [calls_named $calls open_project]] == 0} "run_hls.tcl bad step: opened a project anyway"
interp delete $i

# vivado_synth.tcl, default part and xc7
foreach {a want} [list {} $part_xcup {xc7} $part_xc7 {xcvu9p-flga2104-2-i} xcvu9p-flga2104-2-i] {
  lassign [run_flow [file join $dir rtl vivado_synth.tcl] $a] err calls i
  check {$err eq ""} "vivado_synth.tcl $a: $err"
  only_vendor $calls "vivado_synth.tcl $a"
  set rv [lindex [calls_named $calls read_verilog] 0]
  check {[lindex $rv 1] eq "-sv"} "vivado_synth.tcl: read_verilog -sv"
  set srcs [lindex $rv 2]
  check {[llength $srcs] >= 3} "vivado_synth.tcl: read_verilog with [llength $srcs] files"
  check {[string match *csgm_params_pkg.sv [lindex $srcs 0]]} "vivado_synth.tcl: the package is not first"
  foreach s $srcs { check {[file exists $s]} "vivado_synth.tcl: source $s does not exist" }
  set xdc [lindex [calls_named $calls read_xdc] 0]
  check {[opt $xdc -mode] eq "out_of_context" && [file exists [lindex $xdc end]]} "vivado_synth.tcl: read_xdc -mode out_of_context"
  set sd [lindex [calls_named $calls synth_design] 0]
  check {[opt $sd -top] eq $rtl_top} "vivado_synth.tcl: synth_design -top $rtl_top"
  check {[opt $sd -part] eq $want} "vivado_synth.tcl $a: synth_design -part [opt $sd -part] != $want"
  check {[opt $sd -mode] eq "out_of_context"} "vivado_synth.tcl: synth_design -mode out_of_context"
  check {[llength [calls_named $calls report_utilization]] == 2} "vivado_synth.tcl: report_utilization (flat and hierarchical)"
  check {[llength [calls_named $calls report_timing_summary]] == 1} "vivado_synth.tcl: report_timing_summary"
  check {[string match *$want* [opt [lindex [calls_named $calls report_timing_summary] 0] -file]]} "vivado_synth.tcl: report names carry the part"
  interp delete $i
}

# the out-of-context clock constraint
lassign [run_flow [file join $dir rtl csgm_top_ooc.xdc] {}] err calls i
check {$err eq ""} "csgm_top_ooc.xdc: $err"
set cc [lindex [calls_named $calls create_clock] 0]
check {[opt $cc -period] == $clock_ns} "csgm_top_ooc.xdc: create_clock -period [opt $cc -period] != $clock_ns"
check {[lindex $cc end] eq "port:clk_i"} "csgm_top_ooc.xdc: clock on [lindex $cc end]"
interp delete $i

# ---- 3. the source list -----------------------------------------------------------------
set fl {}
foreach line [split [slurp [file join $dir rtl csgm_top.f]] "\n"] {
  set line [string trim $line]
  if {$line eq "" || [string match //* $line]} { continue }
  lappend fl $line
  check {[file pathtype $line] eq "absolute" && [file exists $line]} "csgm_top.f: $line"
}
check {[file normalize [lindex $fl 0]] eq [file normalize [file join $dir csgm_params_pkg.sv]]} "csgm_top.f: the copied package is not first"
check {[string first "configuration: $config:" [slurp [file join $dir csgm_params_pkg.sv]]] >= 0} "csgm_params_pkg.sv: not the package of $config"

puts "check_synth_tcl: $checks checks, $failures failed ([llength $tclfiles] tcl/xdc files in $dir)"
exit [expr {$failures ? 1 : 0}]

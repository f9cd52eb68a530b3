# Packaging of csgm_axi_top (docs/integration.md, "Packaging"): the FuseSoC core census_sgm.core
# and the Vivado IP packaging script `csgm synth` writes (ip/package_ip.tcl).  Labels: rtl, hls.
#   FuseSoC.CoreFiles          the core's file set is rtl/csgm_top.f + rtl/csgm_axi_top.f (no FuseSoC needed)
#   FuseSoC.lint_<cfg>         fusesoc run --target lint_<cfg>: Verilator --lint-only -Wall (seconds)
#   FuseSoC.sim_small          fusesoc run --target sim_small: Verilator --binary, one frame (~1.5 min cold)
#   FuseSoC.synth_small        fusesoc run --target synth_small: Yosys synth_xilinx (label full: long)
#   IpPackage.<cfg>.Tcl        tclsh runs ip/package_ip.tcl with the Vivado commands stubbed
# The FuseSoC tests report SKIPPED (exit 77) where build/ip-venv has no fusesoc
# (scripts/install_ip_tools.sh makes it; scripts/run_tests.sh calls that).
set(CSGM_IP_VENV ${CMAKE_SOURCE_DIR}/build/ip-venv CACHE PATH "venv of scripts/install_ip_tools.sh (fusesoc, cocotb)")
set(_run ${CMAKE_CURRENT_SOURCE_DIR}/run_fusesoc.sh)
set(_root ${CMAKE_CURRENT_BINARY_DIR}/fusesoc)

add_test(NAME FuseSoC.CoreFiles COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_core_files.py ${CMAKE_SOURCE_DIR})
set_tests_properties(FuseSoC.CoreFiles PROPERTIES LABELS rtl TIMEOUT 30)
foreach(cfg small default d128 p4)
  add_test(NAME FuseSoC.lint_${cfg} COMMAND ${_run} ${CSGM_IP_VENV} ${CMAKE_SOURCE_DIR} ${_root}/lint_${cfg} lint_${cfg})
  set_tests_properties(FuseSoC.lint_${cfg} PROPERTIES LABELS rtl TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME FuseSoC.sim_small COMMAND ${_run} ${CSGM_IP_VENV} ${CMAKE_SOURCE_DIR} ${_root}/sim_small sim_small)
set_tests_properties(FuseSoC.sim_small PROPERTIES LABELS rtl TIMEOUT 900 SKIP_RETURN_CODE 77
)
add_test(NAME FuseSoC.synth_small COMMAND ${_run} ${CSGM_IP_VENV} ${CMAKE_SOURCE_DIR} ${_root}/synth_small synth_small)
set_tests_properties(FuseSoC.synth_small PROPERTIES LABELS "rtl;full" TIMEOUT 3600 SKIP_RETURN_CODE 77)

# ---- the Vivado IP packaging script of `csgm synth`, on the folders SynthInputs.<cfg>.Write writes
find_program(CSGM_TCLSH tclsh)
include(${CMAKE_SOURCE_DIR}/testbench/support/csgm_skipped_test.cmake)
file(READ ${CSGM_GEN_DIR}/csgm_configs.json _ip_cfg_json)
string(JSON _ip_part GET "${_ip_cfg_json}" synth part_xcup)
foreach(cfg small default)
  if(NOT TARGET csgm_synth_write)
    csgm_skipped_test(NAME IpPackage.${cfg}.Tcl LABELS hls REASON "csgm_synth_write is not built in this configuration")
  elseif(NOT CSGM_TCLSH)
    csgm_skipped_test(NAME IpPackage.${cfg}.Tcl LABELS hls REASON "tclsh not found (scripts/install_deps.sh installs tcl)")
  else()
    add_test(NAME IpPackage.${cfg}.Tcl
             COMMAND ${CSGM_TCLSH} ${CMAKE_CURRENT_SOURCE_DIR}/check_package_ip.tcl ${CMAKE_BINARY_DIR}/hls/synth/inputs_${cfg}
                     ${CMAKE_SOURCE_DIR} ${_ip_part})
    set_tests_properties(IpPackage.${cfg}.Tcl PROPERTIES LABELS hls TIMEOUT 60 FIXTURES_REQUIRED synth_inputs_${cfg})
  endif()
endforeach()

# the generator refuses a configuration csgm_params.toml does not define, in one line, non-zero
add_test(NAME FuseSoC.GeneratorRejectsUnknownConfig
         COMMAND sh -c "[ -x '${CSGM_IP_VENV}/bin/python3' ] || { echo 'SKIPPED: no ${CSGM_IP_VENV}'; exit 77; }
                        d=\$(mktemp -d) && cd \$d &&
                        printf 'files_root: ${CMAKE_SOURCE_DIR}\\nparameters: {config: no_such_config}\\nvlnv: census-sgm:ip:csgm_axi_top-params_x:1.0.0\\n' > in.yml &&
                        if '${CSGM_IP_VENV}/bin/python3' ${CMAKE_SOURCE_DIR}/scripts/fusesoc/csgm_params_gen.py in.yml 2> err.txt; then echo 'accepted'; exit 1; fi;
                        cat err.txt; grep -q \"no configuration 'no_such_config'\" err.txt && [ ! -e csgm_params_pkg.sv ] && [ ! -e csgm_axi_top-params_x.core ]")
set_tests_properties(FuseSoC.GeneratorRejectsUnknownConfig PROPERTIES LABELS rtl TIMEOUT 60 SKIP_RETURN_CODE 77)

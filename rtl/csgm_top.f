// census-sgm RTL source list, read by Verilator (-F), Yosys and Icarus (through rtl/CMakeLists.txt)
// and Vivado.  The configuration package csgm_params_pkg.sv is generated per configuration into
// <build>/generated/<config>/ and is given to every tool before this list.
csgm_pkg.sv
csgm_ram_sdp.sv
csgm_stream_check.sv
csgm_delay.sv
csgm_argmin.sv
csgm_divider.sv
csgm_census.sv
csgm_disp_offset.sv
csgm_cost_lanes.sv
csgm_cost.sv
csgm_cost_fold.sv
csgm_sgm_path.sv
csgm_lane_sel.sv
csgm_run_min.sv
csgm_lane_acc.sv
csgm_path_cand.sv
csgm_path_step.sv
csgm_line_wreg.sv
csgm_path_min.sv
csgm_p2_table.sv
csgm_stripe_rev.sv
csgm_interleave.sv
csgm_interleave_out.sv
csgm_interleave_paths.sv
csgm_aggregate.sv
csgm_wta.sv
csgm_wta_word.sv
csgm_wta_fold.sv
csgm_lr_check_eval.sv
csgm_lr_check_fold.sv
csgm_reorder.sv
csgm_fill.sv
csgm_median.sv
csgm_skid.sv
csgm_top.sv

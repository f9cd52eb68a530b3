// census-sgm core: census transform + stripe SGM (8 or 4 paths) + WTA + LR check + fill + median,
// one pixel per clock with all disparities in parallel (docs/rtl.md).
//
// Video in (AXI4-Stream): tdata = {right[7:0], left[7:0]}, tuser = start of frame, tlast = end of
// line.  Out: tdata = the final 16-bit disparity word (docs/fixed_point.md s11), tuser[0] = start of
// frame, tuser[16:1] = the unfilled (LR-checked) word, tuser[24:17] = the confidence, tlast = end of
// line.  Full ready/valid backpressure on both sides.
//
// Runtime values are loaded with a cfg_valid/cfg_ready handshake.  cfg_ready is high only while no
// frame is in flight (a pending cfg_valid stops new frames, so the core drains first); the values
// are checked against the configuration's ranges (a bad set is refused and flags ErrCfg), then the
// adaptive-P2 table is rebuilt (256 cycles) before the next frame is taken.  After reset the
// configuration's defaults at MaxWidth x MaxHeight apply.
//
// Bad streams (docs/rtl.md): the input framer hands the pipeline exactly width x height pixels per
// frame whatever arrives: a short line is padded with zero pixels, a long line is cut (beats dropped
// up to tlast), beats outside a frame without tuser are dropped, a tuser inside a frame pads the
// rest of that frame before the new one starts.  Every case sets a sticky status bit.
module csgm_top #(
  parameter int MaxWidth   = csgm_params_pkg::MaxWidth,
  parameter int MaxHeight  = csgm_params_pkg::MaxHeight,
  parameter int MaxDisp    = csgm_params_pkg::MaxDisp,
  parameter int DispStep   = csgm_params_pkg::DispStep,
  parameter int CensusBits = csgm_params_pkg::CensusBits,
  parameter int CostW      = csgm_params_pkg::CostW,
  parameter int PathCostW  = csgm_params_pkg::PathCostW,
  parameter int AggCostW   = csgm_params_pkg::AggCostW,
  parameter int XW         = csgm_params_pkg::XW,
  parameter int YW         = csgm_params_pkg::YW,
  parameter int DispCountW = csgm_params_pkg::DispCountW,
  parameter int DispIdxW   = csgm_params_pkg::DispIdxW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  // runtime parameters
  input  logic                        cfg_valid_i,
  output logic                        cfg_ready_o,
  input  logic [XW-1:0]               cfg_width_i,
  input  logic [YW-1:0]               cfg_height_i,
  input  logic [DispCountW-1:0]       cfg_num_disp_i,
  input  logic [PathCostW-1:0]        cfg_p1_i,
  input  logic [PathCostW-1:0]        cfg_p2_i,
  input  logic                        cfg_p2_adaptive_i,
  input  logic [6:0]                  cfg_uniqueness_i,
  input  logic                        cfg_lr_check_i,
  input  logic [3:0]                  cfg_lr_tol_i,
  input  logic                        cfg_subpixel_i,
  input  logic                        cfg_median_i,
  input  logic                        cfg_fill_i,
  input  logic [15:0]                 cfg_min_disp_i,   // two's complement (docs/fixed_point.md s3a)
  // video in
  input  logic                        s_axis_tvalid,
  output logic                        s_axis_tready,
  input  logic [15:0]                 s_axis_tdata,
  input  logic                        s_axis_tuser,
  input  logic                        s_axis_tlast,
  // disparity out
  output logic                        m_axis_tvalid,
  input  logic                        m_axis_tready,
  output csgm_pkg::disp_word_t        m_axis_tdata,
  output logic [24:0]                 m_axis_tuser,
  output logic                        m_axis_tlast,
  // status
  output logic                        status_frame_done_o,  // pulse: last word of a frame sent
  output logic [csgm_pkg::ErrW-1:0]   status_errors_o,      // sticky, csgm_pkg::Err*
  input  logic                        status_clear_i,
  output logic                        status_busy_o         // a frame in flight or the table built
);

  localparam int FlagsW = csgm_pkg::FlagsW;

`ifndef SYNTHESIS
`ifndef __ICARUS__
  if (csgm_params_pkg::CostKind != 0) begin : g_cost_check
    $error("csgm_top: the RTL implements the census cost only (cost = \"sad\" is model-only)");
  end
  if (MaxDisp > MaxWidth || MaxDisp % DispStep != 0) begin : g_disp_check
    $error("csgm_top: MaxDisp must be a multiple of DispStep and at most MaxWidth");
  end
  if (DispIdxW + 4 > 16) begin : g_word_check
    $error("csgm_top: 16 * MaxDisp does not fit the 16-bit disparity word");
  end
`endif
`endif

  // ---- runtime parameters --------------------------------------------------------------------
  logic [XW-1:0]         r_width_q;
  logic [YW-1:0]         r_height_q;
  logic [DispCountW-1:0] r_nd_q;
  logic [PathCostW-1:0]  r_p1_q, r_p2_q;
  logic                  r_p2a_q, r_lr_q, r_sub_q, r_med_q, r_fill_q;
  logic [6:0]            r_uniq_q;
  logic [3:0]            r_tol_q;
  logic [15:0]           r_md_q;   // min_disp

  logic       tbl_busy, build_q, cfg_fire, cfg_ok;
  logic [3:0] inflight_q, inflight_d;
  logic       framer_idle;
  logic       offer_q;   // the first pixel of a frame is offered to the census: it stays until taken

  assign cfg_ready_o = framer_idle && !offer_q && inflight_q == '0 && !tbl_busy && !build_q;
  assign cfg_fire    = cfg_valid_i && cfg_ready_o;
  logic signed [15:0] cfg_md;   // min_disp, two's complement
  assign cfg_md = $signed(cfg_min_disp_i);
  assign cfg_ok =
      32'(cfg_width_i) >= 32'(csgm_params_pkg::Min_width) && 32'(cfg_width_i) <= 32'(MaxWidth) &&
      32'(cfg_height_i) >= 32'(csgm_params_pkg::Min_height) && 32'(cfg_height_i) <= 32'(MaxHeight) &&
      32'(cfg_num_disp_i) >= 32'(csgm_params_pkg::Min_num_disp) && 32'(cfg_num_disp_i) <= 32'(MaxDisp) &&
      (32'(cfg_num_disp_i) % 32'(DispStep)) == 0 &&
      32'(cfg_p2_i) <= 32'(csgm_params_pkg::P2Max) && cfg_p1_i <= cfg_p2_i &&
      32'(cfg_uniqueness_i) <= 32'(csgm_params_pkg::Max_uniqueness) &&
      cfg_md >= $signed(16'(csgm_params_pkg::Min_min_disp)) && cfg_md <= $signed(16'(csgm_params_pkg::Max_min_disp));
  // lr_tol: the 4-bit port holds exactly the allowed range 0..Max_lr_tol

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      r_width_q  <= XW'(MaxWidth);
      r_height_q <= YW'(MaxHeight);
      r_nd_q     <= DispCountW'(csgm_params_pkg::Default_num_disp);
      r_p1_q     <= PathCostW'(csgm_params_pkg::Default_p1);
      r_p2_q     <= PathCostW'(csgm_params_pkg::Default_p2);
      r_p2a_q    <= csgm_params_pkg::Default_p2_adaptive != 0;
      r_uniq_q   <= 7'(csgm_params_pkg::Default_uniqueness);
      r_lr_q     <= csgm_params_pkg::Default_lr_check != 0;
      r_tol_q    <= 4'(csgm_params_pkg::Default_lr_tol);
      r_sub_q    <= csgm_params_pkg::Default_subpixel != 0;
      r_med_q    <= csgm_params_pkg::Default_median != 0;
      r_fill_q   <= csgm_params_pkg::Default_fill != 0;
      r_md_q     <= 16'(csgm_params_pkg::Default_min_disp);
      build_q    <= 1'b1;   // the table of the defaults is built after reset
    end else begin
      build_q <= cfg_fire && cfg_ok;
      if (cfg_fire && cfg_ok) begin
        r_width_q  <= cfg_width_i;
        r_height_q <= cfg_height_i;
        r_nd_q     <= cfg_num_disp_i;
        r_p1_q     <= cfg_p1_i;
        r_p2_q     <= cfg_p2_i;
        r_p2a_q    <= cfg_p2_adaptive_i;
        r_uniq_q   <= cfg_uniqueness_i;
        r_lr_q     <= cfg_lr_check_i;
        r_tol_q    <= cfg_lr_tol_i;
        r_sub_q    <= cfg_subpixel_i;
        r_med_q    <= cfg_median_i;
        r_fill_q   <= cfg_fill_i;
        r_md_q     <= cfg_min_disp_i;
      end
    end
  end

  // ---- input framer --------------------------------------------------------------------------
  // framer states (plain constants: Icarus 11 wants casts on enum assignments)
  localparam logic [2:0] FrIdle = 3'd0;   // between frames: waits for tuser
  localparam logic [2:0] FrRun  = 3'd1;   // pixels of the frame
  localparam logic [2:0] FrPadL = 3'd2;   // padding the rest of a short line
  localparam logic [2:0] FrPadF = 3'd3;   // padding the rest of a frame cut short by an early tuser
  localparam logic [2:0] FrDrop = 3'd4;   // dropping the rest of a long line (up to tlast)

  logic [2:0]    fr_q, fr_d;
  logic [XW-1:0] fx_q, fx_d;
  logic [YW-1:0] fy_q, fy_d;
  logic          drop_done_q, drop_done_d;   // in FrDrop: the frame is complete
  logic          c_valid, c_ready, c_sof, c_fire;
  logic [15:0]   c_pix;
  logic [csgm_pkg::ErrW-1:0] err_set;
  logic          start_ok, sof_fire;
  logic          last_x, last_y;

  // a pending cfg_valid stops a new frame, but not one whose first pixel is already offered
  // (valid is never withdrawn before the handshake)
  assign start_ok    = (!cfg_valid_i && !tbl_busy && !build_q) || offer_q;
  assign framer_idle = fr_q == FrIdle;
  assign last_x      = fx_q == r_width_q - XW'(1);
  assign last_y      = fy_q == r_height_q - YW'(1);
  assign c_fire      = c_valid && c_ready;

  always_comb begin
    fr_d          = fr_q;
    fx_d          = fx_q;
    fy_d          = fy_q;
    drop_done_d   = drop_done_q;
    c_valid       = 1'b0;
    c_pix         = s_axis_tdata;
    c_sof         = 1'b0;
    s_axis_tready = 1'b0;
    err_set       = '0;
    sof_fire      = 1'b0;
    unique case (fr_q)
      FrIdle: begin
        if (s_axis_tuser) begin
          s_axis_tready = c_ready && start_ok;
          c_valid       = s_axis_tvalid && start_ok;
          c_sof         = 1'b1;
        end else begin
          s_axis_tready = 1'b1;   // outside a frame: dropped
          if (s_axis_tvalid) err_set[csgm_pkg::ErrMissingSof] = 1'b1;
        end
      end
      FrRun: begin
        if (s_axis_tuser) begin
          // early start of frame: finish this frame with padding, the new one waits
          if (s_axis_tvalid) begin
            fr_d = FrPadF;
            err_set[csgm_pkg::ErrEarlySof] = 1'b1;
          end
        end else begin
          s_axis_tready = c_ready;
          c_valid       = s_axis_tvalid;
        end
      end
      FrPadL, FrPadF: begin
        c_valid = 1'b1;
        c_pix   = '0;
      end
      FrDrop: begin
        if (s_axis_tuser) begin
          // a tuser while the rest of a long line is dropped: unless that line was the frame's
          // last, the frame is cut short as well
          if (s_axis_tvalid) begin
            fr_d = drop_done_q ? FrIdle : FrPadF;
            if (!drop_done_q) err_set[csgm_pkg::ErrEarlySof] = 1'b1;
          end
        end else begin
          s_axis_tready = 1'b1;
          if (s_axis_tvalid && s_axis_tlast) fr_d = drop_done_q ? FrIdle : FrRun;
        end
      end
      default: fr_d = FrIdle;
    endcase

    // a pixel went to the census: advance the position
    if (c_fire) begin
      if (fr_q == FrIdle) sof_fire = 1'b1;
      if (fr_q == FrIdle || fr_q == FrRun) begin
        // pixels from the stream: check the line length
        if (last_x && !s_axis_tlast) begin
          err_set[csgm_pkg::ErrLongLine] = 1'b1;
          fr_d        = FrDrop;
          drop_done_d = last_y;
        end else if (!last_x && s_axis_tlast) begin
          err_set[csgm_pkg::ErrShortLine] = 1'b1;
          fr_d = FrPadL;
        end else begin
          fr_d = (last_x && last_y) ? FrIdle : FrRun;
        end
      end else if (fr_q == FrPadL) begin
        if (last_x) fr_d = last_y ? FrIdle : FrRun;
      end else begin  // FrPadF
        if (last_x && last_y) fr_d = FrIdle;
      end
      if (last_x) begin
        fx_d = '0;
        fy_d = last_y ? '0 : fy_q + YW'(1);
      end else begin
        fx_d = fx_q + XW'(1);
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      fr_q        <= FrIdle;
      fx_q        <= '0;
      fy_q        <= '0;
      drop_done_q <= 1'b0;
      offer_q     <= 1'b0;
    end else begin
      offer_q     <= fr_q == FrIdle && c_valid && !c_ready;
      fr_q        <= fr_d;
      fx_q        <= fx_d;
      fy_q        <= fy_d;
      drop_done_q <= drop_done_d;
    end
  end

  // ---- the pipeline --------------------------------------------------------------------------
  logic                        ce_v, ce_r;
  logic [CensusBits-1:0]       ce_cl, ce_cr;
  logic [7:0]                  ce_g;
  logic [FlagsW-1:0]           ce_f;
  csgm_census u_census (
    .clk_i, .rst_ni, .width_i(r_width_q), .height_i(r_height_q),
    .in_valid_i(c_valid), .in_ready_o(c_ready), .in_left_i(c_pix[7:0]), .in_right_i(c_pix[15:8]),
    .in_sof_i(c_sof),
    .out_valid_o(ce_v), .out_ready_i(ce_r), .out_cl_o(ce_cl), .out_cr_o(ce_cr), .out_grey_o(ce_g),
    .out_flags_o(ce_f)
  );

  // disp_offset: the right census stream shifted by min_disp (docs/fixed_point.md s3a)
  logic                        sh_v, sh_r;
  logic [CensusBits-1:0]       sh_cl, sh_cr;
  logic [7:0]                  sh_g;
  logic [FlagsW-1:0]           sh_f;
  csgm_disp_offset u_disp_offset (
    .clk_i, .rst_ni, .width_i(r_width_q), .min_disp_i(r_md_q),
    .in_valid_i(ce_v), .in_ready_o(ce_r), .in_cl_i(ce_cl), .in_cr_i(ce_cr), .in_grey_i(ce_g),
    .in_flags_i(ce_f),
    .out_valid_o(sh_v), .out_ready_i(sh_r), .out_cl_o(sh_cl), .out_cr_o(sh_cr), .out_grey_o(sh_g),
    .out_flags_o(sh_f)
  );

  // lane folding (LaneGroups = F > 1, docs/rtl.md "Lane folding"): the cost, aggregate, WTA and LR
  // stages compute Lanes disparities per cycle, a pixel as F beats (csgm_cost_fold ..
  // csgm_lr_check_fold); F = 1: every disparity in one cycle
  localparam int Lanes      = csgm_params_pkg::Lanes;
  localparam int LaneGroups = csgm_params_pkg::LaneGroups;
  logic                     co_v, co_r;
  logic [Lanes*CostW-1:0]   co_c;
  logic [CensusBits-1:0]    co_cl, co_cr;
  logic [7:0]               co_g;
  logic [FlagsW-1:0]        co_f;
  logic                        ag_v, ag_r;
  logic [Lanes*AggCostW-1:0]   ag_s;
  logic [XW-1:0]               ag_x;
  logic [YW-1:0]               ag_y;
  logic [FlagsW-1:0]           ag_f;
  logic              lr_v, lr_r;
  logic [csgm_pkg::DispWordW-1:0] lr_word;
  logic [7:0]        lr_conf;
  logic [FlagsW-1:0] lr_f;
  logic                        wt_v, wt_r;
  logic [csgm_pkg::DispWordW-1:0] wt_word;
  logic [DispIdxW-1:0]         wt_dint;
  logic [7:0]                  wt_conf;
  logic [Lanes*AggCostW-1:0]   wt_s;
  logic [XW-1:0]               wt_x;
  logic [FlagsW-1:0]           wt_f;
  if (LaneGroups > 1) begin : g_fold_cost
    csgm_cost_fold u_cost (
      .clk_i, .rst_ni, .num_disp_i(r_nd_q),
      .in_valid_i(sh_v), .in_ready_o(sh_r), .in_cl_i(sh_cl), .in_cr_i(sh_cr), .in_grey_i(sh_g),
      .in_flags_i(sh_f),
      .out_valid_o(co_v), .out_ready_i(co_r), .out_cost_o(co_c), .out_cl_o(co_cl), .out_cr_o(co_cr),
      .out_grey_o(co_g), .out_flags_o(co_f)
    );
  end else begin : g_cost
    csgm_cost u_cost (
      .clk_i, .rst_ni, .num_disp_i(r_nd_q),
      .in_valid_i(sh_v), .in_ready_o(sh_r), .in_cl_i(sh_cl), .in_cr_i(sh_cr), .in_grey_i(sh_g),
      .in_flags_i(sh_f),
      .out_valid_o(co_v), .out_ready_i(co_r), .out_cost_o(co_c), .out_cl_o(co_cl), .out_cr_o(co_cr),
      .out_grey_o(co_g), .out_flags_o(co_f)
    );
  end

  csgm_aggregate u_aggregate (
    .clk_i, .rst_ni, .width_i(r_width_q), .height_i(r_height_q), .num_disp_i(r_nd_q),
    .p1_i(r_p1_q), .p2_i(r_p2_q), .p2_adaptive_i(r_p2a_q), .p2_build_i(build_q), .busy_o(tbl_busy),
    .in_valid_i(co_v), .in_ready_o(co_r), .in_cost_i(co_c), .in_cl_i(co_cl), .in_cr_i(co_cr),
    .in_grey_i(co_g), .in_flags_i(co_f),
    .out_valid_o(ag_v), .out_ready_i(ag_r), .out_s_o(ag_s), .out_x_o(ag_x), .out_y_o(ag_y),
    .out_flags_o(ag_f)
  );
  logic unused_ag_y;
  assign unused_ag_y = ^ag_y;

  if (LaneGroups > 1) begin : g_fold_wta
    csgm_wta_fold u_wta (
      .clk_i, .rst_ni, .num_disp_i(r_nd_q), .uniqueness_i(r_uniq_q), .subpixel_i(r_sub_q),
      .in_valid_i(ag_v), .in_ready_o(ag_r), .in_s_i(ag_s), .in_x_i(ag_x), .in_flags_i(ag_f),
      .out_valid_o(wt_v), .out_ready_i(wt_r), .out_word_o(wt_word), .out_dint_o(wt_dint),
      .out_conf_o(wt_conf), .out_s_o(wt_s), .out_x_o(wt_x), .out_flags_o(wt_f)
    );
  end else begin : g_wta
    csgm_wta u_wta (
      .clk_i, .rst_ni, .num_disp_i(r_nd_q), .uniqueness_i(r_uniq_q), .subpixel_i(r_sub_q),
      .in_valid_i(ag_v), .in_ready_o(ag_r), .in_s_i(ag_s), .in_x_i(ag_x), .in_flags_i(ag_f),
      .out_valid_o(wt_v), .out_ready_i(wt_r), .out_word_o(wt_word), .out_dint_o(wt_dint),
      .out_conf_o(wt_conf), .out_s_o(wt_s), .out_x_o(wt_x), .out_flags_o(wt_f)
    );
  end
  // the LR check: csgm_lr_check_fold for every F (at F = 1 the former csgm_lr_check's logic: 615 /
  // 603 LUT, 2,819 ps both on the xc7 model for small); outside a generate block, where Icarus 11's
  // 4-state simulation gave X words from csgm_lr_check's per-slot generate loops (RtlIcarusX)
  csgm_lr_check_fold u_lr_check (
    .clk_i, .rst_ni, .num_disp_i(r_nd_q), .lr_check_i(r_lr_q), .lr_tol_i(r_tol_q),
    .in_valid_i(wt_v), .in_ready_o(wt_r), .in_word_i(wt_word), .in_dint_i(wt_dint),
    .in_conf_i(wt_conf), .in_s_i(wt_s), .in_x_i(wt_x), .in_flags_i(wt_f),
    .out_valid_o(lr_v), .out_ready_i(lr_r), .out_word_o(lr_word), .out_conf_o(lr_conf),
    .out_flags_o(lr_f)
  );

  logic              ro_v, ro_r;
  logic [csgm_pkg::DispWordW-1:0] ro_word;
  logic [7:0]        ro_conf;
  logic [FlagsW-1:0] ro_f;
  csgm_reorder u_reorder (
    .clk_i, .rst_ni, .width_i(r_width_q), .height_i(r_height_q),
    .in_valid_i(lr_v), .in_ready_o(lr_r), .in_word_i(lr_word), .in_conf_i(lr_conf), .in_flags_i(lr_f),
    .out_valid_o(ro_v), .out_ready_i(ro_r), .out_word_o(ro_word), .out_conf_o(ro_conf), .out_flags_o(ro_f)
  );

  logic              fi_v, fi_r;
  logic [csgm_pkg::DispWordW-1:0] fi_word, fi_unf;
  logic [7:0]        fi_conf;
  logic [FlagsW-1:0] fi_f;
  csgm_fill u_fill (
    .clk_i, .rst_ni, .width_i(r_width_q), .height_i(r_height_q), .fill_i(r_fill_q),
    .in_valid_i(ro_v), .in_ready_o(ro_r), .in_word_i(ro_word), .in_conf_i(ro_conf), .in_flags_i(ro_f),
    .out_valid_o(fi_v), .out_ready_i(fi_r), .out_word_o(fi_word), .out_unfilled_o(fi_unf),
    .out_conf_o(fi_conf), .out_flags_o(fi_f)
  );

  // the median's payload: the confidence and the unfilled word, stored in UW = clog2(16 MaxDisp) bits
  // (the index word 0 .. 16 (MaxDisp-1), the invalid marker as all ones: lossless, as in csgm_median)
  localparam int UW = csgm_params_pkg::StoredWordW;
  logic [UW+7:0]     md_pay;
  logic [UW-1:0]     fi_unf_n;
  logic [15:0]       md_unf;
  assign fi_unf_n = csgm_params_pkg::stored_word(fi_unf);
  assign md_unf   = csgm_params_pkg::unstored_word(md_pay[UW-1:0]);
  csgm_pkg::disp_word_t md_word, out_unf;
  logic [FlagsW-1:0] md_f;
  logic              md_v, md_r;
  csgm_median #(.PayW(UW + 8)) u_median (
    .clk_i, .rst_ni, .width_i(r_width_q), .height_i(r_height_q), .median_i(r_med_q),
    .in_valid_i(fi_v), .in_ready_o(fi_r), .in_word_i(fi_word), .in_pay_i({fi_conf, fi_unf_n}),
    .in_sof_i(fi_f[csgm_pkg::FlagSof]),
    .out_valid_o(md_v), .out_ready_i(md_r), .out_word_o(md_word),
    .out_pay_o(md_pay), .out_flags_o(md_f)
  );
  // ---- output words: 16*min_disp added back (docs/fixed_point.md s11) --------------------------
  // the invalid marker stays; -1/16, whose bits are the marker, is written as -2/16
  logic [15:0] out_w, out_u, md_off;
  csgm_pkg::disp_word_t out_word;
  assign md_off = {r_md_q[11:0], 4'b0};
  assign out_w  = md_word + md_off;
  assign out_u  = md_unf + md_off;
  assign out_word = md_word == csgm_pkg::DispWordInvalid ? csgm_pkg::DispWordInvalid :
                    out_w == csgm_pkg::DispWordInvalid ? 16'hFFFE : out_w;
  assign out_unf = md_unf == csgm_pkg::DispWordInvalid ? csgm_pkg::DispWordInvalid :
                   out_u == csgm_pkg::DispWordInvalid ? 16'hFFFE : out_u;
  // output skid buffer: m_axis_tready drives only its registers; the pipeline's enables come from
  // its registered ready (issue 12).  Carries the end-of-frame flag for the status.
  logic sk_eof;
  csgm_skid #(.Width(csgm_pkg::DispWordW + 27)) u_skid_out (
    .clk_i, .rst_ni,
    .in_valid_i(md_v), .in_ready_o(md_r),
    .in_data_i({out_word, md_pay[UW +: 8], out_unf, md_f[csgm_pkg::FlagSof], md_f[csgm_pkg::FlagEol],
                md_f[csgm_pkg::FlagEof]}),
    .out_valid_o(m_axis_tvalid), .out_ready_i(m_axis_tready),
    .out_data_o({m_axis_tdata, m_axis_tuser, m_axis_tlast, sk_eof})
  );
  logic unused_fi_flags;
  assign unused_fi_flags = ^fi_f[csgm_pkg::FlagEof:csgm_pkg::FlagSol];

  // ---- status --------------------------------------------------------------------------------
  logic out_eof;
  assign out_eof = m_axis_tvalid && m_axis_tready && sk_eof;
  always_comb begin
    inflight_d = inflight_q;
    if (sof_fire && !out_eof) inflight_d = inflight_q + 4'd1;
    if (!sof_fire && out_eof) inflight_d = inflight_q - 4'd1;
  end
  logic [csgm_pkg::ErrW-1:0] err_q;
  logic                      done_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      inflight_q <= '0;
      err_q      <= '0;
      done_q     <= 1'b0;
    end else begin
      inflight_q <= inflight_d;
      done_q     <= out_eof;
      err_q      <= (status_clear_i ? '0 : err_q) | err_set |
                    ((cfg_fire && !cfg_ok) ? csgm_pkg::ErrW'(1 << csgm_pkg::ErrCfg) : '0);
    end
  end
  assign status_frame_done_o = done_q;
  assign status_errors_o     = err_q;
  assign status_busy_o       = inflight_q != '0 || !framer_idle || tbl_busy || build_q;

`ifndef SYNTHESIS
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      assert (!m_axis_tvalid || inflight_q != '0) else $error("csgm_top: output without a frame in flight");
      assert (!(sof_fire && inflight_q == 4'hF)) else $error("csgm_top: frame counter overflow");
      assert (!cfg_fire || inflight_q == '0) else $error("csgm_top: configuration loaded with a frame in flight");
    end
  end
  csgm_stream_check #(.Width(18), .Name("s_axis")) u_check_in (
    .clk_i, .rst_ni, .valid_i(s_axis_tvalid), .ready_i(s_axis_tready),
    .data_i({s_axis_tdata, s_axis_tuser, s_axis_tlast})
  );
  csgm_stream_check #(.Width(42), .Name("m_axis")) u_check_out (
    .clk_i, .rst_ni, .valid_i(m_axis_tvalid), .ready_i(m_axis_tready),
    .data_i({m_axis_tdata, m_axis_tuser, m_axis_tlast})
  );
`endif
`ifdef FORMAL
  // properties of the framer, proved by testbench/formal (docs/formal.md)
`include "csgm_top_framer_props.svh"
`endif
endmodule

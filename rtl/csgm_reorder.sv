// Stage `reorder`: from backward-pass order (per stripe: rows bottom to top, each right to left) back
// to raster order, through one stripe buffer whose address order reverses every stripe
// (csgm_stripe_rev: read-before-write at the same address).  Carries the word and the confidence.
// The buffer stores the index word in SW = clog2(16 MaxDisp) bits (docs/fixed_point.md s11: up to the
// median the word is 0 .. 16 (MaxDisp-1) or the invalid marker, stored as all ones of SW bits,
// which no valid word reaches), so each entry is SW + 8 bits instead of 24; lossless.
module csgm_reorder #(
  parameter int MaxWidth   = csgm_params_pkg::MaxWidth,
  parameter int StripeRows = csgm_params_pkg::StripeRows,
  parameter int XW         = csgm_params_pkg::XW,
  parameter int YW         = csgm_params_pkg::YW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [XW-1:0]               width_i,
  input  logic [YW-1:0]               height_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  csgm_pkg::disp_word_t        in_word_i,
  input  logic [7:0]                  in_conf_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,   // backward order; only checked
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,
  output logic [7:0]                  out_conf_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o   // raster order
);
  logic [XW-1:0] out_x, rd_x;
  logic [YW-1:0] out_y;
  logic          row0, rd_fire;
  localparam int SW = csgm_params_pkg::StoredWordW;  // clog2(16 MaxDisp), generated
  localparam logic [csgm_pkg::DispWordW-1:0] Invalid = csgm_pkg::DispWordInvalid;
  logic [SW-1:0] in_sw, out_sw;
  assign in_sw      = csgm_params_pkg::stored_word(in_word_i);
  assign out_word_o = csgm_params_pkg::unstored_word(out_sw);
  csgm_stripe_rev #(.Width(SW + 8), .MaxWidth(MaxWidth), .StripeRows(StripeRows), .XW(XW), .YW(YW),
                    .WriteRaster(1'b0), .MemStyle(csgm_params_pkg::MemReorder)) u_rev (
    .clk_i, .rst_ni, .width_i, .height_i,
    .in_valid_i, .in_ready_o, .in_data_i({in_conf_i, in_sw}),
    .out_valid_o, .out_ready_i, .out_data_o({out_conf_o, out_sw}),
    .out_x_o(out_x), .out_y_o(out_y), .out_flags_o, .out_pass_row0_o(row0),
    .rd_fire_o(rd_fire), .rd_x_o(rd_x)
  );
  // positions and read strobes are not needed here (the flags carry the row structure)
  logic unused_rev;
  assign unused_rev = ^{out_x, out_y, row0, rd_fire, rd_x};

`ifndef SYNTHESIS
  // the input is in backward order: the first beat of a frame ends a row at x = w-1
  logic first_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) first_q <= 1'b1;
    else if (in_valid_i && in_ready_o) first_q <= in_flags_i[csgm_pkg::FlagEof];
  end
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_valid_i && in_ready_o)
      assert (in_flags_i[csgm_pkg::FlagSof] == first_q) else $error("csgm_reorder: frame boundary out of step");
  end
  // the narrow store is lossless only if every valid word is below all ones of SW bits
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_valid_i && in_ready_o)
      assert (in_word_i == Invalid || 32'(in_word_i) < (32'(1) << SW) - 32'(1))
        else $error("csgm_reorder: word %h does not fit %0d bits", in_word_i, SW);
  end
`endif
endmodule

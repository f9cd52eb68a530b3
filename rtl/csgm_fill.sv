// Stage `fill` (docs/fixed_point.md s9): per row, an invalid pixel takes the smaller word of the
// nearest valid pixel to its left and to its right (background fill).  Raster in, raster out, one
// row of delay per scan direction:
//   row reverser A (row buffer, alternating address order) gives each row right to left; on the way
//   out the nearest valid word at or right of x is tracked;
//   row reverser B gives the row back left to right with that value; the nearest valid word left
//   of x is tracked and the fill applied.
// Out: the filled word, the unfilled (LR-checked) word and the confidence.
// Stored words (lossless): the index word in SW = clog2(16 MaxDisp) bits, the invalid marker as all
// ones (docs/fixed_point.md s11: no valid word reaches it); B stores the nearest valid word at or
// right of x and one bit "x invalid" (a valid word is its own nearest valid word), not both words.
module csgm_fill #(
  parameter int MaxWidth = csgm_params_pkg::MaxWidth,
  parameter int XW       = csgm_params_pkg::XW,
  parameter int YW       = csgm_params_pkg::YW
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic [XW-1:0]               width_i,
  input  logic [YW-1:0]               height_i,
  input  logic                        fill_i,
  input  logic                        in_valid_i,
  output logic                        in_ready_o,
  input  csgm_pkg::disp_word_t        in_word_i,
  input  logic [7:0]                  in_conf_i,
  input  logic [csgm_pkg::FlagsW-1:0] in_flags_i,   // raster; only checked
  output logic                        out_valid_o,
  input  logic                        out_ready_i,
  output csgm_pkg::disp_word_t        out_word_o,     // filled
  output csgm_pkg::disp_word_t        out_unfilled_o,
  output logic [7:0]                  out_conf_o,
  output logic [csgm_pkg::FlagsW-1:0] out_flags_o   // raster
);
  localparam logic [csgm_pkg::DispWordW-1:0] Invalid = csgm_pkg::DispWordInvalid;
  localparam int SW = csgm_params_pkg::StoredWordW;  // clog2(16 MaxDisp), generated

  // ---- A: rows right to left ------------------------------------------------------------------
  logic                        a_valid, a_ready;
  logic [SW+7:0]               a_data;   // {conf, word}
  logic [csgm_pkg::FlagsW-1:0] a_flags;
  logic [XW-1:0]               a_x, a_rdx;
  logic [YW-1:0]               a_y;
  logic                        a_row0, a_rd;
  csgm_stripe_rev #(.Width(SW + 8), .MaxWidth(MaxWidth), .StripeRows(1), .XW(XW), .YW(YW),
                    .WriteRaster(1'b1), .MemStyle(csgm_params_pkg::MemPostLines)) u_rev_a (
    .clk_i, .rst_ni, .width_i, .height_i,
    .in_valid_i, .in_ready_o, .in_data_i({in_conf_i, csgm_params_pkg::stored_word(in_word_i)}),
    .out_valid_o(a_valid), .out_ready_i(a_ready), .out_data_o(a_data),
    .out_x_o(a_x), .out_y_o(a_y), .out_flags_o(a_flags), .out_pass_row0_o(a_row0),
    .rd_fire_o(a_rd), .rd_x_o(a_rdx)
  );

  // nearest valid word at or right of x (the row start of A's order is x = w-1)
  logic [csgm_pkg::DispWordW-1:0] right_q, right_n;
  logic [csgm_pkg::DispWordW-1:0] a_word;
  assign a_word  = csgm_params_pkg::unstored_word(a_data[SW-1:0]);
  assign right_n = (a_word != Invalid) ? a_word : (a_flags[csgm_pkg::FlagSol] ? Invalid : right_q);
  always_ff @(posedge clk_i) begin
    if (a_valid && a_ready) right_q <= right_n;
  end

  // ---- B: rows left to right again ------------------------------------------------------------
  logic                        b_valid;
  logic [SW+8:0]               b_data;   // {conf, word invalid, nearest valid at or right}
  logic [csgm_pkg::FlagsW-1:0] b_flags;
  logic [XW-1:0]               b_x, b_rdx;
  logic [YW-1:0]               b_y;
  logic                        b_row0, b_rd;
  csgm_stripe_rev #(.Width(SW + 9), .MaxWidth(MaxWidth), .StripeRows(1), .XW(XW), .YW(YW),
                    .WriteRaster(1'b0), .MemStyle(csgm_params_pkg::MemPostLines)) u_rev_b (
    .clk_i, .rst_ni, .width_i, .height_i,
    .in_valid_i(a_valid), .in_ready_o(a_ready), .in_data_i({a_data[SW +: 8], a_word == Invalid, csgm_params_pkg::stored_word(right_n)}),
    .out_valid_o(b_valid), .out_ready_i(out_ready_i), .out_data_o(b_data),
    .out_x_o(b_x), .out_y_o(b_y), .out_flags_o(b_flags), .out_pass_row0_o(b_row0),
    .rd_fire_o(b_rd), .rd_x_o(b_rdx)
  );

  // nearest valid word left of x, and the fill
  logic [csgm_pkg::DispWordW-1:0] left_q, left_c, v, r;
  assign r      = csgm_params_pkg::unstored_word(b_data[SW-1:0]);   // nearest valid at or right of x: strictly right when v is invalid
  assign v      = b_data[SW] ? Invalid : r;
  assign left_c = b_flags[csgm_pkg::FlagSol] ? Invalid : left_q;
  always_ff @(posedge clk_i) begin
    if (b_valid && out_ready_i) left_q <= (v != Invalid) ? v : left_c;
  end
  assign out_valid_o    = b_valid;
  assign out_word_o     = (fill_i && v == Invalid) ? ((left_c < r) ? left_c : r) : v;
  assign out_unfilled_o = v;
  assign out_conf_o     = b_data[SW+1 +: 8];
  assign out_flags_o    = b_flags;

  logic unused_pos;
  assign unused_pos = ^{a_x, a_y, a_row0, a_rd, a_rdx, b_x, b_y, b_row0, b_rd, b_rdx};

`ifndef SYNTHESIS
  logic first_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) first_q <= 1'b1;
    else if (in_valid_i && in_ready_o) first_q <= in_flags_i[csgm_pkg::FlagEof];
  end
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_valid_i && in_ready_o)
      assert (in_flags_i[csgm_pkg::FlagSof] == first_q) else $error("csgm_fill: frame boundary out of step");
  end
  always_ff @(posedge clk_i) begin
    if (rst_ni && in_valid_i && in_ready_o)
      assert (in_word_i == Invalid || 32'(in_word_i) < (32'(1) << SW) - 32'(1))
        else $error("csgm_fill: word %h does not fit %0d bits", in_word_i, SW);
  end
`endif
endmodule

// The FuseSoC sim target's testbench (census_sgm.core, docs/integration.md "Packaging"): one frame
// through csgm_axi_top configured over AXI4-Lite only, with random valid / ready pauses on both
// streams.  A synthetic pair whose right image is the left one shifted by Shift pixels: the
// interior of the disparity map must come out at Shift (16*Shift in the s11 word, within one
// subpixel step either side), every line must end with tlast, the frame must start with tuser, the
// done interrupt must rise, FRAMES_DONE must read 1 and STATUS no error.  Any failure is $fatal
// (non-zero exit); "csgm_ip_tb: PASS" is printed on success.  Verilator --binary (--timing).
// Testbench waivers (Verilator -Wall): counters and the clock are blocking assignments in clocked
// processes, and the register words are read only in the fields this test needs.
/* verilator lint_off BLKSEQ */
/* verilator lint_off UNUSEDSIGNAL */
module csgm_ip_tb;
  localparam int AddrW = csgm_regs_pkg::CSGM_REGS_MIN_ADDR_WIDTH;
  // register offsets (docs/integration_regs.md, generated from rtl/regs/csgm_regs.rdl)
  localparam logic [AddrW-1:0] RegId = 'h00, RegCfgId0 = 'h08, RegCfgId1 = 'h0C, RegCfgId3 = 'h14,
                               RegCfgId4 = 'h18, RegCtrl = 'h20, RegStatus = 'h24,
                               RegIrqStatus = 'h28, RegIrqEnable = 'h2C, RegFramesDone = 'h30,
                               RegWidth = 'h40, RegHeight = 'h44, RegNumDisp = 'h48;
  localparam int Shift = 3;

  logic clk = 1'b0, rst_n = 1'b0;
  always #5 clk = ~clk;

  logic awvalid = 1'b0, awready, wvalid = 1'b0, wready, bvalid, bready = 1'b0;
  logic arvalid = 1'b0, arready, rvalid, rready = 1'b0;
  logic [AddrW-1:0] awaddr = '0, araddr = '0;
  logic [31:0] wdata = '0, rdata;
  logic [1:0] bresp, rresp;
  logic s_tvalid = 1'b0, s_tready, s_tuser = 1'b0, s_tlast = 1'b0;
  logic [15:0] s_tdata = '0;
  logic m_tvalid, m_tready = 1'b0, m_tlast;
  logic [15:0] m_tdata;
  logic [24:0] m_tuser;
  logic irq;

  csgm_axi_top dut (
    .clk_i(clk), .rst_ni(rst_n),
    .s_axil_awvalid(awvalid), .s_axil_awready(awready), .s_axil_awaddr(awaddr), .s_axil_awprot(3'b0),
    .s_axil_wvalid(wvalid), .s_axil_wready(wready), .s_axil_wdata(wdata), .s_axil_wstrb(4'hF),
    .s_axil_bvalid(bvalid), .s_axil_bready(bready), .s_axil_bresp(bresp),
    .s_axil_arvalid(arvalid), .s_axil_arready(arready), .s_axil_araddr(araddr), .s_axil_arprot(3'b0),
    .s_axil_rvalid(rvalid), .s_axil_rready(rready), .s_axil_rdata(rdata), .s_axil_rresp(rresp),
    .s_axis_tvalid(s_tvalid), .s_axis_tready(s_tready), .s_axis_tdata(s_tdata),
    .s_axis_tuser(s_tuser), .s_axis_tlast(s_tlast),
    .m_axis_tvalid(m_tvalid), .m_axis_tready(m_tready), .m_axis_tdata(m_tdata),
    .m_axis_tuser(m_tuser), .m_axis_tlast(m_tlast),
    .irq_o(irq)
  );

  // ---- AXI4-Lite master: address and data offered together, response taken -----------------
  task automatic axil_write(input logic [AddrW-1:0] a, input logic [31:0] d);
    logic aw_done = 1'b0, w_done = 1'b0;
    @(negedge clk);
    awaddr = a; wdata = d; awvalid = 1'b1; wvalid = 1'b1;
    while (!(aw_done && w_done)) begin
      @(posedge clk);
      if (awvalid && awready) aw_done = 1'b1;
      if (wvalid && wready) w_done = 1'b1;
      @(negedge clk);
      if (aw_done) awvalid = 1'b0;
      if (w_done) wvalid = 1'b0;
    end
    bready = 1'b1;
    do @(posedge clk); while (!bvalid);
    if (bresp != 2'b00) $fatal(1, "csgm_ip_tb: write of 0x%08x to 0x%02x answered %0d", d, a, bresp);
    @(negedge clk);
    bready = 1'b0;
  endtask

  task automatic axil_read(input logic [AddrW-1:0] a, output logic [31:0] d);
    @(negedge clk);
    araddr = a; arvalid = 1'b1;
    do @(posedge clk); while (!arready);
    @(negedge clk);
    arvalid = 1'b0; rready = 1'b1;
    while (!rvalid) @(posedge clk);
    if (!(rvalid && rready)) @(posedge clk);
    d = rdata;
    if (rresp != 2'b00) $fatal(1, "csgm_ip_tb: read of 0x%02x answered %0d", a, rresp);
    @(negedge clk);
    rready = 1'b0;
  endtask

  // ---- the synthetic pair: a hashed texture, right(x, y) = left(x + Shift, y) ----------------
  function automatic logic [7:0] tex(input int x, input int y);
    logic [31:0] h = 32'(x) * 32'h9E3779B1 ^ 32'(y) * 32'h85EBCA77;
    h = h ^ (h >> 15);
    h = h * 32'h2C1B3C6D;
    return h[23:16];
  endfunction

  int width, height, num_disp;
  int out_beats = 0, out_lines = 0, near = 0, interior = 0;

  // video in, with random valid pauses
  task automatic send_frame();
    for (int y = 0; y < height; y++)
      for (int x = 0; x < width; x++) begin
        @(negedge clk);
        while ($urandom_range(3) == 0) begin
          s_tvalid = 1'b0;
          @(negedge clk);
        end
        s_tdata  = {tex(x + Shift, y), tex(x, y)};
        s_tuser  = (x == 0 && y == 0);
        s_tlast  = (x == width - 1);
        s_tvalid = 1'b1;
        do @(posedge clk); while (!s_tready);
      end
    @(negedge clk);
    s_tvalid = 1'b0;
  endtask

  // video out, with random ready pauses; checks framing and the interior disparities
  int ox = 0, oy = 0;
  always @(posedge clk) begin
    if (m_tvalid && m_tready) begin
      if ((ox == 0 && oy == 0) != m_tuser[0])
        $fatal(1, "csgm_ip_tb: tuser[0] = %0d at x %0d y %0d", m_tuser[0], ox, oy);
      if ((ox == width - 1) != m_tlast)
        $fatal(1, "csgm_ip_tb: tlast = %0d at x %0d y %0d", m_tlast, ox, oy);
      if (ox >= num_disp && ox < width - 4 && oy >= 4 && oy < height - 4) begin
        interior++;
        if (m_tdata != 16'hFFFF && int'(m_tdata) >= 16 * Shift - 1 && int'(m_tdata) <= 16 * Shift + 1) near++;
      end
      out_beats++;
      if (m_tlast) out_lines++;
      if (ox == width - 1) begin
        ox <= 0;
        oy <= oy + 1;
      end else begin
        ox <= ox + 1;
      end
    end
  end
  always @(negedge clk) m_tready <= ($urandom_range(3) != 0);

  initial begin : watchdog
    #20ms;
    $fatal(1, "csgm_ip_tb: timeout (out beats %0d)", out_beats);
  end

  initial begin : main
    logic [31:0] v, id0, id1, id3, id4;
    repeat (5) @(posedge clk);
    rst_n = 1'b1;
    axil_read(RegId, v);
    if (v != 32'h4353474D) $fatal(1, "csgm_ip_tb: ID reads 0x%08x", v);
    axil_read(RegCfgId0, id0);
    axil_read(RegCfgId1, id1);
    axil_read(RegCfgId3, id3);
    axil_read(RegCfgId4, id4);
    // a frame this core takes: at most 64 x 32, at least its minimum; 16 disparities or the
    // nearest multiple of its step in its range
    width  = int'(id0[15:0]) < 64 ? int'(id0[15:0]) : 64;
    height = int'(id0[31:16]) < 32 ? int'(id0[31:16]) : 32;
    if (width < int'(id3[23:16])) width = int'(id3[23:16]);
    if (height < int'(id3[31:24])) height = int'(id3[31:24]);
    num_disp = 16;
    if (num_disp < int'(id4[15:0])) num_disp = int'(id4[15:0]);
    num_disp = (num_disp + int'(id1[23:16]) - 1) / int'(id1[23:16]) * int'(id1[23:16]);
    $display("csgm_ip_tb: max %0dx%0d, %0d disparities; frame %0dx%0d, num_disp %0d", id0[15:0], id0[31:16],
             id1[15:0], width, height, num_disp);
    axil_write(RegWidth, 32'(width));
    axil_write(RegHeight, 32'(height));
    axil_write(RegNumDisp, 32'(num_disp));
    axil_write(RegIrqEnable, 32'h3);
    axil_write(RegCtrl, 32'h1);  // start
    send_frame();
    wait (irq);
    axil_read(RegIrqStatus, v);
    if (v[1:0] != 2'b01) $fatal(1, "csgm_ip_tb: IRQ_STATUS 0x%x, expected done only", v);
    axil_read(RegFramesDone, v);
    if (v != 32'd1) $fatal(1, "csgm_ip_tb: FRAMES_DONE %0d", v);
    axil_read(RegStatus, v);
    if (v[12:8] != 5'b0) $fatal(1, "csgm_ip_tb: STATUS errors 0x%x", v[12:8]);
    repeat (4) @(posedge clk);
    if (out_beats != width * height) $fatal(1, "csgm_ip_tb: %0d output beats, expected %0d", out_beats, width * height);
    if (out_lines != height) $fatal(1, "csgm_ip_tb: %0d lines, expected %0d", out_lines, height);
    if (near * 10 < interior * 9)
      $fatal(1, "csgm_ip_tb: %0d of %0d interior pixels at disparity %0d, expected >= 90%%", near, interior, Shift);
    $display("csgm_ip_tb: %0d beats, %0d lines, %0d of %0d interior pixels at disparity %0d", out_beats, out_lines,
             near, interior, Shift);
    $display("csgm_ip_tb: PASS");
    $finish;
  end
endmodule

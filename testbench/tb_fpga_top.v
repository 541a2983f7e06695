// Icarus self-check of the synthesis top's register port (rtl/fpga/bdda_fpga_top.v): the
// hand-derived case of tests/rtl/hand_case_test.cpp, (0,0,0) -> (3,4,0) at F = 2, N = 2, whose
// samples are (1,1,1,0,1) (2,2,2,0,2) (3,2,3,0,1) (4,3,4,0,1). Prints "tb_fpga_top: PASS".
`timescale 1ns / 1ns
`default_nettype none

module tb_fpga_top;
  reg clk = 1'b0;
  reg rst = 1'b1;
  always #10 clk = ~clk;

  reg [3:0] addr = 4'd0;
  reg [15:0] wdata = 16'd0;
  reg we = 1'b0, re = 1'b0;
  wire [15:0] rdata;
  wire sample_valid;

  bdda_fpga_top #(
      .CLOCKS_PER_TICK(200)
  ) dut (
      .clk         (clk),
      .rst         (rst),
      .host_addr   (addr),
      .host_wdata  (wdata),
      .host_we     (we),
      .host_re     (re),
      .host_rdata  (rdata),
      .sample_valid(sample_valid),
      .tick_in     (1'b0)
  );

  task write(input [3:0] a, input [15:0] d);
    begin
      @(negedge clk);
      addr = a;
      wdata = d;
      we = 1'b1;
      @(negedge clk);
      we = 1'b0;
    end
  endtask

  task read(input [3:0] a, output [15:0] d);
    begin
      @(negedge clk);
      addr = a;
      re = 1'b1;
      @(negedge clk);
      re = 1'b0;
      d = rdata;
    end
  endtask

  task push(input [31:0] x, input [31:0] y, input [31:0] z, input last);
    reg [15:0] state;
    begin
      state = 16'h0100;
      while (state[8]) read(4'd0, state);  // wait until the previous block was taken
      write(4'd2, x[15:0]);
      write(4'd3, x[31:16]);
      write(4'd4, y[15:0]);
      write(4'd5, y[31:16]);
      write(4'd6, z[15:0]);
      write(4'd7, z[31:16]);
      write(4'd8, {15'd0, last});
    end
  endtask

  integer errors = 0;
  integer n;
  reg [15:0] lo, hi, v, word;
  reg [31:0] t, x, y, z;
  reg [31:0] expected[0:19];

  initial begin
    expected[0] = 1;  expected[1] = 1;  expected[2] = 1;  expected[3] = 0;  expected[4] = 1;
    expected[5] = 2;  expected[6] = 2;  expected[7] = 2;  expected[8] = 0;  expected[9] = 2;
    expected[10] = 3; expected[11] = 2; expected[12] = 3; expected[13] = 0; expected[14] = 1;
    expected[15] = 4; expected[16] = 3; expected[17] = 4; expected[18] = 0; expected[19] = 1;
    repeat (3) @(posedge clk);
    rst = 1'b0;
    write(4'd0, 16'd2);  // F
    write(4'd1, 16'd1);  // n: N = 2
    push(32'd0, 32'd0, 32'd0, 1'b0);  // P0
    push(32'd3, 32'd4, 32'd0, 1'b1);
    write(4'd9, 16'd1);  // cycle start
    for (n = 0; n < 4; n = n + 1) begin
      word = 16'd0;
      while (!word[9]) read(4'd0, word);
      read(4'd1, lo); read(4'd2, hi); t = {hi, lo};
      read(4'd3, lo); read(4'd4, hi); x = {hi, lo};
      read(4'd5, lo); read(4'd6, hi); y = {hi, lo};
      read(4'd7, lo); read(4'd8, hi); z = {hi, lo};
      read(4'd9, v);
      read(4'd10, word);  // take it
      if (t != expected[5*n] || x != expected[5*n+1] || y != expected[5*n+2] ||
          z != expected[5*n+3] || {16'd0, v} != expected[5*n+4]) begin
        $display("tb_fpga_top: sample %0d is (%0d,%0d,%0d,%0d,%0d), expected (%0d,%0d,%0d,%0d,%0d)",
                 n + 1, t, x, y, z, v, expected[5*n], expected[5*n+1], expected[5*n+2],
                 expected[5*n+3], expected[5*n+4]);
        errors = errors + 1;
      end
    end
    repeat (500) @(posedge clk);
    read(4'd0, word);
    if (word[9] || !word[1]) begin
      $display("tb_fpga_top: after the last sample: state word %h (want done, nothing offered)",
               word);
      errors = errors + 1;
    end
    if (errors == 0) $display("tb_fpga_top: PASS");
    else $display("tb_fpga_top: FAIL (%0d errors)", errors);
    $finish;
  end

  initial begin
    #5000000;
    $display("tb_fpga_top: FAIL (timeout)");
    $finish;
  end
endmodule

`default_nettype wire

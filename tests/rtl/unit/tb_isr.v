// Unit test of bdda_isr (contract §4-§5) with a hand-worked run: every ring entry steps x by +1,
// L = w = 100 entries with E from the start, F = 11, N = 2 (speed history cleared to 0); S is
// the sum of the last two v_raw, t = frac + S, v = t >> 1, frac = t & 1, r += v:
//   tick 1: v_raw = 11, S = 11, t = 11, v = 5, frac = 1, r = 5
//   tick 2: v_raw = 11, S = 22, t = 23, v = 11, frac = 1, r = 16; ticks 3..9 the same,
//           r = 27 .. 93, r_raw = 99
//   tick 10: avail = 1, v_raw = 1, S = 12, t = 13, v = 6, frac = 1, r = 99
//   tick 11: avail = 0, v_raw = 0 (no underrun: E), S = 1, t = 2, v = 1, frac = 0, r = 100 = L:
//           done.
// So 11 samples t = 1..11, x = P0 + 5, 16, 27, ..., 93, 99, 100, v = 5, 11 (x8), 6, 1. Ticks 5
// and 6 arrive 2 clocks apart: the second waits (one tick overrun counted), no sample changes.
`timescale 1ns / 1ns
`default_nettype none
module tb_isr;
  reg clk = 1'b0, rst = 1'b1, tick = 1'b0, cycle_start = 1'b0, start_valid = 1'b0;
  wire ring_re, consume, out_valid, moving, done, cfg_error, idle;
  wire [7:0] ring_raddr;
  reg [5:0] ring_rdata = 6'd0;
  wire [31:0] out_t, out_x, out_y, out_z, underruns, tick_overruns, stream_overflows;
  wire [15:0] out_v;
  always #5 clk = ~clk;
  always @(posedge clk) if (ring_re) ring_rdata <= 6'b000001;  // registered read: x + 1
  bdda_isr #(.RING_LOG2(8), .MAX_TAPS_LOG2(2)) dut (
      .clk(clk), .rst(rst), .tick(tick), .cycle_start(cycle_start), .cfg_feed(16'd11),
      .cfg_taps_log2(4'd1), .written(32'd100), .end_known(1'b1), .start_valid(start_valid),
      .start_x(32'd1000), .start_y(32'd7), .start_z(-32'sd3), .ring_re(ring_re),
      .ring_raddr(ring_raddr), .ring_rdata(ring_rdata), .consume(consume),
      .out_valid(out_valid), .out_ready(1'b1), .out_t(out_t), .out_x(out_x), .out_y(out_y),
      .out_z(out_z), .out_v(out_v), .moving(moving), .done(done), .cfg_error(cfg_error),
      .underruns(underruns), .tick_overruns(tick_overruns),
      .stream_overflows(stream_overflows), .idle(idle));

  // Three ISRs with a bad configuration (F = 0, F = 32768 above firmware/bdda_limits.h's 32767,
  // n = 3 above MAX_TAPS_LOG2 = 2), on the same clock, ticks and cycle start: each must report
  // cfg_error and never move (contract §5: the configuration is checked at the motion's start).
  // Instance g gets F = BAD_FEED[g] and n = BAD_TAPS[g].
  localparam [47:0] BAD_FEED = {16'd11, 16'd32768, 16'd0};
  localparam [11:0] BAD_TAPS = {4'd3, 4'd1, 4'd1};
  wire [2:0] bad_error, bad_moving, bad_done, bad_valid;
  genvar g;
  generate
    for (g = 0; g < 3; g = g + 1) begin : bad
      bdda_isr #(.RING_LOG2(8), .MAX_TAPS_LOG2(2)) dut (
          .clk(clk), .rst(rst), .tick(tick), .cycle_start(cycle_start),
          .cfg_feed(BAD_FEED[16*g+:16]), .cfg_taps_log2(BAD_TAPS[4*g+:4]), .written(32'd100),
          .end_known(1'b1), .start_valid(start_valid), .start_x(32'd0), .start_y(32'd0),
          .start_z(32'd0), .ring_rdata(6'd1), .out_ready(1'b1), .out_valid(bad_valid[g]),
          .moving(bad_moving[g]), .done(bad_done[g]), .cfg_error(bad_error[g]));
    end
  endgenerate
  integer bad_activity = 0;
  always @(posedge clk) if (!rst && (bad_valid != 3'b000 || bad_moving != 3'b000)) bad_activity = 1;

  integer errors = 0, samples = 0, i, expected_r, expected_v;
  always @(posedge clk) if (out_valid) begin
    samples = samples + 1;
    expected_r = samples == 1 ? 5 : samples == 10 ? 99 : samples == 11 ? 100 : 11 * samples - 6;
    expected_v = samples == 1 ? 5 : samples == 10 ? 6 : samples == 11 ? 1 : 11;
    if (out_t != samples || out_x != 1000 + expected_r || out_y != 7 || $signed(out_z) != -3 ||
        out_v != expected_v) begin
      $display("FAIL isr sample %0d: t %0d x %0d v %0d (expected x %0d v %0d)", samples, out_t,
               out_x, out_v, 1000 + expected_r, expected_v);
      errors = errors + 1;
    end
  end
  initial begin
    repeat (2) @(negedge clk);
    rst = 1'b0;
    start_valid = 1'b1;
    @(negedge clk);
    start_valid = 1'b0;
    cycle_start = 1'b1;
    @(negedge clk);
    cycle_start = 1'b0;
    repeat (10) @(negedge clk);
    for (i = 1; i <= 12; i = i + 1) begin
      tick = 1'b1;
      @(negedge clk);
      tick = 1'b0;
      repeat (i == 5 ? 1 : 40) @(negedge clk);
    end
    if (samples != 11 || !done || underruns != 0 || tick_overruns != 1 || stream_overflows != 0 ||
        cfg_error || !idle) begin
      $display("FAIL isr: %0d samples, done %b, underruns %0d, overruns %0d, idle %b", samples,
               done, underruns, tick_overruns, idle);
      errors = errors + 1;
    end
    if (bad_error != 3'b111 || bad_activity != 0 || bad_done != 3'b000) begin
      $display("FAIL isr bad configuration: cfg_error %b, moved %0d, done %b", bad_error,
               bad_activity, bad_done);
      errors = errors + 1;
    end
    if (errors == 0) $display("PASS tb_isr");
    else $fatal(1, "tb_isr: %0d errors", errors);
    $finish;
  end
endmodule
`default_nettype wire

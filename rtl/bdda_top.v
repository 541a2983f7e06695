// bdda_top: the whole path of the buffered-DDA contract (docs/contract.md §2-§5) in
// hardware, so that an FPGA can replace the DSP: block input with the limit check, the integer
// length, the DDA at one step per clock into a ring buffer in block RAM, and per tick the feed
// filter, the selection and the output sample. One program per reset.
//
// Block stream (valid/ready): the first beat is the start position P0, then one beat per block
// end point (int32 BLU), blk_last on the last one. Sample stream (valid/ready): out_t counts
// ticks from 1; a sample waits in the output register until taken.
// Configuration: cfg_feed = F in BLU per tick (1..32767), cfg_taps_log2 = n for N = 2^n filter
// taps (0..MAX_TAPS_LOG2). n is held from reset to the end; F may change during motion (a feed
// override): each tick reads it once, in its step 1, so a new F applies from the next tick
// (the firmware's ISR reads v_feed the same way). F and n are checked (status bit 7) at the
// motion's start only; whoever changes F checks it first (bdda_dpram_engine does). cycle_start: the host's
// cycle-start command; motion begins at the first tick after it with B/2 entries buffered or E.
// Ticks: an internal timer of CLOCKS_PER_TICK clocks, or tick_in pulses from an external timer
// when CLOCKS_PER_TICK = 0 (tie tick_in low otherwise).
//
// status: [0] moving, [1] done, [2] E (last block processed), [3] underrun seen, [4] block
// rejected, [5] tick overrun seen, [6] output stream overflow seen, [7] bad configuration.
`default_nettype none

`include "bdda_limits.vh"  // BDDA_RING_LOG2, BDDA_TAPS_LOG2_MAX (firmware/bdda_limits.h)
module bdda_top #(
    parameter RING_LOG2       = `BDDA_RING_LOG2,      // ring buffer B = 2^RING_LOG2 entries
    parameter MAX_TAPS_LOG2   = `BDDA_TAPS_LOG2_MAX,  // filter taps up to 2^MAX_TAPS_LOG2
    parameter CLOCKS_PER_TICK = 100000  // sampling period in clocks (2 ms at 50 MHz); 0: tick_in
) (
    input  wire        clk,
    input  wire        rst,
    input  wire [15:0] cfg_feed,
    input  wire [ 3:0] cfg_taps_log2,
    input  wire        cycle_start,
    input  wire        tick_in,
    input  wire        blk_valid,
    output wire        blk_ready,
    input  wire [31:0] blk_x,
    input  wire [31:0] blk_y,
    input  wire [31:0] blk_z,
    input  wire        blk_last,
    output wire        out_valid,
    input  wire        out_ready,
    output wire [31:0] out_t,
    output wire [31:0] out_x,
    output wire [31:0] out_y,
    output wire [31:0] out_z,
    output wire [15:0] out_v,
    output wire [ 7:0] status,
    output wire [31:0] entries_written,
    output wire [31:0] underruns,
    output wire [31:0] rejected_blocks,
    output wire [31:0] tick_overruns,
    output wire [31:0] stream_overflows,
    output wire        idle,  // no state changes at the next edge but by the inputs (below)
    // MAIN is inside a block (the DDA steps it); low between blocks, where the firmware's MAIN
    // looks at commands (bdda_dpram_engine applies a feed override there)
    output wire        block_active
);
  // Sampling period: the timer interrupt of the DSP.
  reg timer_tick;
  generate
    if (CLOCKS_PER_TICK > 0) begin : g_timer
      localparam [31:0] LAST = CLOCKS_PER_TICK - 1;
      reg [31:0] count;
      always @(posedge clk) begin
        if (rst) begin
          count      <= 32'd0;
          timer_tick <= 1'b0;
        end else begin
          timer_tick <= count == LAST;
          count      <= count == LAST ? 32'd0 : count + 32'd1;
        end
      end
    end else begin : g_no_timer
      always @(posedge clk) timer_tick <= 1'b0;
    end
  endgenerate
  wire tick = timer_tick | tick_in;

  // MAIN: segment processor and DDA.
  wire start_valid;
  wire [31:0] start_x, start_y, start_z;
  wire seg_valid, seg_ready, seg_neg_x, seg_neg_y, seg_neg_z, seg_last, rejected, segment_idle;
  wire [15:0] seg_len;
  wire [14:0] seg_mag_x, seg_mag_y, seg_mag_z;
  bdda_segment segment (
      .clk        (clk),
      .rst        (rst),
      .blk_valid  (blk_valid),
      .blk_ready  (blk_ready),
      .blk_x      (blk_x),
      .blk_y      (blk_y),
      .blk_z      (blk_z),
      .blk_last   (blk_last),
      .start_valid(start_valid),
      .start_x    (start_x),
      .start_y    (start_y),
      .start_z    (start_z),
      .seg_valid  (seg_valid),
      .seg_ready  (seg_ready),
      .seg_len    (seg_len),
      .seg_mag_x  (seg_mag_x),
      .seg_mag_y  (seg_mag_y),
      .seg_mag_z  (seg_mag_z),
      .seg_neg_x  (seg_neg_x),
      .seg_neg_y  (seg_neg_y),
      .seg_neg_z  (seg_neg_z),
      .seg_last   (seg_last),
      .rejected   (rejected),
      .idle       (segment_idle)
  );

  wire can_write, step_valid, end_known;
  wire [5:0] step_code;
  bdda_dda dda (
      .clk       (clk),
      .rst       (rst),
      .seg_valid (seg_valid),
      .seg_ready (seg_ready),
      .seg_len   (seg_len),
      .seg_mag_x (seg_mag_x),
      .seg_mag_y (seg_mag_y),
      .seg_mag_z (seg_mag_z),
      .seg_neg_x (seg_neg_x),
      .seg_neg_y (seg_neg_y),
      .seg_neg_z (seg_neg_z),
      .seg_last  (seg_last),
      .can_write (can_write),
      .step_valid(step_valid),
      .step_code (step_code),
      .end_known (end_known),
      .busy      (block_active)
  );

  // Ring buffer. Entry n (n >= 1) sits at n mod B. MAIN may write entry n only while
  // n - r <= B - 1 (contract §5); r here is what the reader has consumed (<= the ISR's r).
  localparam [RING_LOG2:0] FULL = (1 << RING_LOG2) - 1;
  localparam [RING_LOG2-1:0] RING_ONE = 1;
  reg [31:0] written;
  reg [RING_LOG2-1:0] waddr;  // (written + 1) mod B
  reg [RING_LOG2:0] occupancy;  // written - consumed
  wire consume;
`ifdef BDDA_BREAK_RING_GUARD
  // Fault injection for the assertion test (tests/rtl/assertion_test.cmake): no flow control.
  assign can_write = 1'b1;
`else
  assign can_write = occupancy < FULL;
`endif

  always @(posedge clk) begin
    if (rst) begin
      written   <= 32'd0;
      waddr     <= RING_ONE;
      occupancy <= {(RING_LOG2 + 1) {1'b0}};
    end else begin
      if (step_valid) begin
        written <= written + 32'd1;
        waddr   <= waddr + RING_ONE;
      end
      if (step_valid && !consume) occupancy <= occupancy + {{RING_LOG2{1'b0}}, 1'b1};
      else if (!step_valid && consume) occupancy <= occupancy - {{RING_LOG2{1'b0}}, 1'b1};
    end
  end

  wire ring_re;
  wire [RING_LOG2-1:0] ring_raddr;
  wire [5:0] ring_rdata;
  bdda_sdp_ram #(
      .ADDR_W(RING_LOG2),
      .DATA_W(6)
  ) ring (
      .clk  (clk),
      .we   (step_valid),
      .waddr(waddr),
      .wdata(step_code),
      .re   (ring_re),
      .raddr(ring_raddr),
      .rdata(ring_rdata)
  );

  // ISR: feed filter, selection, samples.
  wire moving, done, cfg_error, isr_idle;
  bdda_isr #(
      .RING_LOG2    (RING_LOG2),
      .MAX_TAPS_LOG2(MAX_TAPS_LOG2)
  ) isr (
      .clk             (clk),
      .rst             (rst),
      .tick            (tick),
      .cycle_start     (cycle_start),
      .cfg_feed        (cfg_feed),
      .cfg_taps_log2   (cfg_taps_log2),
      .written         (written),
      .end_known       (end_known),
      .start_valid     (start_valid),
      .start_x         (start_x),
      .start_y         (start_y),
      .start_z         (start_z),
      .ring_re         (ring_re),
      .ring_raddr      (ring_raddr),
      .ring_rdata      (ring_rdata),
      .consume         (consume),
      .out_valid       (out_valid),
      .out_ready       (out_ready),
      .out_t           (out_t),
      .out_x           (out_x),
      .out_y           (out_y),
      .out_z           (out_z),
      .out_v           (out_v),
      .moving          (moving),
      .done            (done),
      .cfg_error       (cfg_error),
      .underruns       (underruns),
      .tick_overruns   (tick_overruns),
      .stream_overflows(stream_overflows),
      .idle            (isr_idle)
  );

`ifdef BDDA_ASSERTIONS
  // The ring's invariants (contract §5), checked every clock when verilated with --assert and
  // +define+BDDA_ASSERTIONS (testbench/CMakeLists.txt); not seen by synthesis or Icarus.
  //   1. never overwritten ahead of r: entry n is written only while n - consumed <= B - 1;
  //   2. r <= w: the ISR's r and r_raw never pass the entries written;
  //   3. no read of an unwritten entry: the reader fetches entry n only when n <= w.
  // The three are tested together first, so that a clock where all hold (every clock of a
  // correct design) costs one test; the assertions then name the one that failed.
  wire [31:0] consumed_now = isr.reader.consumed;
  wire [31:0] fetched_now = isr.reader.fetched;
  wire ring_ok = !step_valid || written + 32'd1 - consumed_now <= {{(31 - RING_LOG2) {1'b0}}, FULL};
  wire r_ok = isr.r <= written && isr.r_raw <= written;
  wire read_ok = !ring_re || fetched_now + 32'd1 <= written;
  always @(posedge clk) begin
    if (!rst && !(ring_ok && r_ok && read_ok)) begin
      assert (ring_ok)
      else $error("bdda_top: ring overwritten ahead of r: entry %0d written, %0d consumed",
                  written + 32'd1, consumed_now);
      assert (r_ok)
      else $error("bdda_top: r %0d or r_raw %0d beyond w %0d", isr.r, isr.r_raw, written);
      assert (read_ok)
      else $error("bdda_top: entry %0d read before it was written (w %0d)", fetched_now + 32'd1,
                  written);
    end
  end
`endif

  // Nothing changes at the next edge unless tick_in, cycle_start or a block handshake (blk_valid
  // && blk_ready) comes there, which a simulator that skips clocks up to the next tick checks
  // itself: MAIN waits for a block or for room in the ring, the ISR for a tick. No input enters
  // idle, so Verilator computes it once per clock from the registers, not also in its input
  // region (docs/fpga.md "Speed"). Only with ticks from tick_in: the internal timer counts every
  // clock.
  assign idle = CLOCKS_PER_TICK == 0 && segment_idle && isr_idle && !step_valid &&
      !(seg_valid && seg_ready);

  reg [31:0] rejected_count;
  always @(posedge clk) begin
    if (rst) rejected_count <= 32'd0;
    else if (rejected) rejected_count <= rejected_count + 32'd1;
  end

  assign rejected_blocks = rejected_count;
  assign entries_written = written;
  assign status = {
    cfg_error,
    stream_overflows != 32'd0,
    tick_overruns != 32'd0,
    rejected_count != 32'd0,
    underruns != 32'd0,
    end_known,
    done,
    moving
  };
endmodule

`default_nettype wire

// The ISR of contract §4-§5 in hardware: once per tick (sampling period) the feed filter and the
// selection, then the sample (t, R, v) on the output stream.
//   1. avail = (E ? L : w) - r_raw; v_raw = min(F, avail); underrun if !E and avail < F.
//   2. r_raw += v_raw; S += v_raw - hist[k]; hist[k] = v_raw; k = (k + 1) mod N.
//   3. t = frac + S; v = t >> n; frac = t & (N - 1); r += v.
//   4. R = buffer[r] (the reader walks to entry r), emit (t, R, v).
//   5. Motion ends after the tick in which r reaches L.
// L = w once E is set (MAIN writes nothing after its last block), so step 1 is w - r_raw.
// Each step is its own state with at most one adder, for the clock rate; a tick takes about
// v + 12 clocks. Ticks that arrive while one is in progress are queued (and counted as overruns),
// a sample the consumer has not taken yet holds the ISR (counted as a stream overflow): neither
// changes the samples, only their timing.
`default_nettype none

`include "bdda_limits.vh"  // BDDA_RING_LOG2, BDDA_TAPS_LOG2_MAX (firmware/bdda_limits.h)
module bdda_isr #(
    parameter RING_LOG2     = `BDDA_RING_LOG2,
    parameter MAX_TAPS_LOG2 = `BDDA_TAPS_LOG2_MAX
) (
    input  wire                 clk,
    input  wire                 rst,
    input  wire                 tick,
    input  wire                 cycle_start,    // host's cycle-start command (one clock)
    input  wire [         15:0] cfg_feed,       // F, BLU per tick, 1..`BDDA_FEED_MAX
    input  wire [          3:0] cfg_taps_log2,  // n, N = 2^n taps, 0..MAX_TAPS_LOG2
    input  wire [         31:0] written,        // w
    input  wire                 end_known,      // E
    input  wire                 start_valid,    // P0 from the segment processor
    input  wire [         31:0] start_x,
    input  wire [         31:0] start_y,
    input  wire [         31:0] start_z,
    output wire                 ring_re,
    output wire [RING_LOG2-1:0] ring_raddr,
    input  wire [          5:0] ring_rdata,
    output wire                 consume,
    // sample stream
    output reg                  out_valid,
    input  wire                 out_ready,
    output reg  [         31:0] out_t,
    output reg  [         31:0] out_x,
    output reg  [         31:0] out_y,
    output reg  [         31:0] out_z,
    output reg  [         15:0] out_v,
    // status
    output wire                 moving,
    output wire                 done,
    output reg                  cfg_error,
    output reg  [         31:0] underruns,
    output reg  [         31:0] tick_overruns,
    output reg  [         31:0] stream_overflows,
    // no state changes at the next edge unless a tick or a cycle start comes there (whoever
    // uses idle checks those): waiting for a tick (or done) with the reader at rest and no
    // sample waiting. No input enters it (docs/fpga.md "Speed").
    output wire                 idle
);
  localparam TAPS = 1 << MAX_TAPS_LOG2;
  localparam [31:0] HALF = 32'd1 << (RING_LOG2 - 1);  // B/2 entries start the motion
  localparam [3:0] ST_CLEAR = 4'd0,  // zero the speed history
  ST_ARMED = 4'd1,  // wait for cycle start and B/2 entries (or E)
  ST_READY = 4'd2,  // moving, wait for a tick
  ST_AVAIL = 4'd3,  // step 1
  ST_ADD = 4'd4,  // step 2: r_raw += v_raw, S += v_raw, hist[k] = v_raw
  ST_SUB = 4'd5,  // step 2: S -= old hist[k], k += 1
  ST_FRAC = 4'd6,  // step 3: t = frac + S
  ST_SHIFT = 4'd7,  // step 3: v = t >> n, frac = t & (N - 1)
  ST_SELECT = 4'd8,  // step 3: r += v
  ST_WALK = 4'd9,  // step 4: reader to entry r
  ST_EMIT = 4'd10,  // step 4: sample out
  ST_DONE = 4'd11;  // step 5

  reg [3:0] state;
  reg armed;
  reg [7:0] ticks_pending;
  reg [31:0] w_tick;  // w sampled at the start of the tick
  reg e_tick;  // E sampled with it
  reg [31:0] r_raw, r, avail;
  reg [15:0] v_raw, v, hist_old;
  reg [23:0] sum;  // S <= N * F < 2^23
  reg [23:0] t_acc;
  reg [MAX_TAPS_LOG2-1:0] frac, k;
  reg [MAX_TAPS_LOG2-1:0] clear_index;
  reg overflow_counted;
  reg [31:0] tick_count;

  wire [15:0] hist_rdata;
  wire hist_we = state == ST_CLEAR || state == ST_SUB;
  wire [MAX_TAPS_LOG2-1:0] hist_waddr = state == ST_CLEAR ? clear_index : k;
  wire [15:0] hist_wdata = state == ST_CLEAR ? 16'd0 : v_raw;

  bdda_sdp_ram #(
      .ADDR_W(MAX_TAPS_LOG2),
      .DATA_W(16)
  ) hist (
      .clk  (clk),
      .we   (hist_we),
      .waddr(hist_waddr),
      .wdata(hist_wdata),
      .re   (1'b1),
      .raddr(k),
      .rdata(hist_rdata)
  );

  wire reader_idle;
  wire [31:0] pos_x, pos_y, pos_z;
  wire [31:0] consumed;
  bdda_reader #(
      .RING_LOG2(RING_LOG2)
  ) reader (
      .clk       (clk),
      .rst       (rst),
      .load_start(start_valid),
      .start_x   (start_x),
      .start_y   (start_y),
      .start_z   (start_z),
      .target    (r),
      .ring_re   (ring_re),
      .ring_raddr(ring_raddr),
      .ring_rdata(ring_rdata),
      .consume   (consume),
      .consumed  (consumed),
      .idle      (reader_idle),
      .pos_x     (pos_x),
      .pos_y     (pos_y),
      .pos_z     (pos_z)
  );

  wire [MAX_TAPS_LOG2-1:0] taps_mask = ~({MAX_TAPS_LOG2{1'b1}} << cfg_taps_log2);
  localparam [15:0] FEED_MAX = `BDDA_FEED_MAX;  // F = 1..FEED_MAX (firmware/bdda_limits.h)
  // Registered: no output of the core is then combinational of an input, so that Verilator's
  // model has no input region to evaluate at every clock (docs/fpga.md "Speed"). status[7]
  // follows cfg_feed and cfg_taps_log2 one clock later; the check at the motion's start
  // (ST_ARMED) comes thousands of clocks after reset.
  always @(posedge clk)
    cfg_error <= cfg_feed == 16'd0 || cfg_feed > FEED_MAX || {28'd0, cfg_taps_log2} > MAX_TAPS_LOG2;
  assign moving = state >= ST_READY && state <= ST_EMIT;
  assign idle = (state == ST_ARMED || state == ST_DONE ||
                 (state == ST_READY && !(end_known && r == written))) &&
      ticks_pending == 8'd0 && reader_idle && !out_valid && !start_valid;
  assign done = state == ST_DONE;
  wire in_tick = state >= ST_AVAIL && state <= ST_EMIT;
  wire take_tick = ticks_pending != 8'd0 && (state == ST_READY || state == ST_ARMED);
  wire finished = e_tick && r == w_tick;
  // v = t >> n (contract §4 step 3), read in ST_SHIFT only (a function, not a wire of the input:
  // see cfg_error).
  function automatic [15:0] average(input [23:0] t, input [3:0] n);
    /* verilator lint_off UNUSEDSIGNAL */
    reg [23:0] shifted;  // bits 23..16 are 0: t < 2^16 N
    /* verilator lint_on UNUSEDSIGNAL */
    begin
      shifted = t >> n;
      average = shifted[15:0];  // v <= F (the average of v_raw <= F, plus frac < N)
    end
  endfunction

  always @(posedge clk) begin
    if (out_valid && out_ready) out_valid <= 1'b0;
    if (rst) begin
      state            <= ST_CLEAR;
      clear_index      <= {MAX_TAPS_LOG2{1'b0}};
      armed            <= 1'b0;
      ticks_pending    <= 8'd0;
      out_valid        <= 1'b0;
      underruns        <= 32'd0;
      tick_overruns    <= 32'd0;
      stream_overflows <= 32'd0;
      tick_count       <= 32'd0;
      overflow_counted <= 1'b0;
      r_raw            <= 32'd0;
      r                <= 32'd0;
      sum              <= 24'd0;
      frac             <= {MAX_TAPS_LOG2{1'b0}};
      k                <= {MAX_TAPS_LOG2{1'b0}};
      e_tick           <= 1'b0;
      w_tick           <= 32'd0;
    end else begin
      if (cycle_start) armed <= 1'b1;
      // Queue of ticks; one the ISR cannot start at once is an overrun.
      if (tick && state != ST_DONE) begin
        if (in_tick || ticks_pending != 8'd0) tick_overruns <= tick_overruns + 32'd1;
        if (!take_tick && ticks_pending != 8'hff) ticks_pending <= ticks_pending + 8'd1;
      end else if (take_tick) ticks_pending <= ticks_pending - 8'd1;
      case (state)
        ST_CLEAR: begin
          clear_index <= clear_index + 1'b1;
          if (clear_index == TAPS[MAX_TAPS_LOG2-1:0] - 1'b1) state <= ST_ARMED;
        end
        ST_ARMED:
        if (take_tick && armed && !cfg_error && (written >= HALF || end_known)) begin
          w_tick <= written;
          e_tick <= end_known;
          // An empty program (E with L = 0) has no ticks at all.
          state  <= end_known && written == 32'd0 ? ST_DONE : ST_AVAIL;
        end
        ST_READY:
        if (end_known && r == written) state <= ST_DONE;  // E came after r reached w
        else if (take_tick) begin
          w_tick <= written;
          e_tick <= end_known;
          state  <= ST_AVAIL;
        end
        ST_AVAIL: begin
          avail    <= w_tick - r_raw;
          hist_old <= hist_rdata;  // hist[k], read since k last changed
          state    <= ST_ADD;
        end
        ST_ADD: begin
          if (avail < {16'd0, cfg_feed}) begin
            v_raw <= avail[15:0];
            if (!e_tick) underruns <= underruns + 32'd1;
          end else v_raw <= cfg_feed;
          state <= ST_SUB;
        end
        ST_SUB: begin
          // hist[k] = v_raw is written in this state (hist_we), S += v_raw - old hist[k].
          r_raw <= r_raw + {16'd0, v_raw};
          sum   <= sum + {8'd0, v_raw} - {8'd0, hist_old};
          k     <= (k + 1'b1) & taps_mask;
          state <= ST_FRAC;
        end
        ST_FRAC: begin
          t_acc <= {{(24 - MAX_TAPS_LOG2) {1'b0}}, frac} + sum;
          state <= ST_SHIFT;
        end
        ST_SHIFT: begin
          v     <= average(t_acc, cfg_taps_log2);
          frac  <= t_acc[MAX_TAPS_LOG2-1:0] & taps_mask;
          state <= ST_SELECT;
        end
        ST_SELECT: begin
          r     <= r + {16'd0, v};
          state <= ST_WALK;
        end
        ST_WALK: if (reader_idle) state <= ST_EMIT;
        ST_EMIT:
        if (!out_valid || out_ready) begin
          out_valid        <= 1'b1;
          out_t            <= tick_count + 32'd1;
          out_x            <= pos_x;
          out_y            <= pos_y;
          out_z            <= pos_z;
`ifdef MUT_RTL_ISR_V_LOW_BIT  // mutation (docs/regress.md): the sample's v loses bit 0
          out_v            <= v & 16'hFFFE;
`else
          out_v            <= v;
`endif
          tick_count       <= tick_count + 32'd1;
          overflow_counted <= 1'b0;
          state            <= finished ? ST_DONE : ST_READY;
        end else if (!overflow_counted) begin
          stream_overflows <= stream_overflows + 32'd1;
          overflow_counted <= 1'b1;
        end
        default: ;  // ST_DONE
      endcase
    end
  end

  wire unused_ok = &{1'b0, consumed};
endmodule

`default_nettype wire

// bdda_dpram_engine: the DSP side of the DPRAM protocol (docs/dpram-protocol.md, the numbers from
// firmware/dpram_protocol.h through the generated bdda_dpram_protocol.vh) in hardware, doing
// what firmware/bdda.asm does, with bdda_top as the interpolator:
//   boot      DP_MAGIC = 0 first; status words, geometry, version, STATUS = READY; DP_MAGIC
//             last; notice READY.
//   start     INT_R -> read 0xFFF (clears INT_R); DP_CMD_START: take semaphore DP_SEM_PARAMS,
//             read P0, F, n, NBLOCKS, release; check (n > 10 or F = 0: DP_E_PARAM; F > DP_FEED_MAX
//             or F (N + 1) / 2 > B - 1: DP_E_FEED_BUDGET); release the core from reset, P0 as
//             the first beat of its block stream, cycle start, STATUS = FILLING.
//   motion    blocks from the block ring into the core (slot words, then DP_BLK_RD); the core's
//             samples into the sample ring (slot words, DP_SMP_WR, DP_TICKS, notice SAMPLES);
//             STATUS = MOVING when the core starts moving, DONE after the last sample.
//   errors    DP_ERROR, DP_ERROR_ARG, STATUS = ERROR, notice ERROR, then no more samples:
//             a block the core rejects (|d| > 32767): DP_E_BLOCK_OVERSIZE, arg = block index;
//             a full sample ring: DP_E_SAMPLE_OVERFLOW, arg = DP_SMP_WR; a block ring pointer
//             beyond the slots or a block past NBLOCKS: DP_E_BLOCK_STREAM; DP_CMD_ABORT:
//             DP_E_ABORTED; any other command DP_E_COMMAND.
//   feed      DP_CMD_FEED during motion: take DP_SEM_PARAMS, read DP_PAR_FEED, release; then,
//             as the firmware's MAIN calls service_command only between blocks (next_block,
//             and after each IDLE wake-up while it waits), the new F waits until the core's
//             MAIN is between blocks (!core_block_active) and no tick's sample is
//             outstanding (the firmware's MAIN never runs inside its ISR) and is checked as at cycle
//             start (F = 0: DP_E_PARAM; F > DP_FEED_MAX or F (N + 1) / 2 > B - 1:
//             DP_E_FEED_BUDGET, argument 0) and becomes the core's F; the core reads F in each
//             tick's step 1, so it applies from the next tick, as the firmware's ISR reads
//             v_feed. Underruns of the core are mirrored into DP_UNDERRUNS (saturating) and
//             DP_ERROR = DP_E_UNDERRUN while no fatal error was seen.
// Like the firmware's IDLE, an empty block ring is polled again only after the next tick.
// `idle`: nothing to do until the next tick or INT_R, and the core has been quiet (no entry
// written, no block taken): for SHORT_QUIET clocks once this tick's sample has been taken (the
// ISR is back waiting; the segment processor's longest silent stretch, a block's set-up, is about
// 40 clocks), else for 2^QUIET_LOG2 = 2B clocks (longer than any tick's ISR work, F + 12 clocks
// with F <= B - 1 by the ring bound F (N + 1) / 2 <= B - 1 the engine checks, and than the
// history clear after reset, 2^MAX_TAPS_LOG2 clocks). Once a tick has been queued (core
// status bit 5) always the long one. A simulator may skip clocks while idle is high: the design
// does not change state until tick or int_r.
`default_nettype none
`include "bdda_limits.vh"  // BDDA_RING_LOG2, BDDA_TAPS_LOG2_MAX (firmware/bdda_limits.h)
`include "bdda_dpram_protocol.vh"

module bdda_dpram_engine #(
    parameter RING_LOG2  = `BDDA_RING_LOG2,  // the core's ring buffer, B = 2^RING_LOG2 (feed budget)
    parameter QUIET_LOG2 = `BDDA_RING_LOG2 + 1,
    parameter SHORT_QUIET = 128
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        tick,   // one clock per sampling period (synchronised)
    input  wire        int_r,  // INT_R asserted (synchronised)
    // to the SRAM port controller
    output reg         req,
    output reg         req_we,
    output reg         req_sem,
    output reg  [11:0] req_addr,
    output reg  [15:0] req_wdata,
    input  wire        ack,
    input  wire [15:0] rdata,
    input  wire        port_active,
    // to the core
    output reg         core_rst,
    output reg  [15:0] cfg_feed,
    output reg  [ 3:0] cfg_taps_log2,
    output reg         cycle_start,
    output wire        blk_valid,
    input  wire        blk_ready,
    output reg  [31:0] blk_x,
    output reg  [31:0] blk_y,
    output reg  [31:0] blk_z,
    output reg         blk_last,
    input  wire        out_valid,
    output wire        out_ready,
    input  wire [31:0] out_t,
    input  wire [31:0] out_x,
    input  wire [31:0] out_y,
    input  wire [31:0] out_z,
    input  wire [15:0] out_v,
    input  wire        core_moving,
    input  wire        core_done,
    input  wire        core_tick_overrun,
    input  wire        core_block_active,  // the core's MAIN is inside a block
    input  wire [31:0] entries_written,
    input  wire [31:0] underruns,
    input  wire [31:0] rejected_blocks,
    // state, for the wrapper and the waves
    output reg  [15:0] dp_status,
    output reg  [15:0] dp_error,
    output wire        idle
);
  localparam [5:0]
      S_BOOT = 6'd0, S_WAIT_START = 6'd1, S_START_CMD = 6'd2, S_SEM_REQ = 6'd3,
      S_SEM_POLL = 6'd4, S_SEM_CHECK = 6'd5, S_PAR_READ = 6'd6, S_PAR_STORE = 6'd7,
      S_SEM_FREE = 6'd8, S_CHECK = 6'd9, S_RUN = 6'd10, S_DISPATCH = 6'd11, S_ACCESS = 6'd12,
      S_ACC_WAIT = 6'd13, S_FATAL = 6'd14, S_FATAL_ARG = 6'd15, S_FATAL_STATUS = 6'd16,
      S_FATAL_NOTE = 6'd17, S_HALT = 6'd18, S_CMD = 6'd19, S_HALT_CMD = 6'd20,
      S_BLK_OCC = 6'd21, S_BLK_READ = 6'd22, S_BLK_STORE = 6'd23, S_BLK_POST = 6'd24,
      S_END_CHECK = 6'd25, S_SMP_CHECK = 6'd26, S_SMP_WRITE = 6'd27, S_SMP_POST = 6'd28,
      S_SMP_TICKS_LO = 6'd29, S_SMP_TICKS_HI = 6'd30, S_SMP_NOTE = 6'd31, S_DONE_STATUS = 6'd32,
      S_DONE_NOTE = 6'd33, S_FINISHED = 6'd34, S_BOOT_NEXT = 6'd35, S_FEED_STORE = 6'd36,
      S_FEED_CHECK = 6'd37, S_FEED_HELD = 6'd38;

  localparam [15:0] BLK_MASK = `DP_BLK_RING_SLOTS - 16'd1;
  localparam [15:0] SMP_MASK = `DP_SMP_RING_SLOTS - 16'd1;
  localparam [31:0] LAG_MAX = 32'd2 * ((32'd1 << RING_LOG2) - 32'd1);  // 2 (B - 1)
  localparam [3:0] BOOT_LAST = 4'd15;
  localparam [QUIET_LOG2:0] QUIET_FULL = {1'b1, {QUIET_LOG2{1'b0}}};

  // DPRAM word addresses are 12 bits; the protocol's constants are 16.
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic [11:0] word(input [15:0] a);
    word = a[11:0];
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  localparam [15:0] PAR_FEED = `DP_PAR_FEED - `DP_PAR_FIRST;
  localparam [15:0] PAR_TAPS = `DP_PAR_TAPS_LOG2 - `DP_PAR_FIRST;

  // Boot writes in the firmware's order: DP_MAGIC = 0 first, DP_MAGIC = 0xDDA5 and the notice last.
  reg [15:0] boot_addr, boot_data;
  reg [3:0] boot_i;
  always @(*) begin
    case (boot_i)
      4'd0:    begin boot_addr = `DP_MAGIC;        boot_data = 16'd0;                end
      4'd1:    begin boot_addr = `DP_ERROR;        boot_data = 16'd0;                end
      4'd2:    begin boot_addr = `DP_ERROR_ARG;    boot_data = 16'd0;                end
      4'd3:    begin boot_addr = `DP_UNDERRUNS;    boot_data = 16'd0;                end
      4'd4:    begin boot_addr = `DP_TICKS_LO;     boot_data = 16'd0;                end
      4'd5:    begin boot_addr = `DP_TICKS_HI;     boot_data = 16'd0;                end
      4'd6:    begin boot_addr = `DP_BLK_RD;       boot_data = 16'd0;                end
      4'd7:    begin boot_addr = `DP_SMP_WR;       boot_data = 16'd0;                end
      4'd8:    begin boot_addr = `DP_BLK_BASE;     boot_data = `DP_BLK_RING_BASE;    end
      4'd9:    begin boot_addr = `DP_BLK_SLOTS;    boot_data = `DP_BLK_RING_SLOTS;   end
      4'd10:   begin boot_addr = `DP_SMP_BASE;     boot_data = `DP_SMP_RING_BASE;    end
      4'd11:   begin boot_addr = `DP_SMP_SLOTS;    boot_data = `DP_SMP_RING_SLOTS;   end
      4'd12:   begin boot_addr = `DP_VERSION;      boot_data = `DP_VERSION_VALUE;    end
      4'd13:   begin boot_addr = `DP_STATUS;       boot_data = `DP_ST_READY;         end
      4'd14:   begin boot_addr = `DP_MAGIC;        boot_data = `DP_MAGIC_VALUE;      end
      default: begin boot_addr = `DP_MBOX_TO_HOST; boot_data = `DP_NOTE_READY;       end
    endcase
  end

  reg [5:0] state, ret;
  reg [15:0] par[0:9];
  reg [3:0] par_i;
  reg [2:0] blk_i;
  reg [2:0] smp_i;
  reg [15:0] blk_w[0:5];
  reg [31:0] nblocks, blocks_read, blocks_handed;
  reg [15:0] blk_rd, smp_wr;
  reg blk_full, p0_sent, blk_wait_tick, end_checked, underrun_error_due;
  reg [31:0] underruns_posted;
  reg [31:0] smp_t, smp_x, smp_y, smp_z;
  reg [15:0] smp_v;
  reg take_sample;
  reg reload_feed;  // the semaphore states serve DP_CMD_FEED, not DP_CMD_START
  reg feed_pending;  // a new F read, to apply between blocks
  reg sampled_since_tick;  // the ISR has emitted this tick's sample
  // The firmware's MAIN runs only while its ISR does not: a block boundary reached inside a
  // tick is seen by service_command after the ISR has posted the tick's sample. So the new F
  // is checked only once MAIN has been between blocks since it was read (feed_boundary) and no
  // tick's sample is outstanding (tick_open: a tick came while moving, its sample not yet
  // taken; out_valid: one offered, not yet posted); a fatal DP_E_FEED_BUDGET then comes after
  // the same samples as on the DSP (docs/fpga.md, feed override).
  reg feed_boundary;
  reg tick_open;
  reg [15:0] fatal_code, fatal_arg;
  reg [31:0] entries_seen;
  // Which block the core rejected: the segment processor checks a block two clocks after taking
  // it and may take the next one on the clock its counter shows the rejection.
  reg [15:0] index_cur, index_prev, reject_index;
  reg handed_last_clock, reject_seen;
  reg [QUIET_LOG2:0] quiet;

  wire [15:0] taps_word = par[PAR_TAPS[3:0]];
  wire [15:0] feed_word = par[PAR_FEED[3:0]];
  // F (N + 1) = (F << n) + F, for F <= DP_FEED_MAX < 2^15 and n <= 15: below 2^31.
  wire [31:0] lag2 = ({17'd0, feed_word[14:0]} << taps_word[3:0]) + {17'd0, feed_word[14:0]};
  // The budget check, registered: it is ready a clock after `par` changes, and both states that
  // read it (S_CHECK, S_FEED_CHECK) come at least two clocks after the last write of `par`
  // (S_PAR_STORE or S_FEED_STORE, then S_SEM_FREE and its S_ACCESS). Combinational, the shift,
  // the 32-bit carry chain and the compare sat in front of every enable of the state machine,
  // the board top's critical path (docs/fpga.md, "Synthesis, place and route").
  reg over_budget;
  always @(posedge clk) over_budget <= feed_word > `DP_FEED_MAX || lag2 > LAG_MAX;
  wire [15:0] blk_occupancy = rdata - blk_rd;
  wire [15:0] smp_occupancy = smp_wr - rdata;
  wire [15:0] blk_slot = `DP_BLK_RING_BASE + (((blk_rd & BLK_MASK) << 2) + ((blk_rd & BLK_MASK) << 1));
  wire [15:0] smp_slot = `DP_SMP_RING_BASE + ((smp_wr & SMP_MASK) << 3);
  wire [15:0] underruns_word = underruns > 32'hffff ? 16'hffff : underruns[15:0];

  reg [15:0] smp_word;
  always @(*) begin
    case (smp_i)
      3'd0: smp_word = smp_x[15:0];
      3'd1: smp_word = smp_x[31:16];
      3'd2: smp_word = smp_y[15:0];
      3'd3: smp_word = smp_y[31:16];
      3'd4: smp_word = smp_z[15:0];
      3'd5: smp_word = smp_z[31:16];
      3'd6: smp_word = smp_v;
      default: smp_word = smp_t[15:0];
    endcase
  end

  // Mutation switches of `bdda regress --mutations` (docs/regress.md "Mutation score"): each is
  // off unless the simulation gets the plusarg of its name (BDDA_MUTATION=MUT_FPGA_...); the
  // synthesized design never has them.
`ifdef SYNTHESIS
  wire mut_no_stream_check = 1'b0;
  wire mut_underrun_unreported = 1'b0;
`else
  reg mut_no_stream_check, mut_underrun_unreported;
  initial begin
    mut_no_stream_check = 1'b0;
    mut_underrun_unreported = 1'b0;
    if ($test$plusargs("MUT_FPGA_NO_STREAM_CHECK")) mut_no_stream_check = 1'b1;
    if ($test$plusargs("MUT_FPGA_UNDERRUN_UNREPORTED")) mut_underrun_unreported = 1'b1;
  end
`endif

  // What the dispatcher would do next (in priority order).
  wire running = !core_rst;
  wire do_reject = running && reject_seen;
  wire do_feed = running && feed_pending && (feed_boundary || !core_block_active) && !tick_open &&
      !out_valid;
  wire do_moving = running && core_moving && dp_status == `DP_ST_FILLING;
  wire do_underrun = running && underruns != underruns_posted;
  wire do_sample = running && out_valid;
  wire do_done = running && core_done && !out_valid;
  wire do_block = running && !blk_full && blocks_read != nblocks && !blk_wait_tick;
  wire do_end_check = running && blocks_read == nblocks && !end_checked && !blk_full;
  wire dispatch_work = do_reject || do_feed || do_moving || do_underrun || do_sample || do_done || int_r ||
      do_block || do_end_check || underrun_error_due;
  wire waiting = (state == S_DISPATCH && !dispatch_work) ||
      ((state == S_WAIT_START || state == S_HALT || state == S_FINISHED) && !int_r);

  assign blk_valid = blk_full;
  assign out_ready = take_sample;
  localparam [QUIET_LOG2:0] QUIET_SHORT = SHORT_QUIET;
  // `waiting` and the activity terms are this clock's, quiet counts the clocks before it.
  wire quiet_now = waiting && !tick && entries_written == entries_seen && !(blk_valid && blk_ready);
  assign idle = quiet_now && (quiet == QUIET_FULL ||
      (sampled_since_tick && !core_tick_overrun && quiet >= QUIET_SHORT));

  // Starts one DPRAM access; the state machine continues in `next` once it has completed.
  task automatic access(input we, input sem, input [15:0] addr, input [15:0] data,
                        input [5:0] next);
    begin
      req_we    <= we;
      req_sem   <= sem;
      req_addr  <= word(addr);
      req_wdata <= data;
      ret       <= next;
      state     <= S_ACCESS;
    end
  endtask

  task automatic fatal(input [15:0] code, input [15:0] arg);
    begin
      fatal_code <= code;
      fatal_arg  <= arg;
      state      <= S_FATAL;
    end
  endtask

  always @(posedge clk) begin
    req         <= 1'b0;
    cycle_start <= 1'b0;
    take_sample <= 1'b0;
    handed_last_clock <= blk_valid && blk_ready && p0_sent;
    if (blk_valid && blk_ready) begin
      blk_full <= 1'b0;
      if (p0_sent) begin
        blocks_handed <= blocks_handed + 32'd1;
        index_prev    <= index_cur;
        index_cur     <= blocks_handed[15:0];
      end
      p0_sent <= 1'b1;
    end
    if (!reject_seen && rejected_blocks != 32'd0) begin
      reject_seen  <= 1'b1;
      reject_index <= handed_last_clock ? index_prev : index_cur;
    end
    if (tick) blk_wait_tick <= 1'b0;
    if (tick) sampled_since_tick <= 1'b0;
    else if (take_sample) sampled_since_tick <= 1'b1;
    if (tick && core_moving) tick_open <= 1'b1;
    else if (take_sample || !core_moving) tick_open <= 1'b0;
    if (feed_pending && !core_block_active) feed_boundary <= 1'b1;
    entries_seen <= entries_written;
    if (!quiet_now) quiet <= {(QUIET_LOG2 + 1) {1'b0}};
    else if (quiet != QUIET_FULL) quiet <= quiet + 1'b1;
    if (rst) begin
      state            <= S_BOOT;
      ret              <= S_BOOT;
      boot_i           <= 4'd0;
      core_rst         <= 1'b1;
      cfg_feed         <= 16'd0;
      cfg_taps_log2    <= 4'd0;
      blk_full         <= 1'b0;
      p0_sent          <= 1'b0;
      blk_wait_tick    <= 1'b0;
      end_checked      <= 1'b0;
      underrun_error_due <= 1'b0;
      reload_feed      <= 1'b0;
      feed_pending     <= 1'b0;
      blocks_read      <= 32'd0;
      blocks_handed    <= 32'd0;
      index_cur        <= 16'd0;
      index_prev       <= 16'd0;
      reject_index     <= 16'd0;
      handed_last_clock <= 1'b0;
      reject_seen      <= 1'b0;
      nblocks          <= 32'd0;
      blk_rd           <= 16'd0;
      smp_wr           <= 16'd0;
      underruns_posted <= 32'd0;
      dp_status        <= `DP_ST_BOOT;
      dp_error         <= `DP_E_NONE;
      quiet            <= {(QUIET_LOG2 + 1) {1'b0}};
      sampled_since_tick <= 1'b0;
      tick_open        <= 1'b0;
      feed_boundary    <= 1'b0;
      req_we           <= 1'b0;
      req_sem          <= 1'b0;
      req_addr         <= 12'd0;
      req_wdata        <= 16'd0;
    end else begin
      case (state)
        S_ACCESS:
        if (!port_active) begin
          req   <= 1'b1;
          state <= S_ACC_WAIT;
        end
        S_ACC_WAIT: if (ack) state <= ret;

        // ---- boot ----
        S_BOOT: access(1'b1, 1'b0, boot_addr, boot_data, S_BOOT_NEXT);
        S_BOOT_NEXT:
        if (boot_i == BOOT_LAST) begin
          dp_status <= `DP_ST_READY;
          state     <= S_WAIT_START;
        end else begin
          boot_i <= boot_i + 4'd1;
          state  <= S_BOOT;
        end

        // ---- cycle start and parameters ----
        S_WAIT_START: if (int_r) access(1'b0, 1'b0, `DP_MBOX_TO_DSP, 16'd0, S_START_CMD);
        S_START_CMD:
        if (rdata == `DP_CMD_START) state <= S_SEM_REQ;
        else if (rdata == `DP_CMD_ABORT) fatal(`DP_E_ABORTED, 16'd0);
        else fatal(`DP_E_COMMAND, 16'd0);
        S_SEM_REQ: access(1'b1, 1'b1, `DP_SEM_PARAMS, 16'd0, S_SEM_POLL);
        S_SEM_POLL: access(1'b0, 1'b1, `DP_SEM_PARAMS, 16'd0, S_SEM_CHECK);
        S_SEM_CHECK:
        if (rdata[0]) state <= S_SEM_POLL;  // the host holds it: ask again
        else if (reload_feed) access(1'b0, 1'b0, `DP_PAR_FEED, 16'd0, S_FEED_STORE);
        else begin
          par_i <= 4'd0;
          state <= S_PAR_READ;
        end
        S_PAR_READ: access(1'b0, 1'b0, `DP_PAR_FIRST + {12'd0, par_i}, 16'd0, S_PAR_STORE);
        S_PAR_STORE: begin
          par[par_i] <= rdata;
          par_i      <= par_i + 4'd1;
          state      <= par_i == 4'd9 ? S_SEM_FREE : S_PAR_READ;
        end
        S_SEM_FREE: access(1'b1, 1'b1, `DP_SEM_PARAMS, 16'd1, reload_feed ? S_FEED_HELD : S_CHECK);
        S_CHECK:
        if (taps_word > `DP_TAPS_LOG2_MAX || feed_word == 16'd0) fatal(`DP_E_PARAM, 16'd0);
        else if (over_budget) fatal(`DP_E_FEED_BUDGET, 16'd0);
        else begin
          cfg_feed      <= feed_word;
          cfg_taps_log2 <= taps_word[3:0];
          nblocks       <= {par[9], par[8]};
          blk_x         <= {par[1], par[0]};
          blk_y         <= {par[3], par[2]};
          blk_z         <= {par[5], par[4]};
          blk_last      <= {par[9], par[8]} == 32'd0;
          core_rst      <= 1'b0;
          state         <= S_RUN;
        end
        S_RUN: begin
          blk_full    <= 1'b1;  // P0, the first beat of the block stream
          cycle_start <= 1'b1;
          dp_status   <= `DP_ST_FILLING;
          access(1'b1, 1'b0, `DP_STATUS, `DP_ST_FILLING, S_DISPATCH);
        end

        // ---- motion: one job at a time, samples and errors first ----
        S_DISPATCH:
        if (do_reject) fatal(`DP_E_BLOCK_OVERSIZE, reject_index);
        else if (do_feed) state <= S_FEED_CHECK;
        else if (do_moving) begin
          dp_status <= `DP_ST_MOVING;
          access(1'b1, 1'b0, `DP_STATUS, `DP_ST_MOVING, S_DISPATCH);
        end else if (do_underrun) begin
          underruns_posted <= underruns;
          underrun_error_due <= dp_error == `DP_E_NONE && !mut_underrun_unreported;
          access(1'b1, 1'b0, `DP_UNDERRUNS, underruns_word, S_DISPATCH);
        end else if (underrun_error_due) begin
          underrun_error_due <= 1'b0;
          dp_error <= `DP_E_UNDERRUN;
          access(1'b1, 1'b0, `DP_ERROR, `DP_E_UNDERRUN, S_DISPATCH);
        end else if (do_sample) begin
          smp_t       <= out_t;
          smp_x       <= out_x;
          smp_y       <= out_y;
          smp_z       <= out_z;
          smp_v       <= out_v;
          take_sample <= 1'b1;
          access(1'b0, 1'b0, `DP_SMP_RD, 16'd0, S_SMP_CHECK);
        end else if (do_done) state <= S_DONE_STATUS;
        else if (int_r) access(1'b0, 1'b0, `DP_MBOX_TO_DSP, 16'd0, S_CMD);
        else if (do_block) access(1'b0, 1'b0, `DP_BLK_WR, 16'd0, S_BLK_OCC);
        else if (do_end_check) access(1'b0, 1'b0, `DP_BLK_WR, 16'd0, S_END_CHECK);

        S_CMD:
        if (rdata == `DP_CMD_ABORT) fatal(`DP_E_ABORTED, 16'd0);
        else if (rdata == `DP_CMD_FEED) begin
          reload_feed <= 1'b1;
          state       <= S_SEM_REQ;
        end else fatal(`DP_E_COMMAND, 16'd0);

        // ---- feed override (firmware: service_command, check_feed) ----
        S_FEED_STORE: begin
          par[PAR_FEED[3:0]] <= rdata;
          state              <= S_SEM_FREE;
        end
        S_FEED_HELD: begin  // read; applied by the dispatcher between blocks
          reload_feed  <= 1'b0;
          feed_pending <= 1'b1;
          state        <= S_DISPATCH;
        end
        S_FEED_CHECK: begin
          feed_pending  <= 1'b0;
          feed_boundary <= 1'b0;
          if (feed_word == 16'd0) fatal(`DP_E_PARAM, 16'd0);
          else if (over_budget) fatal(`DP_E_FEED_BUDGET, 16'd0);
          else begin
            cfg_feed <= feed_word;
            state    <= S_DISPATCH;
          end
        end

        // ---- block intake ----
        S_BLK_OCC:
        if (blk_occupancy == 16'd0) begin
          blk_wait_tick <= 1'b1;
          state         <= S_DISPATCH;
        end else if (blk_occupancy > `DP_BLK_RING_SLOTS && !mut_no_stream_check)
          fatal(`DP_E_BLOCK_STREAM, blk_rd);
        else begin
          blk_i <= 3'd0;
          state <= S_BLK_READ;
        end
        S_BLK_READ: access(1'b0, 1'b0, blk_slot + {13'd0, blk_i}, 16'd0, S_BLK_STORE);
        S_BLK_STORE: begin
          blk_w[blk_i] <= rdata;
          blk_i        <= blk_i + 3'd1;
          state        <= blk_i == 3'd5 ? S_BLK_POST : S_BLK_READ;
        end
        S_BLK_POST: begin  // the slot is read: hand it back, then offer it to the core
          blk_rd      <= blk_rd + 16'd1;
          blocks_read <= blocks_read + 32'd1;
          blk_x       <= {blk_w[1], blk_w[0]};
          blk_y       <= {blk_w[3], blk_w[2]};
          blk_z       <= {blk_w[5], blk_w[4]};
          blk_last    <= blocks_read + 32'd1 == nblocks;
          blk_full    <= 1'b1;
          access(1'b1, 1'b0, `DP_BLK_RD, blk_rd + 16'd1, S_DISPATCH);
        end
        S_END_CHECK: begin  // a block past NBLOCKS breaks the stream
          end_checked <= 1'b1;
          if (blk_occupancy != 16'd0 && !mut_no_stream_check) fatal(`DP_E_BLOCK_STREAM, blk_rd);
          else state <= S_DISPATCH;
        end

        // ---- sample posting ----
        S_SMP_CHECK:
        if (smp_occupancy >= `DP_SMP_RING_SLOTS) fatal(`DP_E_SAMPLE_OVERFLOW, smp_wr);
        else begin
          smp_i <= 3'd0;
          state <= S_SMP_WRITE;
        end
        S_SMP_WRITE: begin
          smp_i <= smp_i + 3'd1;
          access(1'b1, 1'b0, smp_slot + {13'd0, smp_i}, smp_word,
                 smp_i == 3'd7 ? S_SMP_POST : S_SMP_WRITE);
        end
        S_SMP_POST: begin  // the slot is complete: post it
          smp_wr <= smp_wr + 16'd1;
          access(1'b1, 1'b0, `DP_SMP_WR, smp_wr + 16'd1, S_SMP_TICKS_LO);
        end
        S_SMP_TICKS_LO: access(1'b1, 1'b0, `DP_TICKS_LO, smp_t[15:0], S_SMP_TICKS_HI);
        S_SMP_TICKS_HI: access(1'b1, 1'b0, `DP_TICKS_HI, smp_t[31:16], S_SMP_NOTE);
        S_SMP_NOTE:
        if (core_done) state <= S_DONE_STATUS;
        else access(1'b1, 1'b0, `DP_MBOX_TO_HOST, `DP_NOTE_SAMPLES, S_DISPATCH);
        S_DONE_STATUS: begin
          dp_status <= `DP_ST_DONE;
          access(1'b1, 1'b0, `DP_STATUS, `DP_ST_DONE, S_DONE_NOTE);
        end
        S_DONE_NOTE: access(1'b1, 1'b0, `DP_MBOX_TO_HOST, `DP_NOTE_DONE, S_FINISHED);

        // ---- faults: the code, its argument, status ERROR, notice; nothing moves after ----
        S_FATAL: begin
          dp_error <= fatal_code;
          access(1'b1, 1'b0, `DP_ERROR, fatal_code, S_FATAL_ARG);
        end
        S_FATAL_ARG: access(1'b1, 1'b0, `DP_ERROR_ARG, fatal_arg, S_FATAL_STATUS);
        S_FATAL_STATUS: begin
          dp_status <= `DP_ST_ERROR;
          access(1'b1, 1'b0, `DP_STATUS, `DP_ST_ERROR, S_FATAL_NOTE);
        end
        S_FATAL_NOTE: access(1'b1, 1'b0, `DP_MBOX_TO_HOST, `DP_NOTE_ERROR, S_HALT);

        // After DONE or an error: keep clearing INT_R (the command is ignored).
        S_HALT, S_FINISHED:
        if (int_r) access(1'b0, 1'b0, `DP_MBOX_TO_DSP, 16'd0, S_HALT_CMD);
        S_HALT_CMD: state <= dp_status == `DP_ST_DONE ? S_FINISHED : S_HALT;
        default: state <= S_HALT;
      endcase
    end
  end

  wire unused_ok = &{1'b0, taps_word[15:4], feed_word[15:12]};
endmodule

`default_nettype wire

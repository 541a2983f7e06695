#include "host/host.h"

#include <algorithm>
#include <utility>

#include "dpram_protocol.h"
#include "idt7024/dpram_access.h"

namespace bdda::sc {

using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;
namespace dp = bdda::dpram;

namespace {
constexpr unsigned kSemParams = DP_SEM_WINDOW + DP_SEM_PARAMS;
}

const char* to_string(HostStop s) {
  switch (s) {
    case HostStop::running:
      return "running";
    case HostStop::done:
      return "done";
    case HostStop::dsp_error:
      return "dsp error";
    case HostStop::dsp_not_ready:
      return "dsp not ready";
    case HostStop::version_mismatch:
      return "protocol version mismatch";
    case HostStop::bad_geometry:
      return "bad ring geometry";
    case HostStop::semaphore_timeout:
      return "parameter semaphore timeout";
    case HostStop::ring_pointer:
      return "ring pointer out of range";
    case HostStop::sample_sequence:
      return "sample sequence broken";
    case HostStop::stalled:
      return "dsp stalled";
  }
  return "?";
}

Host::Host(sc_core::sc_module_name name, HostConfig config, MotionProgram program)
    : sc_module(name),
      socket("socket"),
      int_l("int_l"),
      config_(std::move(config)),
      program_(std::move(program)) {
  SC_HAS_PROCESS(Host);
  SC_THREAD(run);
}

void Host::access(tlm::tlm_command cmd, unsigned word, uint16_t& value) {
  DpramAccess timing;
  timing.hold = config_.isa_access;
  timing.clock = config_.isa_clock;
  sc_time delay = SC_ZERO_TIME;
  const uint16_t bus = dpram_word_access(socket, tx_, cmd, 2ull * word, value, timing, delay);
  if (tx_.is_response_error()) {
    SC_REPORT_ERROR(name(), ("DPRAM access failed: " + tx_.get_response_string()).c_str());
  }
  ++report_.accesses;
  report_.busy_time += timing.busy_wait;
  value = bus;
  wait(delay);
}

uint16_t Host::read(unsigned word) {
  uint16_t value = 0;
  access(tlm::TLM_READ_COMMAND, word, value);
  return value;
}

void Host::write(unsigned word, uint16_t value) {
  access(tlm::TLM_WRITE_COMMAND, word, value);
}

void Host::release_parameters() {
  write(kSemParams, 1);
}

void Host::stop(HostStop why, std::string detail) {
  report_.stop = why;
  report_.detail = std::move(detail);
  report_.end_time = sc_core::sc_time_stamp();
}

bool Host::wait_for_dsp() {
  const sc_time deadline = sc_core::sc_time_stamp() + config_.boot_timeout;
  while (read(DP_MAGIC) != dp::kMagic) {
    if (sc_core::sc_time_stamp() >= deadline) {
      stop(HostStop::dsp_not_ready, "no magic word within " + config_.boot_timeout.to_string());
      return false;
    }
    wait(config_.poll_interval);
  }
  const uint16_t version = read(DP_VERSION);
  if (version != dp::kVersion) {
    stop(HostStop::version_mismatch, "DSP speaks version " + std::to_string(version));
    return false;
  }
  return check_geometry();
}

bool Host::check_geometry() {
  Geometry& g = geometry_;
  g.blk_base = read(DP_BLK_BASE);
  g.blk_slots = read(DP_BLK_SLOTS);
  g.smp_base = read(DP_SMP_BASE);
  g.smp_slots = read(DP_SMP_SLOTS);
  const auto fits = [](unsigned base, unsigned slots, unsigned words) {
    return dp::is_power_of_two(slots) && slots <= 32768 && base > DP_PAR_LAST &&
           base + slots * words <= DP_MBOX_TO_HOST;
  };
  const bool disjoint = g.blk_base + g.blk_slots * DP_BLK_WORDS <= g.smp_base ||
                        g.smp_base + g.smp_slots * DP_SMP_WORDS <= g.blk_base;
  if (!fits(g.blk_base, g.blk_slots, DP_BLK_WORDS) ||
      !fits(g.smp_base, g.smp_slots, DP_SMP_WORDS) || !disjoint) {
    stop(HostStop::bad_geometry,
         "blocks " + std::to_string(g.blk_slots) + " at " + std::to_string(g.blk_base) +
             ", samples " + std::to_string(g.smp_slots) + " at " + std::to_string(g.smp_base));
    return false;
  }
  return true;
}

bool Host::acquire_parameters() {
  const sc_time deadline = sc_core::sc_time_stamp() + config_.semaphore_timeout;
  write(kSemParams, 0);  // request
  while (read(kSemParams) != 0) {
    if (sc_core::sc_time_stamp() >= deadline) {
      write(kSemParams, 1);  // withdraw the request
      stop(HostStop::semaphore_timeout, "parameter semaphore held by the DSP");
      return false;
    }
    wait(config_.semaphore_retry);
  }
  return true;
}

bool Host::send_parameters() {
  if (!acquire_parameters()) return false;
  // Fault injection: the command first, the words while the DSP already waits for semaphore 0.
  if (config_.command_inside_semaphore) {
    write(DP_MBOX_TO_DSP, config_.start_command);
    wait(config_.semaphore_hold);
  }
  const Point3& p0 = program_.start;
  const uint32_t nblocks = static_cast<uint32_t>(
      config_.announce_blocks >= 0 ? config_.announce_blocks : program_.blocks.size());
  write(DP_PAR_P0_X_LO, dp::lo_word(p0.x));
  write(DP_PAR_P0_X_HI, dp::hi_word(p0.x));
  write(DP_PAR_P0_Y_LO, dp::lo_word(p0.y));
  write(DP_PAR_P0_Y_HI, dp::hi_word(p0.y));
  write(DP_PAR_P0_Z_LO, dp::lo_word(p0.z));
  write(DP_PAR_P0_Z_HI, dp::hi_word(p0.z));
  write(DP_PAR_FEED, program_.feed);
  write(DP_PAR_TAPS_LOG2, program_.taps_log2);
  write(DP_PAR_NBLOCKS_LO, static_cast<uint16_t>(nblocks));
  write(DP_PAR_NBLOCKS_HI, static_cast<uint16_t>(nblocks >> 16));
  release_parameters();
  return true;
}

bool Host::send_feed_change(uint16_t feed) {
  if (!acquire_parameters()) return false;
  if (config_.command_inside_semaphore) {  // fault injection, as in send_parameters()
    write(DP_MBOX_TO_DSP, DP_CMD_FEED);
    wait(config_.semaphore_hold);
  }
  write(DP_PAR_FEED, feed);
  release_parameters();
  if (!config_.command_inside_semaphore) write(DP_MBOX_TO_DSP, DP_CMD_FEED);
  return true;
}

void Host::publish_fill(unsigned blocks, unsigned samples) {
  if (!tracing_) return;
  block_fill_.write(static_cast<int>(blocks));
  sample_fill_.write(static_cast<int>(samples));
}

bool Host::top_up_blocks(bool& progress) {
  const uint16_t rd = read(DP_BLK_RD);
  const unsigned fill = dp::ring_fill(blk_wr_, rd);
  if (fill > geometry_.blk_slots) {
    stop(HostStop::ring_pointer,
         "DP_BLK_RD " + std::to_string(rd) + " is ahead of DP_BLK_WR " + std::to_string(blk_wr_));
    return false;
  }
  unsigned free = geometry_.blk_slots - fill;
  if (rd != last_blk_rd_) progress = true;  // the DSP took blocks
  last_blk_rd_ = rd;
  const uint64_t first = next_block_;
  // Fault injection: a host that withholds the rest of the program for a while.
  const bool holding =
      config_.hold_blocks_after >= 0 && trace_.size() < config_.hold_blocks_until_samples;
  const uint64_t limit = holding
                             ? std::min<uint64_t>(program_.blocks.size(),
                                                  static_cast<uint64_t>(config_.hold_blocks_after))
                             : program_.blocks.size();
  while (free > 0 && next_block_ < limit) {
    const Point3& b = program_.blocks[next_block_];
    const unsigned base = geometry_.blk_base + (blk_wr_ & (geometry_.blk_slots - 1)) * DP_BLK_WORDS;
    write(base + 0, dp::lo_word(b.x));
    write(base + 1, dp::hi_word(b.x));
    write(base + 2, dp::lo_word(b.y));
    write(base + 3, dp::hi_word(b.y));
    write(base + 4, dp::lo_word(b.z));
    write(base + 5, dp::hi_word(b.z));
    ++blk_wr_;
    ++next_block_;
    --free;
  }
  if (config_.corrupt_block_counter_after >= 0 &&
      next_block_ >= static_cast<uint64_t>(config_.corrupt_block_counter_after) && !corrupted_) {
    corrupted_ = true;  // fault injection: a counter more than a ring ahead of the reader
    write(DP_BLK_WR, static_cast<uint16_t>(rd + geometry_.blk_slots + 1));
    return true;
  }
  if (next_block_ != first) {
    write(DP_BLK_WR, blk_wr_);  // publish after the data: the DSP never sees a half block
    report_.blocks_sent = next_block_;
    progress = true;
  }
  publish_fill(dp::ring_fill(blk_wr_, rd), 0);
  return true;
}

bool Host::drain_samples(bool& progress) {
  const uint16_t wr = read(DP_SMP_WR);
  const unsigned fill = dp::ring_fill(wr, smp_rd_);
  if (fill > geometry_.smp_slots) {
    stop(HostStop::ring_pointer,
         "DP_SMP_WR " + std::to_string(wr) + " is " + std::to_string(fill) + " ahead of DP_SMP_RD");
    return false;
  }
  if (tracing_) sample_fill_.write(static_cast<int>(fill));
  const uint16_t rd_before = smp_rd_;
  for (unsigned i = 0; i < fill; ++i) {
    if (config_.stop_draining_after >= 0 &&
        trace_.size() >= static_cast<uint64_t>(config_.stop_draining_after))
      break;  // fault injection: the host no longer takes samples
    const unsigned base = geometry_.smp_base + (smp_rd_ & (geometry_.smp_slots - 1)) * DP_SMP_WORDS;
    uint16_t w[DP_SMP_WORDS];
    for (unsigned k = 0; k < DP_SMP_WORDS; ++k) w[k] = read(base + k);
    HostSample s;
    s.t = static_cast<uint32_t>(trace_.size() + 1);
    s.x = dp::join_words(w[DP_SMP_X_LO], w[DP_SMP_X_HI]);
    s.y = dp::join_words(w[DP_SMP_Y_LO], w[DP_SMP_Y_HI]);
    s.z = dp::join_words(w[DP_SMP_Z_LO], w[DP_SMP_Z_HI]);
    s.v = w[DP_SMP_V];
    if (w[DP_SMP_SEQ] != static_cast<uint16_t>(s.t)) {
      stop(HostStop::sample_sequence,
           "sample " + std::to_string(s.t) + " carries tick " + std::to_string(w[DP_SMP_SEQ]));
      return false;
    }
    trace_.push_back(s);
    ++smp_rd_;
    if (tracing_) {
      sample_x_.write(s.x);
      sample_y_.write(s.y);
      sample_z_.write(s.z);
      sample_v_.write(s.v);
    }
  }
  if (smp_rd_ != rd_before) {
    write(DP_SMP_RD, smp_rd_);  // frees the slots for the DSP
    progress = true;
  }
  if (tracing_) sample_fill_.write(static_cast<int>(dp::ring_fill(wr, smp_rd_)));
  return true;
}

void Host::read_final_words() {
  report_.dsp_status = read(DP_STATUS);
  report_.dsp_error = read(DP_ERROR);
  report_.dsp_error_arg = read(DP_ERROR_ARG);
  report_.underruns = read(DP_UNDERRUNS);
  report_.dsp_ticks = static_cast<uint32_t>(dp::join_words(read(DP_TICKS_LO), read(DP_TICKS_HI)));
}

void Host::run() {
  if (wait_for_dsp()) {
    // Our own words first; the DSP reads them only after cycle start.
    write(DP_BLK_WR, blk_wr_);
    write(DP_SMP_RD, smp_rd_);
    bool progress = false;
    if (send_parameters() && top_up_blocks(progress)) {
      if (!config_.command_inside_semaphore) write(DP_MBOX_TO_DSP, config_.start_command);
      report_.start_time = sc_core::sc_time_stamp();
      sc_time last_progress = report_.start_time;
      uint16_t last_status = 0xFFFF;
      size_t next_feed = 0;
      bool abort_sent = false;
      bool extra_sent = false;
      // A command triggered by the number of samples in the trace, else by a time.
      const auto due = [this](sc_time at, uint32_t after_samples) {
        return after_samples > 0 ? trace_.size() >= after_samples : at <= sc_core::sc_time_stamp();
      };
      while (!finished()) {
        if (!(config_.use_interrupt && int_l.read())) {
          if (config_.use_interrupt) {
            wait(config_.poll_interval, int_l.posedge_event());
          } else {
            wait(config_.poll_interval);
          }
        }
        if (int_l.read()) read(DP_MBOX_TO_HOST);  // clears INT_L; the words below are the truth
        // Status before samples: the DSP writes DONE after its last DP_SMP_WR, so a DONE read
        // here means the drain below sees every sample.
        const uint16_t status = read(DP_STATUS);
        progress = status != last_status;
        last_status = status;
        if (!drain_samples(progress) || !top_up_blocks(progress)) break;
        if (status == DP_ST_DONE) {
          stop(HostStop::done, "end of motion");
        } else if (status == DP_ST_ERROR) {
          stop(HostStop::dsp_error, "the DSP stopped on an error");
        } else if (!abort_sent &&
                   (program_.abort_at > SC_ZERO_TIME || program_.abort_after_samples > 0) &&
                   due(program_.abort_at, program_.abort_after_samples)) {
          write(DP_MBOX_TO_DSP, DP_CMD_ABORT);
          abort_sent = true;
        } else if (!extra_sent && config_.extra_command != 0 &&
                   trace_.size() >= config_.extra_command_after_samples) {
          write(DP_MBOX_TO_DSP, config_.extra_command);  // fault injection
          extra_sent = true;
        } else if (next_feed < program_.feed_changes.size() &&
                   due(program_.feed_changes[next_feed].at,
                       program_.feed_changes[next_feed].after_samples)) {
          if (!send_feed_change(program_.feed_changes[next_feed++].feed)) break;
        }
        const sc_time now = sc_core::sc_time_stamp();
        if (progress) {
          last_progress = now;
        } else if (!finished() && now - last_progress >= config_.stall_timeout) {
          stop(HostStop::stalled, "no progress for " + config_.stall_timeout.to_string());
        }
      }
    }
  }
  read_final_words();
  report_.end_time = sc_core::sc_time_stamp();
  finished_.notify(SC_ZERO_TIME);
  if (config_.stop_simulation) sc_core::sc_stop();
}

void Host::trace(sc_core::sc_trace_file* tf) {
  tracing_ = true;
  const std::string prefix = std::string(name()) + ".";
  sc_core::sc_trace(tf, block_fill_, prefix + "block_fill");
  sc_core::sc_trace(tf, sample_fill_, prefix + "sample_fill");
  sc_core::sc_trace(tf, sample_x_, prefix + "sample_x");
  sc_core::sc_trace(tf, sample_y_, prefix + "sample_y");
  sc_core::sc_trace(tf, sample_z_, prefix + "sample_z");
  sc_core::sc_trace(tf, sample_v_, prefix + "sample_v");
}

}  // namespace bdda::sc

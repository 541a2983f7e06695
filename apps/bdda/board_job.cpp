#include "board_job.h"

#include "bdda/limits.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bdda/error.h"
#include "bdda/golden/analysis.h"
#include "bdda/golden/feed_filter.h"
#include "bdda/golden/methods.h"
#include "bdda/io/output_file.h"
#include "bdda/sharc/assembler.h"
#include "bdda_firmware_paths.h"
#include "command.h"
#include "dpram_protocol.h"

namespace bdda::cli {

sharc::Image firmware_image(const std::string& override_path,
                            const std::vector<std::pair<std::string, std::string>>& defines) {
  if (!defines.empty()) {
    sharc::AssembleOptions options;
    options.include_dirs = {BDDA_FIRMWARE_DIR};
    options.defines = defines;
    return sharc::assemble_file(override_path.empty() ? BDDA_FIRMWARE_SOURCE : override_path,
                                options)
        .image;
  }
  if (!override_path.empty()) return sc::load_firmware(override_path, BDDA_FIRMWARE_DIR);
  if (std::filesystem::exists(BDDA_FIRMWARE_IMAGE)) return sc::load_firmware(BDDA_FIRMWARE_IMAGE);
  return sc::load_firmware(BDDA_FIRMWARE_SOURCE, BDDA_FIRMWARE_DIR);
}

BoardJob make_job(const Program& program, std::int32_t feed, int taps, double dt_ms,
                  double clock_mhz, std::size_t expected_ticks) {
  if (!(clock_mhz > 0 && clock_mhz <= 1000))
    throw ValidationError("--clock-mhz must be in (0, 1000], got " + std::to_string(clock_mhz));
  limits::check_feed(feed);
  BoardJob j;
  // sc_time has 1 ps resolution: the clock period is rounded to whole picoseconds.
  j.config.dsp_clock = sc_core::sc_time(std::round(1e6 / clock_mhz), sc_core::SC_PS);
  j.config.timer_period = sc_core::sc_time(std::round(dt_ms * 1e9), sc_core::SC_PS);
  sc::timer_pulse(j.config);  // refuses a clock too slow for the timer's pulse, with the reason
  j.program = motion_program(program, feed, taps);
  j.limit = time_limit(j.config.timer_period, expected_ticks);
  return j;
}

sc::MotionProgram motion_program(const Program& program, std::int32_t feed, int taps) {
  const auto plan = plan_blocks(program);
  sc::MotionProgram m;
  m.start = {plan.start[0], plan.start[1], plan.start[2]};
  for (const auto& b : plan.blocks) m.blocks.push_back({b[0], b[1], b[2]});
  m.feed = static_cast<std::uint16_t>(feed);
  m.taps_log2 = static_cast<std::uint16_t>(taps_log2(taps));
  return m;
}

sc_core::sc_time time_limit(sc_core::sc_time timer_period, std::size_t golden_ticks) {
  return timer_period * (2.0 * static_cast<double>(golden_ticks) + 1000) +
         sc_core::sc_time(1, sc_core::SC_SEC);
}

bool dsp_failed(const sc::BoardRun& r) {
  return !r.dsp_error.empty() || r.host.stop != sc::HostStop::done || r.lost_timer_interrupts > 0;
}

std::string dsp_verdict(const sc::BoardRun& r) {
  std::string lost;
  if (r.lost_timer_interrupts > 0)
    lost = std::to_string(r.lost_timer_interrupts) + " of " + std::to_string(r.timer_ticks) +
           " timer interrupts were lost; ";
  if (!r.dsp_error.empty()) return lost + "ISS stopped: " + r.dsp_error;
  return lost + host_verdict(r.host, r.simulated_seconds, "DSP");
}

std::string host_verdict(const sc::HostReport& host, double simulated_seconds, const char* device) {
  if (host.stop == sc::HostStop::running)
    return "the simulation reached its time limit (" + std::to_string(simulated_seconds) +
           " s) before the host finished";
  std::string s = std::string("host: ") + sc::to_string(host.stop) + " (" + host.detail + "), " +
                  device + " status " +
                  dpram::to_string(static_cast<dpram::Status>(host.dsp_status)) + ", error " +
                  dpram::to_string(static_cast<dpram::Error>(host.dsp_error));
  if (host.dsp_error != DP_E_NONE) s += " (arg " + std::to_string(host.dsp_error_arg) + ")";
  return s;
}

nlohmann::json board_summary(BoardSummaryInput in) {
  nlohmann::json json;
  if (in.divergence.empty()) {
    in.trace.position = in.golden.position;
    const auto errors = tick_errors(in.job.program, in.trace, in.job.feed);
    json = summary_to_json(summarize(in.job.program, in.trace, errors, in.job.dt_ms));
  } else {
    json["points"] = in.job.program.points.size();
    json["blocks"] = in.blocks;
  }
  json["method"] = in.method;
  json["feed_blu_per_tick"] = in.job.feed;
  json["taps"] = in.job.taps;
  json["dt_ms"] = in.job.dt_ms;
  json["clock_mhz"] = in.clock_mhz;
  json["match"] = in.divergence.empty();
  json["first_divergence"] =
      in.divergence.empty() ? nlohmann::json(nullptr) : nlohmann::json(in.divergence);
  json["dsp_status"] = dpram::to_string(static_cast<dpram::Status>(in.host.dsp_status));
  json["dsp_error"] = dpram::to_string(static_cast<dpram::Error>(in.host.dsp_error));
  json["dsp_error_code"] = in.host.dsp_error;
  json["dsp_error_arg"] = in.host.dsp_error_arg;
  json["host_stop"] = sc::to_string(in.host.stop);
  json["host_detail"] = in.host.detail;
  json["underruns"] = in.host.underruns;
  json["ticks"] = in.host.dsp_ticks;     // ticks of motion the board counted (DP_TICKS)
  json["timer_ticks"] = in.timer_ticks;  // expiries of the board timer, boot included
  json["samples"] = in.samples;
  json["blocks_sent"] = in.host.blocks_sent;
  return json;
}

void finish_board_command(const MotionOptions& motion, const BoardFinish& run) {
  const Trace trace = sc::to_trace(run.samples);
  const std::string divergence = first_divergence(run.golden, trace);
  write_trace_csv(motion.trace, trace);
  if (!motion.summary.empty()) {
    auto json = board_summary({run.job, trace, run.golden, divergence, run.blocks, run.host,
                               run.timer_ticks, run.samples.size(), run.clock_mhz, run.method});
    for (const auto& [key, value] : run.extra.items()) json[key] = value;
    write_json(motion.summary, json);
  }
  std::string failure = run.board_failure;
  if (!divergence.empty())
    failure += (failure.empty() ? "" : "; ") +
               ("the board differs from the golden model: " + divergence) +
               underrun_note(run.host.underruns);
  if (!failure.empty()) std::cerr << run.command << ": error: " << failure << "\n";
  exit_code() = failure.empty() ? 0 : 1;
}

std::string note_and_trace(const std::string& note, const Trace& trace) {
  std::ostringstream out;
  out << note << "\n";
  write_trace_csv(out, trace);
  return out.str();
}

Trace parse_note_and_trace(const std::string& text, std::string* note, const std::string& name) {
  const auto eol = text.find('\n');
  if (note) *note = text.substr(0, eol);
  std::istringstream csv(eol == std::string::npos ? std::string() : text.substr(eol + 1));
  return read_trace_csv(csv, name);
}

std::string underrun_note(std::uint64_t underruns) {
  if (underruns == 0) return {};
  return "; " + std::to_string(underruns) +
         " underrun(s): the ring buffer ran empty, so the board moved slower than the contract's "
         "trace (docs/contract.md §4-§5)";
}

namespace {

void write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t n = text.size();
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;  // the parent is gone
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

std::string in_child(const std::function<std::string()>& work) {
  // The child's answer comes back through a pipe, not a file: nothing is left behind when either
  // process is killed.
  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    io::forget_inherited_cleanup();
    // Killed with the parent, even by SIGKILL (which no handler sees).
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) std::_Exit(1);
    int code = 1;
    std::string text;
    try {
      text = work();
      code = 0;
    } catch (const std::exception& e) {
      text = e.what();
    }
    write_all(fds[1], text);
    ::close(fds[1]);
    std::fflush(nullptr);
    std::_Exit(code);
  }
  ::close(fds[1]);
  io::register_child(pid);
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const ssize_t r = ::read(fds[0], buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    text.append(buf, static_cast<std::size_t>(r));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  io::unregister_child(pid);
  if (WIFSIGNALED(status))
    throw std::runtime_error("board simulation failed: the child process died (signal " +
                             std::to_string(WTERMSIG(status)) + ")");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("board simulation failed: " +
                             (text.empty() ? std::string("the child process died") : text));
  return text;
}

Trace run_in_child(const BoardJob& job, const sharc::Image& image, std::string* notes) {
  const std::string text = in_child([&] {
    const auto r = sc::run_board(job.config, job.program, image, job.limit);
    std::ostringstream note;
    note << r.cycles << " cycles, " << r.instructions << " instructions, " << r.host.underruns
         << " underruns, " << std::to_string(r.host_seconds).substr(0, 5) << " s"
         << (dsp_failed(r) ? "; " + dsp_verdict(r) : std::string());
    return note_and_trace(note.str(), to_trace(r.samples));
  });
  return parse_note_and_trace(text, notes, "board trace");
}

}  // namespace bdda::cli

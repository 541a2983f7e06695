// bdda regress: random differential campaigns over golden, DSP board, RTL and FPGA board
// (docs/regress.md). Every path run is a child process (SystemC elaborates once per process);
// up to --jobs of them run at once.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "bdda/error.h"
#include "bdda/regress/case.h"
#include "bdda/regress/check.h"
#include "bdda/regress/expect.h"
#include "bdda/regress/generator.h"
#include "bdda/regress/report.h"
#include "bdda/regress/shrink.h"
#include "bdda_firmware_paths.h"
#include "command.h"
#include "regress_coverage.h"
#include "regress_merge.h"
#include "regress_paths.h"

namespace {

namespace fs = std::filesystem;
using bdda::cli::PathRun;
using bdda::cli::RegressSettings;
using namespace bdda::regress;

struct RegressArgs {
  std::uint64_t count = 100;
  std::uint64_t seed = 1;
  std::string shard = "0/1";
  std::string paths = "golden,board,rtl,fpga";
  unsigned jobs = 1;
  std::string out = "regress-out";
  std::string junit;
  std::string replay;
  double time_budget = 0;
  std::string inject_fault;
  std::vector<std::string> firmware_defines;
  int shrink_runs = 200;
  bool mutations = false;
  bool stop_on_failure = false;
  std::string merge;  // --merge DIR: merge the shards of DIR instead of running cases
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

// One path run in a child process; the parent collects it with wait().
struct Child {
  pid_t pid = -1;
  std::string file;
};

Child start_child(const Prepared& p, const std::string& path, RegressSettings& settings) {
  static std::uint64_t serial = 0;
  // A case's firmware fault switch needs its own image, assembled here in the parent.
  if (path == "board")
    bdda::cli::regress_firmware(settings, p.c.board.wait_states, p.c.firmware_fault);
  Child c;
  c.file =
      (fs::temp_directory_path() / fmt::format("bdda_regress_{}_{}.json", ::getpid(), serial++))
          .string();
  std::fflush(nullptr);
  c.pid = fork();
  if (c.pid < 0) throw std::runtime_error("fork failed");
  if (c.pid == 0) {
    int code = 1;
    std::string text;
    try {
      text = bdda::cli::to_text(bdda::cli::run_path(p, path, settings));
      code = 0;
    } catch (const std::exception& e) {
      text = e.what();
    }
    std::ofstream(c.file, std::ios::binary) << text;
    std::fflush(nullptr);
    std::_Exit(code);
  }
  return c;
}

PathRun finish_child(const Child& c, int status) {
  std::string text;
  {
    std::ifstream in(c.file, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  fs::remove(c.file);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    try {
      return bdda::cli::path_run_from_text(text);
    } catch (const std::exception& e) {
      text = std::string("unreadable result: ") + e.what();
    }
  }
  PathRun r;
  r.outcome.cls = "crash";
  r.outcome.detail =
      text.empty() ? "the child process died (status " + std::to_string(status) + ")" : text;
  return r;
}

// Runs one path of one case now (blocking): for --replay and the shrinker.
PathRun run_now(const Prepared& p, const std::string& path, RegressSettings& settings) {
  const Child c = start_child(p, path, settings);
  int status = 0;
  waitpid(c.pid, &status, 0);
  return finish_child(c, status);
}

class Campaign {
 public:
  Campaign(const RegressArgs& args, std::vector<std::string> paths)
      : args_(args), paths_(std::move(paths)) {
    for (const auto& d : args.firmware_defines) {
      const auto eq = d.find('=');
      settings_.firmware_defines.emplace_back(d.substr(0, eq),
                                              eq == std::string::npos ? "1" : d.substr(eq + 1));
    }
    if (uses("board"))
      for (int ws = 0; ws <= 7; ++ws) bdda::cli::regress_firmware(settings_, ws);
  }

  bool uses(const std::string& path) const {
    return std::find(paths_.begin(), paths_.end(), path) != paths_.end();
  }

  // Judges every selected path of a prepared case (runs them one after the other).
  CaseRecord run_case_now(const Prepared& p) {
    CaseRecord rec;
    rec.c = p.c;
    for (const auto& path : paths_) {
      const PathRun r = run_now(p, path, settings_);
      note_coverage(r);
      rec.paths[path] = judge(expected(p, path), r.outcome);
    }
    return rec;
  }

  // The campaign: every case of the shard, up to --jobs children at once.
  std::vector<CaseRecord> run(std::uint64_t shard, std::uint64_t shards) {
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    struct Pending {
      Prepared prepared;
      CaseRecord record;
      std::size_t left = 0;
    };
    std::map<std::uint64_t, Pending> pending;
    std::map<pid_t, std::pair<Child, std::pair<std::uint64_t, std::string>>> running;
    std::deque<std::pair<std::uint64_t, std::string>> queue;
    std::vector<CaseRecord> done;
    std::uint64_t next = shard, failures = 0;
    const bool tty = isatty(STDERR_FILENO) != 0;
    const std::uint64_t total =
        args_.count > shard ? (args_.count - shard + shards - 1) / shards : 0;
    for (;;) {
      // Keep a small window of cases prepared, and every worker busy.
      while (queue.size() < 2 * args_.jobs * paths_.size() && next < args_.count) {
        if (args_.time_budget > 0 && elapsed() > args_.time_budget) {
          stopped_by_budget_ = true;
          break;
        }
        Case c = generate_case(args_.seed, next);
        c.fault = args_.inject_fault;
        Pending& pe = pending[next];
        pe.prepared = prepare(c);
        pe.record.c = c;
        pe.left = paths_.size();
        for (const auto& path : paths_) queue.emplace_back(next, path);
        next += shards;
      }
      while (running.size() < args_.jobs && !queue.empty()) {
        const auto task = queue.front();
        queue.pop_front();
        const Child child = start_child(pending.at(task.first).prepared, task.second, settings_);
        running[child.pid] = {child, task};
      }
      if (running.empty()) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const auto [k, path] = it->second.second;
      const PathRun r = finish_child(it->second.first, status);
      running.erase(it);
      note_coverage(r);
      Pending& pe = pending.at(k);
      pe.record.paths[path] = judge(expected(pe.prepared, path), r.outcome);
      if (--pe.left > 0) continue;
      CaseRecord rec = std::move(pe.record);
      pending.erase(k);
      if (!rec.pass()) {
        ++failures;
        print_failure(rec);
        if (args_.stop_on_failure) {
          next = args_.count;  // caught: start nothing new, let the running children end
          queue.clear();
        } else {
          keep_failure(rec);
        }
      }
      done.push_back(std::move(rec));
      if (tty)
        std::cerr << fmt::format("\rbdda regress: {}/{} cases, {} failed, {:.1f} cases/s   ",
                                 done.size(), total, failures, done.size() / elapsed())
                  << std::flush;
    }
    if (tty) std::cerr << "\n";
    wall_seconds_ = elapsed();
    std::sort(done.begin(), done.end(),
              [](const CaseRecord& a, const CaseRecord& b) { return a.c.index < b.c.index; });
    return done;
  }

  // A failing case: print the first divergence, save it, shrink it on its first failing path.
  // Prints the first divergence of every failing path of the case.
  static void print_failure(const CaseRecord& rec) {
    for (const auto& [name, v] : rec.paths) {
      if (v.pass) continue;
      std::cerr << "bdda regress: " << rec.c.name() << " (" << rec.c.kind << ") fails on " << name
                << ": class " << v.cls << " (expected " << v.expected_cls << ")"
                << (v.divergence.empty() ? "" : "; first divergence: " + v.divergence) << "\n";
    }
  }

  // A failing case: save it, shrink it on its first failing path.
  void keep_failure(CaseRecord& rec) {
    std::string path;
    for (const auto& [name, v] : rec.paths)
      if (!v.pass && path.empty()) path = name;
    fs::create_directories(fs::path(args_.out) / "failures");
    rec.case_file = "failures/" + rec.c.name() + ".json";
    save_case((fs::path(args_.out) / rec.case_file).string(), rec.c);
    if (args_.shrink_runs <= 0) return;
    int runs = 0;
    const Case small = shrink(
        rec.c,
        [&](const Case& candidate) {
          const Prepared p = prepare(candidate);
          const PathRun r = run_now(p, path, settings_);
          return !judge(expected(p, path), r.outcome).pass;
        },
        args_.shrink_runs, &runs);
    rec.shrunk_file = "failures/" + rec.c.name() + ".shrunk.json";
    save_case((fs::path(args_.out) / rec.shrunk_file).string(), small);
    std::cerr << "bdda regress: shrunk in " << runs << " runs to " << rec.shrunk_file << "\n";
  }

  void note_coverage(const PathRun& r) {
    if (!r.pcs.empty()) coverage_.firmware_ran = true;
    coverage_.pcs.insert(r.pcs.begin(), r.pcs.end());
    for (const auto& item : r.protocol) ++coverage_.protocol[item];
  }

  const bdda::cli::CampaignCoverage& coverage() const { return coverage_; }
  double wall_seconds() const { return wall_seconds_; }
  bool stopped_by_budget() const { return stopped_by_budget_; }

 private:
  const RegressArgs& args_;
  std::vector<std::string> paths_;
  RegressSettings settings_;
  bdda::cli::CampaignCoverage coverage_;
  double wall_seconds_ = 0;
  bool stopped_by_budget_ = false;
};

void write_outputs(const RegressArgs& args, const CampaignInfo& info,
                   const std::vector<CaseRecord>& records,
                   const bdda::cli::CampaignCoverage& coverage) {
  const fs::path out(args.out);
  fs::create_directories(out / "coverage");
  {
    std::ofstream jsonl(out / "cases.jsonl");
    for (const auto& r : records) jsonl << to_json(r).dump() << "\n";
  }
  const auto summary = summary_json(info, records);
  std::ofstream(out / "summary.json") << summary.dump(1) << "\n";
  {
    std::ofstream md(out / "summary.md");
    write_markdown(md, summary, records);
  }
  {
    // The same as one self-contained page; with the mutation table of an earlier
    // `--mutations` run into this folder, if there is one.
    nlohmann::json mutations = nullptr;
    if (std::ifstream m(out / "mutations.json"); m)
      mutations = nlohmann::json::parse(m, nullptr, false);
    if (mutations.is_discarded()) mutations = nullptr;
    bdda::report::write_html(summary_document(summary, records, mutations), out.string(),
                             (out / "summary.html").string());
  }
  {
    std::ofstream junit(args.junit.empty() ? (out / "junit.xml").string() : args.junit);
    write_junit(junit, info, records);
  }
  {
    std::ofstream pcs(out / "coverage" / "firmware_pcs.txt");
    for (const auto pc : coverage.pcs) pcs << fmt::format("{:05X}\n", pc);
  }
  std::ofstream(out / "coverage" / "protocol.json") << info.coverage["protocol"].dump(1) << "\n";
}

// The firmware mutations: every `#ifdef MUT_...` switch of firmware/bdda.asm (docs/regress.md
// "Mutation score").
std::vector<std::string> firmware_mutations() {
  std::ifstream in(BDDA_FIRMWARE_SOURCE);
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("#ifdef MUT_", 0) == 0 &&
        std::find(names.begin(), names.end(), line.substr(7)) == names.end())
      names.push_back(line.substr(7));  // a mutation may switch several places
  return names;
}

// The mutations outside the firmware, switched at run time by BDDA_MUTATION (docs/regress.md
// "Mutation score"), with the path whose campaign runs them: the host's split rule
// (src/golden/blocks.cpp, caught by the golden path's contract §2 check) and the FPGA board's
// DPRAM engine (`$test$plusargs` in rtl/fpga/bdda_dpram_engine.v).
const std::vector<std::pair<std::string, std::string>> kSeamMutations = {
    {"MUT_HOST_SPLIT_TRUNCATE", "golden"},
    {"MUT_HOST_SPLIT_EXTRA_BLOCK", "golden"},
    {"MUT_FPGA_NO_STREAM_CHECK", "fpga"},
    {"MUT_FPGA_UNDERRUN_UNREPORTED", "fpga"},
};

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// One seam mutation: a campaign of its path in a new bdda process with BDDA_MUTATION set (the
// split rule is read once per process), stopped at its first failing case. Returns the first
// failing case record, or null.
nlohmann::json run_seam_mutant(const RegressArgs& base, const std::string& name,
                               const std::string& path) {
  const fs::path dir = fs::path(base.out) / "mutants" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd =
      "BDDA_MUTATION=" + name + " " + shell_quote(fs::read_symlink("/proc/self/exe").string()) +
      " regress" +
      fmt::format(" --count {} --seed {} --jobs {}", base.count, base.seed, base.jobs) +
      " --paths " + path + " --stop-on-failure --shrink-runs 0 --out " + shell_quote(dir.string()) +
      " > " + shell_quote((dir / "log.txt").string()) + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 1))
    throw std::runtime_error("the mutant campaign of " + name + " did not run (see " +
                             (dir / "log.txt").string() + ")");
  std::ifstream in(dir / "cases.jsonl");
  for (std::string line; std::getline(in, line);) {
    const auto rec = nlohmann::json::parse(line);
    if (!rec.at("pass").get<bool>()) return rec;
  }
  return nullptr;
}

// --mutations: a campaign of the board path per firmware mutation, and of its path per seam
// mutation, stopped at its first failing case (the mutation is caught); survivors are listed.
void run_mutations(const RegressArgs& base) {
  auto names = firmware_mutations();
  const std::size_t firmware_count = names.size();
  for (const auto& m : kSeamMutations) names.push_back(m.first);
  nlohmann::json table = nlohmann::json::array();
  std::size_t caught = 0;
  for (std::size_t i = firmware_count; i < names.size(); ++i) {
    const auto& [name, path] = kSeamMutations[i - firmware_count];
    const auto rec = run_seam_mutant(base, name, path);
    const bool hit = !rec.is_null();
    caught += hit ? 1 : 0;
    nlohmann::json how = nullptr;
    if (hit) {
      const auto& v = rec.at("paths").at(path);
      how = "class " + v.at("class").get<std::string>() + " (expected " +
            v.at("expected_class").get<std::string>() + ")" +
            (v.at("divergence").is_null() ? "" : "; " + v.at("divergence").get<std::string>()) +
            (v.at("class") == "split_rule" ? "; " + v.at("detail").get<std::string>() : "");
    }
    const std::string by = hit ? fmt::format("case-{}-{}", rec.at("seed").get<std::uint64_t>(),
                                             rec.at("index").get<std::uint64_t>())
                               : "";
    table.push_back({{"mutation", name},
                     {"path", path},
                     {"caught", hit},
                     {"by_case", hit ? nlohmann::json(by) : nlohmann::json(nullptr)},
                     {"kind", hit ? rec.at("kind") : nlohmann::json(nullptr)},
                     {"how", how}});
    std::cout << fmt::format("{:<30} {}", name,
                             hit ? "caught by " + by + " (" + rec.at("kind").get<std::string>() +
                                       ") on " + path
                                 : std::string("SURVIVED"))
              << std::endl;
  }
  for (std::size_t i = 0; i < firmware_count; ++i) {
    const auto& name = names[i];
    RegressArgs args = base;
    args.firmware_defines.push_back(name);
    args.stop_on_failure = true;
    args.shrink_runs = 0;
    Campaign campaign(args, {"board"});
    const auto records = campaign.run(0, 1);
    const CaseRecord* first = nullptr;
    for (const auto& r : records)
      if (!r.pass()) {
        first = &r;
        break;
      }
    caught += first ? 1 : 0;
    const auto& v = first ? first->paths.at("board") : Verdict{};
    table.push_back(
        {{"mutation", name},
         {"path", "board"},
         {"caught", first != nullptr},
         {"cases_run", records.size()},
         {"by_case", first ? nlohmann::json(first->c.name()) : nlohmann::json(nullptr)},
         {"kind", first ? nlohmann::json(first->c.kind) : nlohmann::json(nullptr)},
         {"how", first ? nlohmann::json("class " + v.cls + " (expected " + v.expected_cls + ")" +
                                        (v.divergence.empty() ? "" : "; " + v.divergence))
                       : nlohmann::json(nullptr)}});
    std::cout << fmt::format("{:<30} {}", name,
                             first ? "caught by " + first->c.name() + " (" + first->c.kind + ")"
                                   : std::string("SURVIVED"))
              << std::endl;
  }
  const double score = names.empty() ? 0.0 : 100.0 * caught / names.size();
  fs::create_directories(base.out);
  const nlohmann::json result{{"seed", base.seed},         {"count", base.count},
                              {"mutations", names.size()}, {"caught", caught},
                              {"score_percent", score},    {"table", table}};
  std::ofstream(fs::path(base.out) / "mutations.json") << result.dump(1) << "\n";
  bdda::report::Document doc("bdda regress --mutations");
  add_mutations(doc, result);
  bdda::report::write_markdown(doc, (fs::path(base.out) / "mutations.md").string());
  bdda::report::write_html(doc, base.out, (fs::path(base.out) / "mutations.html").string());
  std::cout << fmt::format(
                   "bdda regress --mutations: {} of {} mutations caught ({:.1f} %; {} firmware, "
                   "{} host split rule and FPGA DPRAM engine)",
                   caught, names.size(), score, firmware_count, names.size() - firmware_count)
            << "\n";
  bdda::cli::exit_code() = caught == names.size() ? 0 : 1;
}

bdda::cli::Command reg("regress", [](CLI::App& app) {
  auto args = std::make_shared<RegressArgs>();
  auto* sub = app.add_subcommand(
      "regress",
      "random differential campaign: golden, DSP board, RTL and FPGA board on generated cases "
      "(docs/regress.md)");
  sub->add_option("--count", args->count, "cases k = 0..N-1")->capture_default_str();
  sub->add_option("--seed", args->seed, "seed of the case generator")->capture_default_str();
  sub->add_option("--shard", args->shard, "i/N: the cases with k mod N = i")->capture_default_str();
  sub->add_option("--paths", args->paths, "comma-separated: golden,board,rtl,fpga")
      ->capture_default_str();
  sub->add_option("--jobs", args->jobs, "worker processes")
      ->capture_default_str()
      ->check(CLI::Range(1u, 256u));
  sub->add_option("--out", args->out, "output directory")->capture_default_str();
  sub->add_option("--junit", args->junit, "JUnit XML file (default DIR/junit.xml)");
  sub->add_option("--replay", args->replay, "run one saved case file");
  sub->add_option("--time-budget", args->time_budget,
                  "stop starting cases after this many seconds (0: no limit)");
  sub->add_option("--inject-fault", args->inject_fault,
                  "test seam: perturb this path's samples (docs/regress.md)");
  sub->add_option("--firmware-define", args->firmware_defines,
                  "NAME[=VALUE]: assemble the firmware with this -D switch (mutations)");
  sub->add_option("--shrink-runs", args->shrink_runs, "runs the shrinker may spend per failure")
      ->capture_default_str();
  sub->add_flag("--stop-on-failure", args->stop_on_failure,
                "start no new case after the first failing one (no shrinking)");
  sub->add_flag("--mutations", args->mutations,
                "mutation score: the board path on --count cases per firmware mutation "
                "(every #ifdef MUT_ of firmware/bdda.asm)");
  sub->add_option("--merge", args->merge,
                  "merge the shards DIR/shard-i of a campaign into one report (docs/regress.md)");
  sub->callback([args] {
    if (!args->merge.empty()) {
      bdda::cli::exit_code() = bdda::cli::merge_command(args->merge);
      return;
    }
    const auto paths = split(args->paths, ',');
    if (paths.empty()) throw bdda::ValidationError("--paths: no path given");
    for (const auto& p : paths)
      if (std::find(kPaths.begin(), kPaths.end(), p) == kPaths.end())
        throw bdda::ValidationError("--paths: unknown path '" + p + "' (golden, board, rtl, fpga)");
    const auto shard = split(args->shard, '/');
    std::uint64_t i = 0, n = 1;
    try {
      if (shard.size() != 2) throw std::invalid_argument("");
      i = std::stoull(shard[0]);
      n = std::stoull(shard[1]);
    } catch (const std::exception&) {
      throw bdda::ValidationError("--shard must be i/N, got '" + args->shard + "'");
    }
    if (n == 0 || i >= n)
      throw bdda::ValidationError("--shard i/N needs 0 <= i < N, got '" + args->shard + "'");
    if (args->mutations) {
      run_mutations(*args);
      return;
    }
    Campaign campaign(*args, paths);
    if (!args->replay.empty()) {
      Case c = load_case(args->replay);
      if (!args->inject_fault.empty()) c.fault = args->inject_fault;
      const CaseRecord rec = campaign.run_case_now(prepare(c));
      for (const auto& [path, v] : rec.paths)
        std::cout << c.name() << " " << path << ": " << (v.pass ? "pass" : "FAIL") << ", class "
                  << v.cls << " (expected " << v.expected_cls << "), " << v.samples
                  << " samples (golden " << v.reference_samples << ")"
                  << (v.divergence.empty() ? "" : "; first divergence: " + v.divergence) << "\n";
      bdda::cli::exit_code() = rec.pass() ? 0 : 1;
      return;
    }
    const auto records = campaign.run(i, n);
    CampaignInfo info;
    info.seed = args->seed;
    info.count = args->count;
    info.shard = i;
    info.shards = n;
    info.paths = paths;
    info.wall_seconds = campaign.wall_seconds();
    info.stopped_by_time_budget = campaign.stopped_by_budget();
    info.coverage = bdda::cli::coverage_json(campaign.coverage());
    write_outputs(*args, info, records, campaign.coverage());
    const auto summary = summary_json(info, records);
    std::cout << fmt::format(
                     "bdda regress: {} cases, {} passed, {} failed in {:.1f} s ({:.2f} cases/s)",
                     summary["cases"].get<std::size_t>(), summary["passes"].get<std::uint64_t>(),
                     summary["failures"].get<std::size_t>(), info.wall_seconds,
                     summary["cases_per_second"].get<double>())
              << "; " << (fs::path(args->out) / "summary.md").string() << "\n";
    bdda::cli::exit_code() = summary["failures"].get<std::size_t>() == 0 ? 0 : 1;
  });
});

}  // namespace

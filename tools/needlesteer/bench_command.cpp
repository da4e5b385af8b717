// `needlesteer bench`: the paper's Fig. 8 for our inverse step. One `needlesteer run` per mesh
// size and compliance mode, each in its own process (its peak memory is its own) and folder
// DIR/NODES-MODE/: async paced at the control rate with the free-running worker, as needlesteerd
// runs (so the linearisation's age is the one a user gets), sync as fast as it steps. Writes
// DIR/bench.json (one record per run), DIR/bench.md (the table) and DIR/bench.png (cost against
// nodes, drawn by tools/plot/plot_bench.py, compiled in). docs/PERFORMANCE.md reads them.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "app/machine_description.hpp"
#include "app/scenario_options.hpp"
#include "tools/needlesteer/bench_plot.hpp"
#include "tools/needlesteer/commands.hpp"

namespace needlesteer::tools {

namespace {

struct BenchOptions {
  app::ScenarioOptions scenario;
  std::vector<int> nodes{600, 1100, 1500, 1800, 5000, 20000};
  std::vector<std::string> modes{"async", "sync"};
  int steps = 0;
  int sync_steps = 0;  ///< 0: as steps
  std::string out_dir = "results/bench";
};

struct ChildRun {
  int status = -1;
  double peak_rss_MiB = 0.0;
  double wall_s = 0.0;
};

// Runs this program with args, its output to log; waits, with its peak resident memory.
ChildRun run_child(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<char*> argv;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  argv.push_back(const_cast<char*>(self.c_str()));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  for (const std::string& arg : args) {
    argv.push_back(
        const_cast<char*>(arg.c_str()));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  }
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error("needlesteer bench: fork failed");
  }
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    ::execv(self.c_str(), argv.data());
    ::_exit(127);
  }
  ChildRun child;
  rusage usage{};
  ::wait4(pid, &child.status, 0, &usage);
  child.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  child.peak_rss_MiB = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
  return child;
}

std::vector<std::string> run_arguments(const BenchOptions& options, int nodes,
                                       const std::string& mode, const std::filesystem::path& out) {
  std::vector<std::string> args{"run"};
  if (!options.scenario.file.empty()) {
    args.push_back(options.scenario.file);
  }
  for (const std::string& value : options.scenario.overrides) {
    args.insert(args.end(), {"--set", value});
  }
  args.insert(args.end(), {"--set", fmt::format("gel.target_nodes={}", nodes), "--set",
                           "compliance.mode=" + mode, "--out", out.string()});
  if (mode == "async") {  // the free-running worker, paced as the daemon runs it
    args.insert(args.end(), {"--set", "compliance.refresh_every_steps=0", "--paced"});
  }
  const int steps = mode == "sync" && options.sync_steps > 0 ? options.sync_steps : options.steps;
  if (steps > 0) {
    args.insert(args.end(), {"--max-steps", std::to_string(steps)});
  }
  return args;
}

// One record of bench.json from a run's summary.
nlohmann::json record_of(const nlohmann::json& s, const std::string& mode, const ChildRun& child) {
  const double total_ms = s["step_time_ms_mean"].get<double>();
  const auto pct = [&](const char* phase) {
    return total_ms > 0.0 ? 100.0 * s["phase_time_ms_mean"][phase].get<double>() / total_ms : 0.0;
  };
  const bool async = mode == "async";
  // A run stopped by --sync-steps before the puncture has no tracked step: no error to show.
  const bool tracked = s["counted_steps"].get<std::size_t>() > 0;
  const char* ended = s["completed"] != true                     ? "FAULT"
                      : s["final_c"].get<double>() >= 1.0 - 1e-9 ? "path's end"
                                                                 : "step cap";
  return {{"nodes", s["nodes"]},
          {"tets", s["tets"]},
          {"mode", mode},
          {"completed", s["completed"]},
          {"ended", ended},
          {"steps", s["steps"]},
          {"step_ms_median", s["step_time_ms_median"]},
          {"step_ms_p99", s["step_time_ms_p99"]},
          {"fm_pct", pct("FM")},
          {"cd_pct", pct("CD")},
          {"cc_pct", pct("CC")},
          {"sc_pct", pct("SC")},
          {"worker_refresh_ms_median", async ? s["worker_refresh_ms_median"] : nlohmann::json()},
          {"linearisation_age_steps_median",
           async ? s["linearisation_age_steps_median"] : nlohmann::json()},
          {"worker_held_steps", s["worker_held_steps"]},
          {"path_error_mean_mm", tracked ? s["path_error_mean_mm"] : nlohmann::json()},
          {"target_error_mean_mm", tracked ? s["target_error_mean_mm"] : nlohmann::json()},
          {"peak_rss_MiB", child.peak_rss_MiB},
          {"wall_s", child.wall_s}};
}

std::string cell(const nlohmann::json& value, const char* format = "{:.2f}") {
  if (value.is_null()) {
    return "-";
  }
  return value.is_number_float() ? fmt::format(fmt::runtime(format), value.get<double>())
                                 : value.dump();
}

void write_table(const std::filesystem::path& file, const nlohmann::json& records,
                 const std::string& machine) {
  std::ofstream md(file);
  md << "Inverse step per mesh size and compliance mode (`needlesteer bench`); " << machine
     << ". Step times in ms (median, p99), phase shares of the mean step in %, the worker's\n"
        "refresh in ms, the linearisation's age in steps (median), errors in mm, memory in MiB.\n\n"
        "| nodes | tets | mode | step p50 | step p99 | FM % | CD % | CC % | SC % | refresh p50 | "
        "age p50 | held | path error mean | peak RSS | ended |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& r : records) {
    md << fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        r["nodes"].dump(), r["tets"].dump(), r["mode"].get<std::string>(),
        cell(r["step_ms_median"]), cell(r["step_ms_p99"]), cell(r["fm_pct"], "{:.1f}"),
        cell(r["cd_pct"], "{:.1f}"), cell(r["cc_pct"], "{:.1f}"), cell(r["sc_pct"], "{:.1f}"),
        cell(r["worker_refresh_ms_median"], "{:.0f}"),
        cell(r["linearisation_age_steps_median"], "{:.0f}"), cell(r["worker_held_steps"]),
        cell(r["path_error_mean_mm"], "{:.3f}"), cell(r["peak_rss_MiB"], "{:.0f}"),
        r["ended"].get<std::string>());
  }
}

void run(const BenchOptions& options) {
  const std::filesystem::path dir(options.out_dir);
  std::filesystem::create_directories(dir);
  (void)options.scenario.load();  // refuse a bad scenario before minutes of runs
  const std::string machine = app::machine_description();
  nlohmann::json records = nlohmann::json::array();
  const std::size_t total = options.nodes.size() * options.modes.size();
  for (const int nodes : options.nodes) {
    for (const std::string& mode : options.modes) {
      const std::filesystem::path out = dir / fmt::format("{}-{}", nodes, mode);
      std::filesystem::create_directories(out);
      const ChildRun child = run_child(run_arguments(options, nodes, mode, out), out / "run.log");
      std::ifstream in(out / "summary.json");
      if (!in) {
        throw std::runtime_error(
            fmt::format("needlesteer bench: the run of {} nodes, {} wrote no "
                        "summary (exit status {}); see {}",
                        nodes, mode, child.status, (out / "run.log").string()));
      }
      records.push_back(record_of(nlohmann::json::parse(in), mode, child));
      const nlohmann::json& r = records.back();
      std::cout << fmt::format(
                       "[{}/{}] {} nodes {}: step p50 {} ms, p99 {} ms; refresh {} ms, age {} "
                       "steps; path error {} mm; {} MiB; {:.0f} s{}\n",
                       records.size(), total, r["nodes"].dump(), mode, cell(r["step_ms_median"]),
                       cell(r["step_ms_p99"]), cell(r["worker_refresh_ms_median"], "{:.0f}"),
                       cell(r["linearisation_age_steps_median"], "{:.0f}"),
                       cell(r["path_error_mean_mm"], "{:.3f}"), cell(r["peak_rss_MiB"], "{:.0f}"),
                       child.wall_s, r["completed"] == true ? "" : " (FAULT: see run.log)")
                << std::flush;
      nlohmann::json document{{"machine", machine}, {"records", records}};
      std::ofstream(dir / "bench.json") << document.dump(2) << '\n';  // kept after every record
    }
  }
  write_table(dir / "bench.md", records, machine);
  if (draw_bench_plot(dir)) {
    spdlog::info("wrote {}/bench.json, bench.md and bench.png", dir.string());
  } else {
    spdlog::warn("wrote {}/bench.json and bench.md; bench.png not drawn (needs python3-matplotlib)",
                 dir.string());
  }
}

}  // namespace

app::Command add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command = app::add_scenario_command(
      app, "bench",
      "The inverse step's cost per mesh size and compliance mode (the paper's Fig. 8): one run "
      "each; writes DIR/bench.json, DIR/bench.md and DIR/bench.png",
      options->scenario);
  command->add_option("--nodes", options->nodes, "Gel mesh sizes (gel.target_nodes)")
      ->delimiter(',')
      ->check(CLI::Range(100, 200000))
      ->capture_default_str();
  command->add_option("--mode", options->modes, "Compliance modes")
      ->delimiter(',')
      ->check(CLI::IsMember({"async", "sync"}))
      ->capture_default_str();
  command
      ->add_option("--steps", options->steps,
                   "Steps of each run (0: the whole insertion; sync on a large mesh takes seconds "
                   "a step)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      ->add_option("--sync-steps", options->sync_steps,
                   "Steps of each sync run, when not --steps (a sync step on 20,000 nodes takes "
                   "seconds; its cost per step is what the table shows)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "Output folder")->capture_default_str();
  return {command, [options] { run(*options); }};
}

}  // namespace needlesteer::tools

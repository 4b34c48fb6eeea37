// The kick training-speed benchmark; see kick_train_bench.h.
#include "skills/kick/kick_train_bench.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "skills/kick/kick_bench.h"
#include "skills/kick/kick_mdp.h"
#include "skills/kick/kick_trainer.h"

namespace stormer::skills {
namespace {

// A scratch directory, removed on destruction if this object created it.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& given) {
    if (!given.empty()) {
      path_ = given;
      std::filesystem::create_directories(path_);
      return;
    }
    const std::filesystem::path base = std::filesystem::temp_directory_path();
    for (int i = 0;; ++i) {
      std::filesystem::path p =
          base / ("stormer-train-bench-" + std::to_string(::getpid()) + "-" + std::to_string(i));
      if (std::filesystem::create_directory(p)) {
        path_ = p;
        owned_ = true;
        return;
      }
    }
  }
  ~ScratchDir() {
    if (!owned_) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
  bool owned_ = false;
};

}  // namespace

std::vector<KickTrainBenchRow> RunKickTrainBenchmark(
    const KickTrainBenchSettings& settings,
    const std::function<void(const std::string&, const KickCurvePoint&)>& progress) {
  if (settings.classes.empty()) throw KickTrainError("training benchmark: no speed classes");
  if (settings.max_cycles < 1) throw KickTrainError("training benchmark: max cycles must be >= 1");
  if (!(settings.target > 0.0 && settings.target <= 1.0)) {
    throw KickTrainError("training benchmark: target must be in (0, 1]");
  }
  const ScratchDir scratch(settings.scratch_dir);
  std::vector<KickTrainBenchRow> rows;
  KickTrainBenchRow total;
  total.task = "train-kick-all";
  total.preset = settings.preset;
  total.target = settings.target;
  total.reached = true;
  total.rate = 1.0;
  for (int c : settings.classes) {
    KickTrainSettings s;
    s.speed_class = c;
    s.preset = settings.preset;
    s.seed = settings.seed;
    s.threads = settings.threads;
    s.cycles = settings.max_cycles;
    s.out = scratch.File(DefaultKickNetName(c, settings.preset));
    const std::string task = "train-" + KickTaskName(c);
    std::atomic<bool> stop{false};
    KickCurvePoint last;
    KickTrainCallbacks callbacks;
    callbacks.stop = &stop;
    callbacks.progress = [&](const KickCurvePoint& p) {
      last = p;
      if (p.success_rate >= settings.target) stop = true;
      if (progress) progress(task, p);
    };
    TrainKick(s, callbacks);
    KickTrainBenchRow row;
    row.task = task;
    row.preset = settings.preset;
    row.threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
    row.target = settings.target;
    row.reached = last.success_rate >= settings.target;
    row.cycles = last.cycle;
    row.updates = last.updates;
    row.seconds = last.seconds;
    row.rate = last.success_rate;
    row.ci_low = last.ci_low;
    row.ci_high = last.ci_high;
    row.n = last.n;
    rows.push_back(row);
    total.threads = row.threads;
    total.reached = total.reached && row.reached;
    total.cycles += row.cycles;
    total.updates += row.updates;
    total.seconds += row.seconds;
    if (row.rate < total.rate) {
      total.rate = row.rate;
      total.ci_low = row.ci_low;
      total.ci_high = row.ci_high;
      total.n = row.n;
    }
  }
  rows.push_back(total);
  return rows;
}

nlohmann::ordered_json KickTrainBenchRowJson(const KickTrainBenchRow& row) {
  nlohmann::ordered_json j;
  j["task"] = row.task;
  j["preset"] = row.preset;
  j["threads"] = row.threads;
  j["target"] = row.target;
  j["reached"] = row.reached;
  j["cycles"] = row.cycles;
  j["updates"] = row.updates;
  j["seconds"] = std::round(row.seconds * 100.0) / 100.0;
  j["rate"] = row.rate;
  j["ci95"] = Ci95Json(row.ci_low, row.ci_high);
  j["n"] = row.n;
  return j;
}

std::string KickTrainBenchTable(const std::vector<KickTrainBenchRow>& rows) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-16s %-8s %7s %7s %7s %9s %9s %7s %17s\n", "task", "preset",
                "threads", "reached", "cycles", "updates", "seconds", "rate", "Wilson 95% CI");
  std::string out = buf;
  for (const KickTrainBenchRow& r : rows) {
    char ci[48];
    std::snprintf(ci, sizeof ci, "[%.3f, %.3f]", r.ci_low, r.ci_high);
    std::snprintf(buf, sizeof buf, "%-16s %-8s %7d %7s %7d %9lld %9.2f %7.3f %17s\n",
                  r.task.c_str(), r.preset.c_str(), r.threads, r.reached ? "yes" : "no", r.cycles,
                  static_cast<long long>(r.updates), r.seconds, r.rate, ci);
    out += buf;
  }
  return out;
}

}  // namespace stormer::skills

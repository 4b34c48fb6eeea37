// The kick benchmark; see kick_bench.h.
#include "skills/kick/kick_bench.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "librl/lookahead.h"
#include "librl/net_file.h"
#include "skills/kick/kick_policy.h"
#include "skills/kick/kick_trainer.h"
#include "skills/kick/text.h"

namespace stormer::skills {
namespace {

struct Job {
  int speed_class = 0;
  std::string preset;
  sim::Params params;
  std::string path;
  bool have_net = false;
  std::vector<rl::Net> nets;
  KickEncoding encoding = KickEncoding::kK5;
};

}  // namespace

std::string KickNetPath(const std::string& nets_dir, int speed_class, const std::string& preset) {
  const std::string dir = nets_dir.empty() ? sim::DataDir() + "/nets" : nets_dir;
  return dir + "/" + DefaultKickNetName(speed_class, preset);
}

std::vector<rl::Net> LoadKickNets(const std::string& path, const sim::Params& params,
                                  int speed_class, KickEncoding* encoding) {
  const rl::NetFile file = rl::LoadNetFile(path);
  const uint64_t hash = sim::ParamsHash(params);
  if (file.params_hash != hash) {
    throw KickBenchError(path + ": trained under other physics (params hash " +
                         HexText(file.params_hash) + ", preset '" + file.Metadata("preset", "?") +
                         "'); this preset's hash is " + HexText(hash));
  }
  const std::string task = file.Metadata("task");
  if (!task.empty() && task != KickTaskName(speed_class)) {
    throw KickBenchError(path + ": holds a " + task + " net, expected " +
                         KickTaskName(speed_class));
  }
  const std::string enc = file.Metadata("encoding", "K5");
  if (enc != "K5" && enc != "K4") throw KickBenchError(path + ": unknown encoding '" + enc + "'");
  *encoding = enc == "K5" ? KickEncoding::kK5 : KickEncoding::kK4;
  KickMdpSettings mdp_settings;
  mdp_settings.target_speed = kKickSpeedClasses[speed_class];
  mdp_settings.encoding = *encoding;
  const KickMdp mdp(params, mdp_settings);
  if (file.feature_names != mdp.FeatureNames()) {
    std::string names;
    for (const std::string& n : file.feature_names) names += (names.empty() ? "" : ",") + n;
    throw KickBenchError(path + ": feature names [" + names +
                         "] differ from the kick MDP's (encoding " + enc + ")");
  }
  try {
    rl::CheckValueNets(mdp, file.nets);
  } catch (const std::invalid_argument& e) {
    throw KickBenchError(path + ": " + e.what());
  }
  return file.nets;
}

KickBenchRow MakeKickBenchRow(const std::string& task, const std::string& policy,
                              const std::string& preset, const MoveEvalResult& r) {
  KickBenchRow row;
  row.task = task;
  row.policy = policy;
  row.preset = preset;
  row.n = static_cast<int>(r.summary.n);
  row.successes = static_cast<int>(r.summary.successes);
  row.successes_observed = static_cast<int>(r.secondary);
  row.rate = r.summary.rate;
  row.ci_low = r.summary.ci95.lo;
  row.ci_high = r.summary.ci95.hi;
  row.mean_cycles = r.summary.mean_steps;
  row.rate_observed = row.n > 0 ? static_cast<double>(row.successes_observed) / row.n : 0.0;
  return row;
}

KickBenchReport RunKickBenchmark(const KickBenchSettings& settings) {
  if (settings.classes.empty()) throw KickBenchError("kick benchmark: no speed classes");
  if (settings.presets.empty()) throw KickBenchError("kick benchmark: no presets");
  if (settings.episodes < 1) throw KickBenchError("kick benchmark: episodes must be >= 1");
  KickBenchReport report;
  // Load and check every net first, so that a bad file fails before minutes of evaluation.
  std::vector<Job> jobs;
  for (const std::string& preset : settings.presets) {
    const sim::Params params = sim::LoadPreset(preset);
    for (int c : settings.classes) {
      if (c < 0 || c >= kNumKickSpeedClasses) {
        throw KickBenchError("kick benchmark: speed class index " + std::to_string(c) +
                             " out of range 0..3");
      }
      if (!KickClassFeasible(params, c)) {
        report.notes.push_back(KickTaskName(c) + " / " + preset +
                               ": skipped, not reachable (ball_speed_max " +
                               ExactText(params.ball_speed_max) + " m/cycle)");
        continue;
      }
      Job job;
      job.speed_class = c;
      job.preset = preset;
      job.params = params;
      job.path = KickNetPath(settings.nets_dir, c, preset);
      std::error_code ec;
      if (std::filesystem::exists(job.path, ec)) {
        job.nets = LoadKickNets(job.path, params, c, &job.encoding);
        job.have_net = true;
      } else if (settings.allow_missing) {
        report.notes.push_back(KickTaskName(c) + " / " + preset + ": no net " + job.path +
                               ", learned row skipped");
      } else {
        char speed[16];
        std::snprintf(speed, sizeof speed, "%.1f", kKickSpeedClasses[c]);
        throw KickBenchError(job.path + ": no such net file (train it with `train-kick --class " +
                             speed + " --preset " + preset + " --out " + job.path +
                             "`, or skip it with --allow-missing)");
      }
      jobs.push_back(std::move(job));
    }
  }
  for (const Job& job : jobs) {
    KickMdpSettings mdp_settings;
    mdp_settings.target_speed = kKickSpeedClasses[job.speed_class];
    mdp_settings.encoding = job.encoding;
    const KickMdp mdp(job.params, mdp_settings);
    const std::vector<KickState> starts = rl::HeldOutStarts(mdp, 1, settings.episodes);
    const std::string task = KickTaskName(job.speed_class);
    if (job.have_net) {
      const LearnedKickPolicy learned(&mdp, job.nets, /*quick_win=*/true);
      report.rows.push_back(
          MakeKickBenchRow(task, "learned", job.preset, EvaluateKickPolicy(mdp, learned, starts)));
    }
    if (settings.baseline) {
      const BaselineKickPolicy baseline(&mdp);
      report.rows.push_back(MakeKickBenchRow(task, "baseline", job.preset,
                                             EvaluateKickPolicy(mdp, baseline, starts)));
    }
  }
  return report;
}

nlohmann::ordered_json Ci95Json(double lo, double hi) {
  return {std::floor(lo * 1000.0) / 1000.0, std::ceil(hi * 1000.0) / 1000.0};
}

nlohmann::ordered_json KickBenchRowJson(const KickBenchRow& row) {
  const double mean = std::round(row.mean_cycles * 100.0) / 100.0;
  nlohmann::ordered_json j;
  j["task"] = row.task;
  j["policy"] = row.policy;
  j["preset"] = row.preset;
  j["n"] = row.n;
  j["successes"] = row.successes;
  j["rate"] = row.rate;
  j["ci95"] = Ci95Json(row.ci_low, row.ci_high);
  j["mean_cycles"] = mean;
  j["rate_observed"] = row.rate_observed;
  return j;
}

std::string KickBenchTable(const std::vector<KickBenchRow>& rows) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-10s %-8s %-9s %6s %9s %7s %17s %13s %24s\n", "task", "preset",
                "policy", "n", "successes", "rate", "Wilson 95% CI", "mean commands",
                "rate (observed v/decay)");
  std::string out = buf;
  for (const KickBenchRow& r : rows) {
    char ci[48];
    std::snprintf(ci, sizeof ci, "[%.3f, %.3f]", r.ci_low, r.ci_high);
    std::snprintf(buf, sizeof buf, "%-10s %-8s %-9s %6d %9d %7.3f %17s %13.2f %24.3f\n",
                  r.task.c_str(), r.preset.c_str(), r.policy.c_str(), r.n, r.successes, r.rate, ci,
                  r.mean_cycles, r.rate_observed);
    out += buf;
  }
  return out;
}

}  // namespace stormer::skills

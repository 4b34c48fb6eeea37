// Skill benchmark rows; see skill_bench.h.
#include "skills/common/skill_bench.h"

#include <cmath>
#include <cstdio>

namespace stormer::skills {

nlohmann::ordered_json Ci95Json(const rl::Interval& ci) {
  return {std::floor(ci.lo * 1000.0) / 1000.0, std::ceil(ci.hi * 1000.0) / 1000.0};
}

nlohmann::ordered_json SkillBenchRowJson(const SkillBenchRow& row) {
  nlohmann::ordered_json j;
  j["task"] = row.task;
  j["policy"] = row.policy;
  j["preset"] = row.preset;
  j["n"] = row.summary.n;
  j["successes"] = row.summary.successes;
  j["rate"] = row.summary.rate;
  j["ci95"] = Ci95Json(row.summary.ci95);
  j["mean_cycles"] = std::round(row.summary.mean_steps * 100.0) / 100.0;
  for (const auto& [key, value] : row.extras) j[key] = value;
  if (row.p_mcnemar) j["p_mcnemar"] = *row.p_mcnemar;
  return j;
}

std::string SkillBenchTable(const std::vector<SkillBenchRow>& rows) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-16s %-8s %-9s %6s %9s %7s %17s %11s %10s", "task", "preset",
                "policy", "n", "successes", "rate", "Wilson 95% CI", "mean cycles", "p McNemar");
  std::string out = buf;
  if (!rows.empty()) {
    for (const auto& [key, value] : rows.front().extras) {
      std::snprintf(buf, sizeof buf, " %14s", key.c_str());
      out += buf;
    }
  }
  out += "\n";
  for (const SkillBenchRow& r : rows) {
    char ci[48], p[32];
    std::snprintf(ci, sizeof ci, "[%.3f, %.3f]", r.summary.ci95.lo, r.summary.ci95.hi);
    if (r.p_mcnemar) {
      std::snprintf(p, sizeof p, "%.3g", *r.p_mcnemar);
    } else {
      std::snprintf(p, sizeof p, "-");
    }
    std::snprintf(buf, sizeof buf, "%-16s %-8s %-9s %6lld %9lld %7.3f %17s %11.2f %10s",
                  r.task.c_str(), r.preset.c_str(), r.policy.c_str(),
                  static_cast<long long>(r.summary.n), static_cast<long long>(r.summary.successes),
                  r.summary.rate, ci, r.summary.mean_steps, p);
    out += buf;
    for (const auto& [key, value] : r.extras) {
      std::snprintf(buf, sizeof buf, " %14.3f", value);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json TrainBenchRowJson(const TrainBenchRow& row) {
  nlohmann::ordered_json j;
  j["task"] = row.task;
  j["preset"] = row.preset;
  j["threads"] = row.threads;
  j["target"] = row.target;
  j["reached"] = row.reached;
  j["cycles"] = row.cycles;
  j["updates"] = row.updates;
  j["seconds"] = std::round(row.seconds * 100.0) / 100.0;
  j["rate"] = row.progress.rate;
  j["ci95"] = Ci95Json(row.progress.ci95);
  j["n"] = row.progress.n;
  return j;
}

std::string TrainBenchTable(const std::vector<TrainBenchRow>& rows) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-24s %-8s %7s %7s %7s %9s %9s %7s %17s\n", "task", "preset",
                "threads", "reached", "cycles", "updates", "seconds", "rate", "Wilson 95% CI");
  std::string out = buf;
  for (const TrainBenchRow& r : rows) {
    char ci[48];
    std::snprintf(ci, sizeof ci, "[%.3f, %.3f]", r.progress.ci95.lo, r.progress.ci95.hi);
    std::snprintf(buf, sizeof buf, "%-24s %-8s %7d %7s %7d %9lld %9.2f %7.3f %17s\n",
                  r.task.c_str(), r.preset.c_str(), r.threads, r.reached ? "yes" : "no", r.cycles,
                  static_cast<long long>(r.updates), r.seconds, r.progress.rate, ci);
    out += buf;
  }
  return out;
}

nlohmann::ordered_json DecideRowJson(const DecideRow& row) {
  nlohmann::ordered_json j;
  j["task"] = row.task;
  j["preset"] = row.preset;
  j["threads"] = row.threads;
  j["decisions"] = row.decisions;
  j["seconds"] = std::round(row.seconds * 1000.0) / 1000.0;
  j["decisions_per_s"] = std::round(row.decisions_per_s);
  return j;
}

std::string DecideTable(const std::vector<DecideRow>& rows) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-24s %-8s %7s %10s %9s %14s\n", "task", "preset", "threads",
                "decisions", "seconds", "decisions/s");
  std::string out = buf;
  for (const DecideRow& r : rows) {
    std::snprintf(buf, sizeof buf, "%-24s %-8s %7d %10lld %9.3f %14.0f\n", r.task.c_str(),
                  r.preset.c_str(), r.threads, static_cast<long long>(r.decisions), r.seconds,
                  r.decisions_per_s);
    out += buf;
  }
  return out;
}

DecideRow SumDecideRows(const std::string& task, const std::vector<DecideRow>& rows) {
  DecideRow sum;
  sum.task = task;
  if (!rows.empty()) sum.preset = rows.front().preset;
  for (const DecideRow& r : rows) {
    sum.decisions += r.decisions;
    sum.seconds += r.seconds;
  }
  sum.decisions_per_s = sum.seconds > 0.0 ? sum.decisions / sum.seconds : 0.0;
  return sum;
}

}  // namespace stormer::skills

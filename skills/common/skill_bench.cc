// Skill benchmark rows; see skill_bench.h.
#include "skills/common/skill_bench.h"

#include "skills/common/skill_def.h"

namespace stormer::skills {

using report::Column;

report::Row ResultRow(const SkillBenchRow& r) {
  report::Row row;
  row.Text("task", r.task, {"task", 16, -1, true, 0})
      .Text("policy", r.policy, {"policy", 9, -1, true, 2})
      .Text("preset", r.preset, {"preset", 8, -1, true, 1});
  if (!r.engine.empty()) row.Text("engine", r.engine, {"engine", 10, -1, true, 2});
  row.Int("n", r.summary.n, {"n", 6, -1, false, 3});
  if (!r.engine.empty()) {
    const Column agree{"agree", 6, -1, false, 3};
    if (r.agree) {
      row.Int("agree", *r.agree, agree);
    } else {
      row.Shown("-", agree);
    }
  }
  row.Int("successes", r.summary.successes, {"successes", 9, -1, false, 4})
      .Real("rate", r.summary.rate, "%.3f", {"rate", 7, -1, false, 5})
      .Interval("ci95", r.summary.ci95.lo, r.summary.ci95.hi, "%.3f",
                {"Wilson 95% CI", 17, -1, false, 6})
      .Real("mean_cycles", r.summary.mean_steps, "%.2f", {"mean cycles", 11, -1, false, 7});
  for (const auto& [key, value] : r.extras) row.Real(key, value, "%.3f", {key, 14, -1, false, 9});
  row.OptionalReal("p_mcnemar", r.p_mcnemar, "%.3g", {"p McNemar", 10, -1, false, 8},
                   /*omit_if_absent=*/true);
  if (!r.engine.empty()) {
    row.OptionalReal("episodes_per_s", r.episodes_per_s, "%.0f", {"episodes/s", 10, -1, false, 10},
                     /*omit_if_absent=*/true);
  }
  return row;
}

report::Row ResultRow(const TrainBenchRow& r) {
  report::Row row;
  row.Text("task", r.task, {"task", 24})
      .Text("preset", r.preset, {"preset", 8})
      .Int("threads", r.threads, {"threads", 7})
      .Real("target", r.target, "%g")
      .Bool("reached", r.reached, {"reached", 7})
      .Int("cycles", r.cycles, {"cycles", 7})
      .Int("updates", r.updates, {"updates", 9})
      .Real("seconds", r.seconds, "%.2f", {"seconds", 9})
      .Real("rate", r.progress.rate, "%.3f", {"rate", 7})
      .Interval("ci95", r.progress.ci95.lo, r.progress.ci95.hi, "%.3f", {"Wilson 95% CI", 17})
      .Int("n", r.progress.n);
  return row;
}

report::Row ResultRow(const DecideRow& r) {
  report::Row row;
  row.Text("task", r.task, {"task", 24})
      .Text("preset", r.preset, {"preset", 8})
      .Int("threads", r.threads, {"threads", 7})
      .Int("decisions", r.decisions, {"decisions", 10})
      .Real("seconds", r.seconds, "%.3f", {"seconds", 9})
      .Real("decisions_per_s", r.decisions_per_s, "%.0f", {"decisions/s", 14});
  return row;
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

TrainBenchRow TrainTotal(const std::vector<TrainBenchRow>& rows,
                         const std::vector<const SkillDef*>& skills, const std::string& preset) {
  TrainBenchRow total;
  total.task = "train-all";
  total.preset = preset;
  total.reached = true;
  total.progress.rate = 1.0;
  for (const SkillDef* def : skills) {
    const std::string prefix = "train-" + def->name;
    const TrainBenchRow* last = nullptr;
    for (const TrainBenchRow& r : rows) {
      if (r.task.rfind(prefix, 0) == 0) last = &r;
    }
    if (last == nullptr) continue;
    total.threads = last->threads;
    total.reached = total.reached && last->reached;
    total.cycles += last->cycles;
    total.updates += last->updates;
    total.seconds += last->seconds;
    if (last->progress.rate < total.progress.rate) total.progress = last->progress;
  }
  return total;
}

}  // namespace stormer::skills

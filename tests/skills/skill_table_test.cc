// Tests of skills/skill_table.cc and, through it, of every move's skill-table entry
// (skills/<move>/<move>_def.cc): each trains (one tiny cycle) into a net file that its own
// benchmark accepts and pairs with its baseline, names its tasks consistently, and times its
// decisions.
#include "skills/skill_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "librl/net_file.h"
#include "skills/common/skill_nets.h"

namespace stormer::skills {
namespace {

namespace fs = std::filesystem;

TEST(SkillTableTest, NamesAreUniqueAndFindable) {
  std::set<std::string> names;
  for (const SkillDef* def : AllSkills()) {
    EXPECT_TRUE(names.insert(def->name).second) << def->name;
    EXPECT_EQ(FindSkill(def->name), def);
    EXPECT_FALSE(def->summary.empty()) << def->name;
    EXPECT_TRUE(def->benchmark && def->train && def->decide && def->train_info) << def->name;
  }
  EXPECT_EQ(FindSkill("nope"), nullptr);
  for (const char* move :
       {"kick", "intercept", "go-to-position", "dribble", "stop-ball", "hold-ball"}) {
    EXPECT_NE(FindSkill(move), nullptr) << move;
  }
  EXPECT_EQ(FindSkill("stop-ball")->task("0.5"), "stop-ball-0.5");
  EXPECT_EQ(FindSkill("stop-ball")->task("0.1"), "stop-ball");
  EXPECT_EQ(FindSkill("intercept")->task(""), "intercept");
}

TEST(SkillTableTest, EveryMoveTrainsIntoANetItsBenchmarkAccepts) {
  const fs::path dir =
      fs::temp_directory_path() / ("stormer_skill_table_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const SkillDef* def : AllSkills()) {
    SkillTrainSettings s = SkillDefaults(*def);
    s.cycles = 1;
    s.trials_per_cycle = 4;
    s.eval_states = 4;
    s.warm_start_episodes = s.warm_start_episodes > 0 ? 3 : 0;
    s.warm_start_epochs = 3;
    const std::string task = def->task(s.variant);
    s.out = SkillNetPath(dir.string(), task, "v19");
    const SkillTrainResult r = TrainSkill(*def, s);
    EXPECT_EQ(r.run.cycles_done, 1) << def->name;
    const rl::NetFile file = rl::LoadNetFile(s.out);
    EXPECT_EQ(file.Metadata("task"), task);
    EXPECT_EQ(file.Metadata("skill"), def->name);
    EXPECT_EQ(file.Metadata("status"), "complete");
    EXPECT_FALSE(file.Metadata("mdp_settings").empty());

    SkillBenchSettings b;
    b.variants = {s.variant};
    b.presets = {"v19"};
    b.episodes = 6;
    b.nets_dir = dir.string();
    const SkillBenchReport report = RunSkillBenchmark(*def, b);
    ASSERT_EQ(report.rows.size(), 2u) << def->name;
    EXPECT_EQ(report.rows[0].task, task);
    EXPECT_EQ(report.rows[0].policy, "learned");
    EXPECT_TRUE(report.rows[0].p_mcnemar.has_value());
    EXPECT_EQ(report.rows[1].policy, "baseline");
    EXPECT_EQ(report.rows[1].summary.n, 6);
    std::vector<std::string> notes;
    const std::vector<DecideRow> decide = RunDecideBenchmark(*def, b, 0.001, &notes);
    ASSERT_EQ(decide.size(), 1u) << def->name;
    EXPECT_EQ(decide[0].task, "decide-" + task);
    EXPECT_GT(decide[0].decisions, 0);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stormer::skills

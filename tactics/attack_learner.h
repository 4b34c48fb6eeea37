// The learners of the attack (METHODS.md §4, §5): what an independent learner of one attacker
// does with its episodes' SMDP transitions, and the table of learners the trainer, the apps and
// the benchmark dispatch on (no learner is named anywhere else).
//
// A learner is one file (tactics/learner_<name>.cc) defining its knobs (a struct with its own
// settings table), a class implementing AttackLearner, and a function returning its
// AttackLearnerDef; plus one row in AttackLearners() (attack_learner.cc). Its knobs become the
// trainer's flags, printed settings, resume keys and net-file metadata (kSettingAll), for runs of
// that learner only.
//
// The trainer (attack_train.h) owns the exploration, the rounds and the nets: one QNets per
// attacker, learned by one AttackLearner each; after every round of episodes (played with frozen
// nets) it hands each learner its agent's transitions, episode by episode in episode order, then
// calls EndRound. A learner may replay the episodes' decisions in the simulator (the context
// gives it the environment, Learn the world of each decision). Learners must be deterministic in
// what they are given (the run's results are identical for any thread count and across a
// resume) and save in Save whatever Load needs to continue bit-identically.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "librl/binary_io.h"
#include "librl/settings_table.h"
#include "librl/smdp_q.h"
#include "libsim/world_state.h"
#include "tactics/attack_env.h"
#include "tactics/attack_observation.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {

/// A learner's knob values as exact texts by key (absent: the learner's default).
struct LearnerKnobs {
  rl::Metadata values;
  /// The text of `key`, or "" if it was not given.
  std::string Get(const std::string& key) const { return rl::MetadataValue(values, key); }
  void Set(const std::string& key, const std::string& text);
};

/// What a learner is made with (the run's, the same for every agent but `agent`).
struct LearnerContext {
  const AttackEnv* env = nullptr;         // the task (for learners that replay decisions)
  const AttackFeatureMap* map = nullptr;  // the task's features and moves
  std::vector<int> hidden;                // hidden layer sizes of the Q nets
  double init_range = 0.1;                // initial weights in [-this, this]
  uint64_t seed = 1;                      // the run's seed
  int agent = 0;                          // the attacker this learner learns for
  int threads = 1;                        // OpenMP threads it may use (same results for any)
};

/// One attacker's learner.
class AttackLearner {
 public:
  virtual ~AttackLearner() = default;
  /// Learns from one episode's transitions of its agent (`nets` are that agent's); worlds[k] is
  /// the world in which transitions[k] started.
  virtual void Learn(const std::vector<rl::SmdpTransition>& transitions,
                     std::span<const sim::WorldState> worlds, rl::QNets* nets) = 0;
  /// After each round: `episodes_done` of the run's `episodes` have been learned from.
  virtual void EndRound(int64_t episodes_done, int64_t episodes, rl::QNets* nets) {
    (void)episodes_done;
    (void)episodes;
    (void)nets;
  }
  /// The learner's own state for a checkpoint (beyond the nets, which the trainer keeps).
  virtual void Save(rl::ByteWriter* out) const { (void)out; }
  /// Restores what Save wrote; fails through `in` (naming the file) on bad data.
  virtual void Load(rl::ByteReader* in) { (void)in; }
};

/// A learner's entry in the table.
struct AttackLearnerDef {
  std::string name;     // "iql", the --learner value and the net files' "learner"
  std::string summary;  // one line for --help and the README
  /// Its knobs: key, flag, help and default (the value's exact text), each validated by `set`.
  rl::SettingsTable<LearnerKnobs> knobs;
  /// The coordination tie-break its greedy policy uses (keep the previous move when its Q is
  /// within this of the least), from its knobs; 0 for none.
  std::function<double(const LearnerKnobs&)> tolerance;
  /// A learner for one agent.
  std::function<std::unique_ptr<AttackLearner>(const LearnerKnobs&, const LearnerContext&)> make;
};

/// The learners: iql, optimistic, nfq, lambda, rollout.
const std::vector<AttackLearnerDef>& AttackLearners();
/// The entry named `name`; throws std::invalid_argument "learner 'x': one of iql, ...".
const AttackLearnerDef& FindAttackLearner(const std::string& name);
/// "iql, optimistic, nfq, lambda, rollout".
std::string AttackLearnerNames();

/// Lifts a learner's typed knob table (over its struct K with defaults `defaults`) to the text
/// form of AttackLearnerDef::knobs: a value is validated by K's own setting; unset keys read as
/// the default's text.
template <typename K>
rl::SettingsTable<LearnerKnobs> KnobTable(const rl::SettingsTable<K>& typed, const K& defaults) {
  rl::SettingsTable<LearnerKnobs> out;
  for (const rl::Setting<K>& e : typed) {
    rl::Setting<LearnerKnobs> t;
    t.key = e.key;
    t.flag = e.flag;
    t.help = e.help;
    t.roles = e.roles;
    t.is_switch = e.is_switch;
    const std::string fallback = e.get(defaults);
    const std::string key = e.key;
    t.get = [key, fallback](const LearnerKnobs& k) {
      const std::string v = k.Get(key);
      return v.empty() ? fallback : v;
    };
    auto set = e.set;
    auto get = e.get;
    t.set = [key, set, get, defaults](LearnerKnobs* k, const std::string& text) {
      K scratch = defaults;
      set(&scratch, text);
      k->Set(key, get(scratch));
    };
    out.push_back(std::move(t));
  }
  return out;
}

/// A tactic net file's nets with the greedy policy they were trained for: the learner read from
/// the file (checked to be `learner` when that is not empty, else any of the table), its
/// tie-break from the knobs it was trained with, and the file's progress-set rate (-1 if it has
/// none). Throws rl::FileError naming the file.
struct LearnedNets {
  std::string learner;
  AttackNets q;
  double tolerance = 0.0;
  double progress_rate = -1.0;
  /// The greedy policy of attacker `i` (reads `q`, which must outlive it).
  std::unique_ptr<AttackPolicy> Policy(int i) const;
};
LearnedNets LoadLearnedNets(const std::string& path, const AttackEnv& env,
                            const rl::QFeatureMap* map, const std::string& learner = "");

/// The typed knobs of a learner from the text form (defaults for unset keys).
template <typename K>
K ParseKnobs(const rl::SettingsTable<K>& typed, const K& defaults, const LearnerKnobs& knobs) {
  K k = defaults;
  for (const rl::Setting<K>& e : typed) {
    const std::string v = knobs.Get(e.key);
    if (!v.empty()) e.set(&k, v);
  }
  return k;
}

}  // namespace stormer::tactics

// The nfq learner (attack_learner.h): growing-batch NFQ (METHODS.md §5): every nfq_every
// episodes (and at the run's end), nfq_iterations fits of the agent's nets with Rprop on all its
// transitions so far, warm-started from the last fit or fresh (nfq_reinit).
#include <omp.h>

#include <memory>

#include "librl/rng.h"
#include "tactics/attack_learner.h"

namespace stormer::tactics {
namespace {

constexpr uint64_t kNfqStream = 0x1A17 + 1;  // the fits' initialisation stream

struct NfqKnobs {
  int every = 500;      // episodes between fits
  int iterations = 1;   // iterations per fit
  int epochs = 30;      // Rprop epochs per iteration
  bool reinit = false;  // fresh nets per iteration (else warm start)
};

rl::SettingsTable<NfqKnobs> NfqTable() {
  using K = NfqKnobs;
  rl::SettingsTable<K> t;
  t.push_back(rl::NumberSetting<K, int>("nfq_every", "--nfq-every", "nfq: episodes between fits",
                                        rl::kSettingAll, &K::every, 1, 10000000));
  t.push_back(rl::NumberSetting<K, int>("nfq_iterations", "--nfq-iterations",
                                        "nfq: iterations per fit", rl::kSettingAll, &K::iterations,
                                        1, 1000));
  t.push_back(rl::NumberSetting<K, int>("nfq_epochs", "--nfq-epochs",
                                        "nfq: Rprop epochs per iteration", rl::kSettingAll,
                                        &K::epochs, 1, 100000));
  t.push_back(rl::SwitchSetting<K>("nfq_reinit", "--nfq-reinit",
                                   "nfq: fresh nets per iteration (1) or warm start (0)",
                                   rl::kSettingAll, &K::reinit));
  t.back().is_switch = false;  // takes a value: 0 or 1
  return t;
}

class NfqAgent : public AttackLearner {
 public:
  NfqAgent(const NfqKnobs& knobs, const LearnerContext& c)
      : knobs_(knobs), threads_(c.threads), learner_(c.map, Settings(knobs, c), Seed(c)) {}
  void Learn(const std::vector<rl::SmdpTransition>& transitions, std::span<const sim::WorldState>,
             rl::QNets*) override {
    learner_.Add(transitions);
  }
  void EndRound(int64_t episodes_done, int64_t episodes, rl::QNets* nets) override {
    if (episodes_done % knobs_.every != 0 && episodes_done != episodes) return;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads_);
    learner_.Iterate(knobs_.iterations, nets);
    omp_set_num_threads(saved);
  }
  void Save(rl::ByteWriter* out) const override { learner_.Save(out); }
  void Load(rl::ByteReader* in) override { learner_.Load(in); }

 private:
  static rl::NfqSettings Settings(const NfqKnobs& k, const LearnerContext& c) {
    rl::NfqSettings s;
    s.epochs = k.epochs;
    s.hidden = c.hidden;
    s.init_range = c.init_range;
    s.reinit = k.reinit;
    return s;
  }
  static uint64_t Seed(const LearnerContext& c) {
    return rl::DeriveSeed(c.seed, static_cast<uint64_t>(c.agent), kNfqStream);
  }
  NfqKnobs knobs_;
  int threads_;
  rl::NfqLearner learner_;
};

}  // namespace

AttackLearnerDef NfqLearnerDef() {
  AttackLearnerDef d;
  d.name = "nfq";
  d.summary =
      "growing-batch NFQ: every nfq_every episodes, nfq_iterations Rprop fits on all "
      "transitions so far";
  const rl::SettingsTable<NfqKnobs> typed = NfqTable();
  d.knobs = KnobTable(typed, NfqKnobs{});
  d.tolerance = [](const LearnerKnobs&) { return 0.0; };
  d.make = [typed](const LearnerKnobs& knobs, const LearnerContext& c) {
    return std::make_unique<NfqAgent>(ParseKnobs(typed, NfqKnobs{}, knobs), c);
  };
  return d;
}

}  // namespace stormer::tactics

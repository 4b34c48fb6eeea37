// Move training settings; see skill_train.h.
#include "skills/common/skill_train.h"

#include <limits>
#include <sstream>
#include <string_view>

namespace stormer::skills {
namespace {

using S = SkillTrainSettings;
constexpr unsigned kAll = rl::kSettingAll;
constexpr unsigned kShownCommand = rl::kSettingShown | rl::kSettingCommand;
// Settings that change results but not a checkpoint's validity, like the number of cycles.
constexpr unsigned kShownCommandNet = kShownCommand | rl::kSettingNetFile;

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::vector<int> ParseHidden(const std::string& text) {
  std::vector<int> sizes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) sizes.push_back(rl::ParseSettingNumber<int>(item, 1, 1000));
  if (sizes.empty() || sizes.size() > 4 || (!text.empty() && text.back() == ',')) {
    throw rl::SettingError("'" + rl::Clip(text) +
                           "' is not 1 to 4 hidden layer sizes such as 20 or 30,30");
  }
  return sizes;
}

rl::SettingsTable<S> SkillTrainTable(const MoveTrainInfo& info, const std::string& variant_flag) {
  rl::SettingsTable<S> t;
  t.push_back(rl::TextSetting<S>("skill", "--skill", "the move to learn", kAll, &S::skill, {},
                                 /*non_empty=*/true));
  if (!(info.variants.size() == 1 && info.variants[0].empty())) {
    t.push_back(rl::TextSetting<S>("variant", variant_flag, "the move's variant", kAll, &S::variant,
                                   info.variants));
  }
  t.push_back(rl::TextSetting<S>("preset", "--preset", "parameter preset name or conf file",
                                 kShownCommandNet, &S::preset, {}, true));
  t.push_back(rl::NumberSetting<S, uint64_t>("seed", "--seed", "training seed", kAll, &S::seed, 0,
                                             std::numeric_limits<int64_t>::max()));
  {
    rl::Setting<S> e = rl::NumberSetting<S, int>("threads", "--threads",
                                                 "OpenMP threads (0 = all cores); same results",
                                                 kShownCommand, &S::threads, 0, 256);
    e.show = [](const S& s) {
      return std::to_string(s.threads) + (s.threads == 0 ? " (all cores)" : "");
    };
    t.push_back(std::move(e));
  }
  t.push_back(rl::TextSetting<S>("trainer", "--trainer",
                                 "rtdp (online RTDP) or fvi (model-based fitted value iteration)",
                                 kAll, &S::trainer, {"rtdp", "fvi"}));
  t.push_back(rl::NumberSetting<S, int>("cycles", "--cycles",
                                        "learning cycles (fvi: loops) to complete",
                                        kShownCommandNet, &S::cycles, 1, 1000000));
  t.push_back(rl::NumberSetting<S, int>("trials_per_cycle", "--trials",
                                        "rtdp: trials per cycle; fvi: sampled states per loop",
                                        kAll, &S::trials_per_cycle, 1, 10000000));
  t.push_back(rl::NumberSetting<S, double>("learning_rate", "--lr",
                                           "rtdp: online backprop learning rate", kAll,
                                           &S::learning_rate, 1e-9, 10.0));
  t.push_back(rl::NumberSetting<S, int>("epochs", "--epochs", "fvi: Rprop epochs per loop", kAll,
                                        &S::epochs, 1, 100000));
  t.push_back(rl::NumberSetting<S, double>(
      "target_max", "--target-max", "fvi: targets capped at this", kAll, &S::target_max, 0.0, 1.0));
  t.push_back(rl::SwitchSetting<S>("horizon_cap", "--horizon-cap",
                                   "fvi: cap targets at (loop + 1) * c_step (0 or 1)", kAll,
                                   &S::horizon_cap));
  t.back().is_switch = false;  // takes a value: 0 or 1
  {
    rl::Setting<S> e;
    e.key = "hidden";
    e.flag = "--hidden";
    e.help = "hidden tanh layer sizes, e.g. 20 or 30,30";
    e.get = [](const S& s) { return s.hidden; };
    e.set = [](S* s, const std::string& text) {
      ParseHidden(text);
      s->hidden = text;
    };
    t.push_back(std::move(e));
  }
  t.push_back(rl::NumberSetting<S, double>("init_range", "--init-range",
                                           "initial weights uniform in [-r, r]", kAll,
                                           &S::init_range, 0.0, 10.0));
  {
    rl::Setting<S> e = rl::NumberSetting<S, double>(
        "timeout_target", "--timeout-target",
        "rtdp: target of the state a trial is cut in at t_max (< 0 = off, 1 = a failure)", kAll,
        &S::timeout_target, -1.0, 1.0);
    e.show = [](const S& s) {
      return s.timeout_target < 0.0 ? "off (a trial cut at t_max is not backed up)"
                                    : rl::ExactText(s.timeout_target);
    };
    t.push_back(std::move(e));
  }
  t.push_back(rl::NumberSetting<S, int>("eval_states", "--eval-states",
                                        "held-out progress starts per cycle (set 0)", kAll,
                                        &S::eval_states, 1, 1000000));
  if (!(info.encodings.size() == 1 && info.encodings[0].empty())) {
    t.push_back(rl::TextSetting<S>("encoding", "--encoding", "state encoding of the value nets",
                                   kAll, &S::encoding, info.encodings));
  }
  t.push_back(rl::SwitchSetting<S>("keep_best", "--keep-best",
                                   "write the nets of the best progress-set cycle (0 or 1)", kAll,
                                   &S::keep_best));
  t.back().is_switch = false;  // takes a value: 0 or 1
  t.push_back(rl::NumberSetting<S, int>(
      "warm_start_episodes", "--warm-start",
      "first fit the nets to the baseline's cost-to-go over this many episodes (0 = off)", kAll,
      &S::warm_start_episodes, 0, 1000000));
  t.push_back(rl::NumberSetting<S, int>("warm_start_epochs", "--warm-start-epochs",
                                        "Rprop epochs of the warm-start fit", kAll,
                                        &S::warm_start_epochs, 1, 100000));
  t.push_back(rl::TextSetting<S>("out", "--out", "net file (default <task>-<preset>.net)",
                                 kShownCommand, &S::out));
  t.push_back(rl::TextSetting<S>("checkpoint", "--checkpoint", "checkpoint (default <out>.ckpt)",
                                 kShownCommand, &S::checkpoint));
  t.push_back(rl::TextSetting<S>("curve_csv", "--curve-csv",
                                 "learning-curve CSV (default <out stem>.csv)", kShownCommand,
                                 &S::curve_csv));
  t.push_back(rl::TextSetting<S>("curve_svg", "--curve-svg",
                                 "learning-curve SVG (default <out stem>.svg)", kShownCommand,
                                 &S::curve_svg));
  t.push_back(rl::SwitchSetting<S>("resume", "--resume", "continue from the checkpoint",
                                   rl::kSettingShown, &S::resume));
  return t;
}

SkillTrainSettings ResolveSkillTrainSettings(const SkillTrainSettings& in,
                                             const std::string& task) {
  SkillTrainSettings s = in;
  if (s.trainer != "rtdp" && s.trainer != "fvi") {
    throw SkillError("trainer '" + rl::Clip(s.trainer) + "' is not rtdp or fvi");
  }
  ParseHidden(s.hidden);
  if (s.preset.empty()) throw SkillError("empty preset name");
  if (s.out.empty()) s.out = SkillNetName(task, s.preset);
  const std::string stem = EndsWith(s.out, ".net") ? s.out.substr(0, s.out.size() - 4) : s.out;
  if (s.checkpoint.empty()) s.checkpoint = s.out + ".ckpt";
  if (s.curve_csv.empty()) s.curve_csv = stem + ".csv";
  if (s.curve_svg.empty()) s.curve_svg = stem + ".svg";
  // Whether the four outputs are four different, writable files is the run's claim on them
  // (rl::ClaimTrainingFiles), which compares the files themselves, not their names.
  return s;
}

rl::RtdpSettings SkillRtdpSettings(const SkillTrainSettings& s) {
  rl::RtdpSettings r;
  r.seed = s.seed;
  r.trials_per_cycle = s.trials_per_cycle;
  r.update = rl::RtdpUpdate::kOnline;
  r.backprop.learning_rate = s.learning_rate;
  r.backprop.momentum = 0.0;
  r.timeout_target = s.timeout_target;
  return r;
}

rl::FviSettings SkillFviSettings(const SkillTrainSettings& s) {
  rl::FviSettings f;
  f.seed = s.seed;
  f.num_states = s.trials_per_cycle;
  f.epochs = s.epochs;
  f.init_range = s.init_range;
  f.horizon_cap = s.horizon_cap;
  f.target_max = s.target_max;
  return f;
}

}  // namespace stormer::skills

// Q-learning over temporally extended actions (semi-MDP "moves") for independent learners, with
// one value net per action (METHODS.md §3.5, §4, §5): the online SMDP Q-update (plain and the
// optimistic, asymmetric-step form), epsilon-greedy choice with the coordination tie-break of
// Lauer & Riedmiller, and NFQ's growing-batch fit with Rprop.
//
// Nothing here knows soccer. A task describes its observations through a QFeatureMap: how many
// actions there are, which are legal in an observation and what each action's net sees. An
// observation is a fixed-length raw vector the task defines (e.g. a world state in a canonical
// frame); transitions store observations, not features, so a batch of 10^5 transitions stays
// small and every net's features are recomputed from them when needed.
//
// Costs follow the project's convention (METHODS.md §0): minimisation, transition costs >= 0,
// terminal cost 0 on success ("goal") and 1 on failure, values in [0, 1] (targets are clipped to
// [0, 1] because the nets' outputs are logistic).
//
// Determinism: every function gives bit-identical results for any OpenMP thread count; the
// parallel parts (NFQ targets and fits) work on fixed chunks and combine them in a fixed order.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "librl/binary_io.h"
#include "librl/fit.h"
#include "librl/net.h"
#include "librl/optimizer.h"
#include "librl/rng.h"

namespace stormer::rl {

/// What the task tells the learners about its observations. Implementations must be safe to
/// call from several threads at once (const, no shared scratch).
class QFeatureMap {
 public:
  virtual ~QFeatureMap() = default;
  /// Number of actions A (action ids 0..A-1); each has its own net.
  virtual int NumActions() const = 0;
  /// Length of the observation vectors.
  virtual int ObservationSize() const = 0;
  /// Number of inputs of action `action`'s net.
  virtual int NumInputs(int action) const = 0;
  /// Names of those inputs (for net files).
  virtual std::vector<std::string> FeatureNames(int action) const = 0;
  /// True iff `action` may be chosen in `obs`. Every observation a learner decides in has at
  /// least one legal action.
  virtual bool Legal(const Eigen::VectorXd& obs, int action) const = 0;
  /// Writes action `action`'s net input for `obs` into out (size NumInputs(action)).
  virtual void Features(const Eigen::VectorXd& obs, int action,
                        Eigen::Ref<Eigen::VectorXd> out) const = 0;
};

/// How a learner's move ended.
enum class SmdpOutcome : uint8_t {
  kContinue = 0,  // the learner decides again in next_obs
  kGoal = 1,      // the episode ended in success (terminal cost 0)
  kFailure = 2,   // the episode ended in failure or timeout (terminal cost 1)
};

/// One SMDP transition of one learner: action `action` chosen in `obs`, ended after costing
/// `cost` (e.g. 0.002 per cycle it ran) with `outcome`.
struct SmdpTransition {
  Eigen::VectorXd obs;
  int action = 0;
  double cost = 0.0;
  SmdpOutcome outcome = SmdpOutcome::kContinue;
  Eigen::VectorXd next_obs;  // the next decision's observation (empty unless kContinue)
};

/// One Q net per action: Q_a(obs) = nets[a](map.Features(obs, a)).
class QNets {
 public:
  QNets() = default;
  /// Checks that there is one net per action with NumInputs(a) inputs and one output; throws
  /// std::invalid_argument otherwise. `map` must outlive the object.
  QNets(const QFeatureMap* map, std::vector<Net> nets);
  /// Fresh nets: NumInputs(a)-hidden...-1, tanh hidden units, logistic output, weights uniform
  /// in [-init_range, init_range] from *rng (action by action, in flat order).
  static QNets Make(const QFeatureMap* map, const std::vector<int>& hidden, double init_range,
                    Rng* rng);

  const QFeatureMap* map() const { return map_; }
  int num_actions() const { return static_cast<int>(nets_.size()); }
  const std::vector<Net>& nets() const { return nets_; }
  std::vector<Net>& mutable_nets() { return nets_; }

 private:
  const QFeatureMap* map_ = nullptr;
  std::vector<Net> nets_;
};

/// Reads Q values of a QNets. Holds the scratch buffers, so it allocates nothing after the first
/// calls; not thread-safe: one evaluator per thread (the QNets may be shared while unchanged).
/// Throws std::invalid_argument for an observation of the wrong size, std::out_of_range for a
/// bad action id and std::logic_error when an observation it must decide in has no legal action.
class QEvaluator {
 public:
  /// `nets` (non-null, with a map) must outlive the evaluator; its nets may change (weights or
  /// hidden topology) between calls, the map and the number of actions may not.
  explicit QEvaluator(const QNets* nets);
  /// The nets read.
  const QNets* nets() const { return nets_; }
  /// Q_a(obs).
  double Q(const Eigen::VectorXd& obs, int action);
  /// The legal action of least Q (ties: the lowest id) and, if value != nullptr, the Q of the
  /// returned action. If `preferred` >= 0 is legal and its Q is within `tolerance` of the least
  /// (Q_preferred - min <= tolerance), it is returned instead (the coordination rule of
  /// METHODS.md §4: keep the move chosen last time). A preferred id that is out of range or
  /// illegal is ignored.
  int Greedy(const Eigen::VectorXd& obs, double* value = nullptr, int preferred = -1,
             double tolerance = 0.0);
  /// min over legal actions of Q_a(obs).
  double MinQ(const Eigen::VectorXd& obs);
  /// With probability epsilon a legal action uniformly at random, else Greedy(obs, nullptr,
  /// preferred, tolerance). Draws exactly one uniform number from *rng, plus one more when
  /// exploring.
  int EpsilonGreedy(const Eigen::VectorXd& obs, double epsilon, Rng* rng, int preferred = -1,
                    double tolerance = 0.0);
  /// The SMDP target of a transition under the current nets: cost + (0 on kGoal, 1 on
  /// kFailure, MinQ(next_obs) on kContinue), clipped to [0, 1].
  double Target(const SmdpTransition& t);
  /// dE/dw of E = (Q_action(obs) - target)^2 / 2 for action `action`'s net (flat order of
  /// Net::params()), in a buffer of the evaluator that the next call overwrites; *q (if not
  /// null) receives Q_action(obs).
  const Eigen::VectorXd& Gradient(const Eigen::VectorXd& obs, int action, double target,
                                  double* q = nullptr);

 private:
  // Q_a(obs) without argument checks.
  double QUnchecked(const Eigen::VectorXd& obs, int action);
  void CheckObservation(const Eigen::VectorXd& obs) const;
  void CheckAction(int action) const;

  const QNets* nets_;
  std::vector<Eigen::VectorXd> features_;  // per action
  // One workspace per action: the nets' topologies differ when their input counts do, and a
  // single shared workspace would reallocate on every change of net.
  std::vector<NetWorkspace> ws_;
  Eigen::VectorXd grad_;  // Gradient()'s result
};

/// Step sizes of the online update. Plain independent Q-learning: lr_down = lr_up. The
/// optimistic form of METHODS.md §3.5/§4: a larger step when the target lowers Q than when it
/// raises it (lr_up = 0 is the never-increase rule of Lauer & Riedmiller).
struct OnlineQSettings {
  double lr_down = 0.1;  // step size when target < Q(obs, action)
  double lr_up = 0.1;    // step size when target > Q(obs, action)
};

/// One online gradient step of Q_action(obs) towards evaluator->Target(t) on E = (Q - y)^2 / 2:
/// w -= lr * dE/dw with lr by the sign of y - Q (no step when y == Q). The target is computed
/// before the step (with the nets as they were). Returns the target. `evaluator` must read
/// `nets` (std::invalid_argument otherwise). Allocation-free after the evaluator's warm-up.
double OnlineQUpdate(const OnlineQSettings& settings, const SmdpTransition& t, QNets* nets,
                     QEvaluator* evaluator);

/// NFQ (METHODS.md §5) with one net per action.
struct NfqSettings {
  int epochs = 300;         // Rprop epochs per iteration
  RpropSettings rprop;      // Delta0 0.1, Delta_max 50 by default
  bool reinit = true;       // fresh weights per iteration (else warm start from the last fit)
  double init_range = 0.5;  // uniform weight range of fresh nets
  std::vector<int> hidden = {16};
  // Optimistic (METHODS.md §4, fitted form): a pattern's target is the minimum of its previous
  // target and the fresh one, so targets never rise.
  bool optimistic = false;
};

/// Fingerprint of every result-relevant NFQ setting (stored by NfqLearner::Save).
uint64_t SettingsHash(const NfqSettings& settings);

/// The growing-batch NFQ learner: holds every transition added so far (in order) and refits the
/// Q nets on them. Each action's net is fitted on the transitions of that action; the targets
/// use the minimum over all legal actions' nets in next_obs (the nets before the iteration).
///
/// An iteration: (1) every transition's target with the nets as they were at its start (in
/// parallel, bit-identical to QEvaluator::Target), with the optimistic min when set; (2) per
/// action with at least one transition, FitRprop for `epochs` epochs with a fresh Rprop, on a
/// fresh net (reinit: sizes {NumInputs(a), hidden..., 1}, tanh / logistic, weights uniform in
/// [-init_range, init_range] from the learner's generator, action by action, the current net's
/// input scaling kept) or on the current net (warm start). A net of an action without
/// transitions is left as it is. The features of each transition's own action are cached (they
/// form the fit's pattern set; ~8 bytes per feature per transition); next-state features are
/// recomputed in chunks every iteration. QFeatureMap calls must not throw inside Iterate (they
/// run in an OpenMP region); Add checks what can be checked up front.
class NfqLearner {
 public:
  /// `map` must outlive the learner; `seed` drives the weight initialisation. Throws
  /// std::invalid_argument for a null map or bad settings (epochs < 0, init_range < 0, a hidden
  /// layer < 1 unit).
  NfqLearner(const QFeatureMap* map, const NfqSettings& settings, uint64_t seed);
  /// Appends transitions (their order is kept; it fixes the fit's summation order). Throws
  /// std::invalid_argument (adding none of them) if one has an observation of the wrong size, an
  /// action out of range, a negative or non-finite cost, an unknown outcome, a next_obs that is
  /// neither empty nor of the observation size, or is kContinue without a next_obs that has a
  /// legal action.
  void Add(const std::vector<SmdpTransition>& transitions);
  /// Runs `iterations` NFQ iterations on all transitions so far, starting from *nets (which must
  /// use the learner's map) and leaving the last fit in *nets. Returns the mean squared error of
  /// the last fit over all patterns, sum (Q - y)^2 / P (0 if iterations == 0 or there are no
  /// transitions, which leaves *nets unchanged). Throws std::invalid_argument for nets of
  /// another map or iterations < 0.
  double Iterate(int iterations, QNets* nets);
  int64_t size() const { return static_cast<int64_t>(transitions_.size()); }
  const std::vector<SmdpTransition>& transitions() const { return transitions_; }
  /// The targets of the last iteration, one per transition in order (after the optimistic min);
  /// NaN for transitions added since. These are the "previous targets" of the optimistic form.
  const std::vector<double>& last_targets() const { return previous_targets_; }
  const NfqSettings& settings() const { return settings_; }

  /// Serialises the transitions, the optimistic targets and the RNG (for checkpoints); Load
  /// restores them into a learner of the same map and settings (throws rl::FileError on a
  /// mismatch or truncated data).
  /// Load checks the settings fingerprint, the map's action / observation / input counts, the
  /// RNG state and every transition as Add does, and changes nothing when it throws. It reads
  /// exactly what Save wrote (the caller checks the end of its data).
  void Save(ByteWriter* out) const;
  void Load(ByteReader* in);

 private:
  // Brings the per-action feature cache up to date with transitions_.
  void SyncCache();
  // Every transition's fresh target under `nets` into *targets (parallel over chunks).
  void ComputeTargets(const QNets& nets, std::vector<double>* targets) const;

  const QFeatureMap* map_;
  NfqSettings settings_;
  Rng rng_;
  std::vector<SmdpTransition> transitions_;
  std::vector<double> previous_targets_;  // last targets (the optimistic form's; NaN = none yet)
  // Derived from transitions_ (not saved): per action its transitions' features -> targets, the
  // column of each transition in its action's set, and how many transitions are cached.
  std::vector<Dataset> data_;
  std::vector<int> column_;
  int64_t cached_ = 0;
  std::vector<BatchGradient> engines_;  // per action (fit scratch)
};

/// Serialises transitions (for checkpoints of online learners' pending batches and for tests).
/// All observations must have one size and each next_obs that size or none
/// (std::invalid_argument otherwise). ReadTransitions checks the counts, the outcome codes, the
/// costs (finite, >= 0), kContinue having a next_obs and action ids >= 0, throwing FileError via
/// ByteReader::Fail; it does not know the map (NfqLearner::Load checks against it).
void WriteTransitions(const std::vector<SmdpTransition>& transitions, ByteWriter* out);
std::vector<SmdpTransition> ReadTransitions(ByteReader* in);

}  // namespace stormer::rl

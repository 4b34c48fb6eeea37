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
class QEvaluator {
 public:
  explicit QEvaluator(const QNets* nets);
  /// Q_a(obs).
  double Q(const Eigen::VectorXd& obs, int action);
  /// The legal action of least Q (ties: the lowest id) and, if value != nullptr, its Q.
  /// If `preferred` >= 0 is legal and its Q is within `tolerance` of the least, it is returned
  /// instead (the coordination rule of METHODS.md §4: keep the move chosen last time).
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

 private:
  const QNets* nets_;
  std::vector<Eigen::VectorXd> features_;  // per action
  NetWorkspace ws_;
};

/// Step sizes of the online update. Plain independent Q-learning: lr_down = lr_up. The
/// optimistic form of METHODS.md §3.5/§4: a larger step when the target lowers Q than when it
/// raises it (lr_up = 0 is the never-increase rule of Lauer & Riedmiller).
struct OnlineQSettings {
  double lr_down = 0.1;  // step size when target < Q(obs, action)
  double lr_up = 0.1;    // step size when target > Q(obs, action)
};

/// One online gradient step of Q_action(obs) towards evaluator->Target(t) on E = (Q - y)^2 / 2:
/// w -= lr * dE/dw with lr by the sign of y - Q. Returns the target. `evaluator` must read
/// `nets`.
double OnlineQUpdate(const OnlineQSettings& settings, const SmdpTransition& t, QNets* nets,
                     QEvaluator* evaluator);

/// NFQ (METHODS.md §5) with one net per action.
struct NfqSettings {
  int epochs = 300;            // Rprop epochs per iteration
  RpropSettings rprop;         // Delta0 0.1, Delta_max 50 by default
  bool reinit = true;          // fresh weights per iteration (else warm start from the last fit)
  double init_range = 0.5;     // uniform weight range of fresh nets
  std::vector<int> hidden = {16};
  // Optimistic (METHODS.md §4, fitted form): a pattern's target is the minimum of its previous
  // target and the fresh one, so targets never rise.
  bool optimistic = false;
};

/// The growing-batch NFQ learner: holds every transition added so far (in order) and refits the
/// Q nets on them. Each action's net is fitted on the transitions of that action; the targets
/// use the minimum over all legal actions' nets in next_obs (the nets before the iteration).
class NfqLearner {
 public:
  /// `map` must outlive the learner; `seed` drives the weight initialisation.
  NfqLearner(const QFeatureMap* map, const NfqSettings& settings, uint64_t seed);
  /// Appends transitions (their order is kept; it fixes the fit's summation order).
  void Add(const std::vector<SmdpTransition>& transitions);
  /// Runs `iterations` NFQ iterations on all transitions so far, starting from *nets (which must
  /// use the learner's map) and leaving the last fit in *nets. Returns the mean squared error of
  /// the last fit over all patterns.
  double Iterate(int iterations, QNets* nets);
  int64_t size() const { return static_cast<int64_t>(transitions_.size()); }
  const std::vector<SmdpTransition>& transitions() const { return transitions_; }

  /// Serialises the transitions, the optimistic targets and the RNG (for checkpoints); Load
  /// restores them into a learner of the same map and settings (throws rl::FileError on a
  /// mismatch or truncated data).
  void Save(ByteWriter* out) const;
  void Load(ByteReader* in);

 private:
  const QFeatureMap* map_;
  NfqSettings settings_;
  Rng rng_;
  std::vector<SmdpTransition> transitions_;
  std::vector<double> previous_targets_;  // optimistic form only (NaN = none yet)
};

/// Serialises transitions (for checkpoints of online learners' pending batches and for tests).
void WriteTransitions(const std::vector<SmdpTransition>& transitions, ByteWriter* out);
std::vector<SmdpTransition> ReadTransitions(ByteReader* in);

}  // namespace stormer::rl

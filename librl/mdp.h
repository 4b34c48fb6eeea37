// The Mdp concept: an episodic, cost-minimising stochastic shortest-path problem with a
// noise-free model, as the moves of METHODS.md section 1.1 are (terminal sets S+ and S-, a
// constant step cost, a step limit, a model successor M(s, a) for one-step lookahead and a noisy
// real transition). librl's algorithms are templates over a type satisfying this concept, so the
// hot path (hundreds of model successors per decision) is free of virtual calls and type erasure.
//
// Required members of an MDP type M (all const: an MDP object is immutable while in use):
//   using State = ...;                      copyable, default-constructible value type.
//   State Reset(uint64_t seed) const;        sample a start state; a pure function of seed.
//   int NumActions() const;                  actions are 0 .. NumActions()-1, all always legal.
//   void Successor(const State& s, int a, State* out) const;
//                                            the noise-free model M(s, a); pure.
//   void Step(const State& s, int a, Rng* rng, State* out) const;
//                                            the real (noisy) transition. All its randomness must
//                                            come from *rng* (an MDP whose state carries its own
//                                            generator should reseed it from rng), so that the
//                                            result is a pure function of (s, a, rng state).
//   Terminal Classify(const State& s) const; kSuccess (s in S+), kFailure (s in S-) or kNone.
//   double StepCost() const;                 c_step, the cost of a transition into a
//                                            non-terminal state (METHODS.md 1.1).
//   int MaxSteps() const;                    t_max: episodes are cut after this many steps.
//   int NumFeatures() const;                 length of the feature vector.
//   void Features(const State& s, double* out) const;
//                                            writes NumFeatures() raw features of s (scaling
//                                            belongs to the net's input scaling). Lookahead asks
//                                            only for non-terminal states; fitted value iteration
//                                            also for sampled terminal states (see FviSettings).
// Optional members (detected at compile time), for MDPs with several value nets:
//   int NumNets() const;                     number of value nets (default 1).
//   int NetIndex(const State& s) const;      which net values s, in [0, NumNets()) (default 0),
//                                            e.g. the kick's K4 encoding: one net per sector.
//
//   double TerminalCost(const State& s) const;
//                                            the expected cost charged for a transition into the
//                                            terminal state s (default 0 on S+, 1 on S-). A
//                                            model successor classified S+ may carry the risk
//                                            that the real, noisy transition misses it: the kick
//                                            charges 1 - P(success under kick noise).
//   double ValueBound(const State& s) const;
//                                            an upper bound on J(s) for a non-terminal s that the
//                                            MDP knows without a net (e.g. "one exact final kick
//                                            from success"); lookahead uses min(net, bound).
//                                            Return 1 (or more) when nothing better is known.
//   double FailureRisk(const State& s) const;
//                                            for a non-terminal model successor s = M(s0, a): the
//                                            probability that the real, noisy transition from
//                                            (s0, a) ends in S- instead (e.g. kick noise pushing
//                                            the ball out of the kickable ring). Lookahead then
//                                            charges q = risk * 1 + (1 - risk) * (c_step + J(s)).
//                                            Return 0 when the noise cannot matter.
//   void Successors(const State& s, int first, int count, State* out) const;
//                                            out[i] = Successor(s, first + i) for i < count,
//                                            bit for bit, computed together (e.g. by libsim's
//                                            batched model successors, which share what the
//                                            candidates have in common). Lookahead uses it in
//                                            place of Successor; it is called concurrently on
//                                            disjoint ranges.
//
// Costs: a transition into S+ costs 0, into S- costs 1, otherwise StepCost(); J = 0 on S+ and 1
// on S- are fixed and never learned. (See LookaheadSettings for the Brainstormers-code variant
// that also charges c_step on terminal transitions.)
//
// Concurrency contract: Successor, Step, Classify, Features and NetIndex are called concurrently
// from several OpenMP threads, each with its own output object and Rng. They must therefore not
// modify shared state (no mutable caches without synchronisation, no global RNG).
#pragma once

#include <concepts>
#include <cstdint>
#include <limits>

#include "librl/rng.h"

namespace stormer::rl {

// Terminal classification of a state.
enum class Terminal : uint8_t {
  kNone = 0,     // Not terminal.
  kSuccess = 1,  // In S+ (goal reached).
  kFailure = 2,  // In S- (failure).
};

// Fixed values of the terminal sets (METHODS.md 1.1): J = 0 on S+, J = 1 on S-.
inline constexpr double kSuccessValue = 0.0;
inline constexpr double kFailureValue = 1.0;

// Name of a Terminal value ("none", "success", "failure").
constexpr const char* TerminalName(Terminal t) {
  return t == Terminal::kSuccess ? "success" : (t == Terminal::kFailure ? "failure" : "none");
}

// See the file comment for the meaning of each member.
template <typename M>
concept Mdp = std::copyable<typename M::State> && std::default_initializable<typename M::State> &&
    requires(const M& mdp, const typename M::State& s, typename M::State* out, Rng* rng,
             double* features, uint64_t seed, int action) {
  { mdp.Reset(seed) } -> std::same_as<typename M::State>;
  { mdp.NumActions() } -> std::convertible_to<int>;
  { mdp.Successor(s, action, out) } -> std::same_as<void>;
  { mdp.Step(s, action, rng, out) } -> std::same_as<void>;
  { mdp.Classify(s) } -> std::same_as<Terminal>;
  { mdp.StepCost() } -> std::convertible_to<double>;
  { mdp.MaxSteps() } -> std::convertible_to<int>;
  { mdp.NumFeatures() } -> std::convertible_to<int>;
  { mdp.Features(s, features) } -> std::same_as<void>;
};

// An Mdp that selects among several value nets by state.
template <typename M>
concept MultiNetMdp = Mdp<M> && requires(const M& mdp, const typename M::State& s) {
  { mdp.NumNets() } -> std::convertible_to<int>;
  { mdp.NetIndex(s) } -> std::convertible_to<int>;
};

// An Mdp that prices its terminal states itself (see TerminalCost above).
template <typename M>
concept TerminalCostMdp = Mdp<M> && requires(const M& mdp, const typename M::State& s) {
  { mdp.TerminalCost(s) } -> std::convertible_to<double>;
};

// The cost of entering the terminal state *s* classified *terminal*: mdp.TerminalCost(s) for a
// TerminalCostMdp, else kSuccessValue / kFailureValue.
template <Mdp M>
double TerminalCostOf(const M& mdp, const typename M::State& s, Terminal terminal) {
  if constexpr (TerminalCostMdp<M>) {
    return mdp.TerminalCost(s);
  } else {
    (void)mdp;
    (void)s;
    return terminal == Terminal::kSuccess ? kSuccessValue : kFailureValue;
  }
}

// An Mdp that knows upper bounds on some values (see ValueBound above).
template <typename M>
concept ValueBoundMdp = Mdp<M> && requires(const M& mdp, const typename M::State& s) {
  { mdp.ValueBound(s) } -> std::convertible_to<double>;
};

// The value bound of non-terminal *s*: mdp.ValueBound(s) for a ValueBoundMdp, else +infinity.
template <Mdp M>
double ValueBoundOf(const M& mdp, const typename M::State& s) {
  if constexpr (ValueBoundMdp<M>) {
    return mdp.ValueBound(s);
  } else {
    (void)mdp;
    (void)s;
    return std::numeric_limits<double>::infinity();
  }
}

// An Mdp whose model successors carry the risk of a noisy failure (see FailureRisk above).
template <typename M>
concept FailureRiskMdp = Mdp<M> && requires(const M& mdp, const typename M::State& s) {
  { mdp.FailureRisk(s) } -> std::convertible_to<double>;
};

// An MDP that computes the model successors of many actions at once (see the file comment).
template <typename M>
concept BatchSuccessorMdp = Mdp<M> && requires(const M& mdp, const typename M::State& s, int first,
                                               int count, typename M::State* out) {
  { mdp.Successors(s, first, count, out) } -> std::same_as<void>;
};

// The failure risk of non-terminal model successor *s*: mdp.FailureRisk(s) for a
// FailureRiskMdp, else 0.
template <Mdp M>
double FailureRiskOf(const M& mdp, const typename M::State& s) {
  if constexpr (FailureRiskMdp<M>) {
    return mdp.FailureRisk(s);
  } else {
    (void)mdp;
    (void)s;
    return 0.0;
  }
}

// Number of value nets of *mdp* (1 unless it is a MultiNetMdp).
template <Mdp M>
int NumNetsOf(const M& mdp) {
  if constexpr (MultiNetMdp<M>) {
    return mdp.NumNets();
  } else {
    (void)mdp;
    return 1;
  }
}

// Index of the net that values *s* (0 unless *mdp* is a MultiNetMdp).
template <Mdp M>
int NetIndexOf(const M& mdp, const typename M::State& s) {
  if constexpr (MultiNetMdp<M>) {
    return mdp.NetIndex(s);
  } else {
    (void)mdp;
    (void)s;
    return 0;
  }
}

}  // namespace stormer::rl

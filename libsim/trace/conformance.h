// Conformance of the simulator with rcssserver traces (PHYSICS.md §16).
//
// Noise-free check: every noise-free episode is replayed free-running from its exact start
// state with its recorded commands (the commands listed with record t act in the step that
// produces record t), with the referee on or off as the episode's parameters say, and every
// recorded value is compared with the simulator's: ball and player positions and velocities,
// body and neck angles (modulo 360 deg), stamina, effort, recovery, capacity, the play mode,
// server time, score and the players' .rcg state bits. A number passes when it is within
// k print units of the printed value, u = 10^(floor(log10|v|) - 5) for 6 significant digits,
// with an absolute floor for printed near-zero residue (3e-17 = an exact 0).
//
// Noisy check: for each scenario of a noisy file (episodes sharing a name, one per repeat) the
// simulator runs the same number of repeats with noise on, seeded from (seed, scenario,
// repeat), and the final-record positions of the objects that move in the noise-free replay
// are compared with the server's repeats as two samples: means with SE^2 = s1^2/n1 + s2^2/n2,
// sample standard deviations with SE^2 = s1^2/(2(n1-1)) + s2^2/(2(n2-1)); a number passes
// when |z| < z_max (3.3).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libsim/trace/trace_file.h"
#include "libsim/world_state.h"

namespace stormer::sim::trace {

// ---------------------------------------------------------------------------------------------
// Replay

/// Replays an episode from InitialState(episode, params, seed): for t = 1..N steps the world
/// with the commands of steps[t-1] and calls on_record(t, state) with the state that record t
/// is to be compared with. The referee is as RefereeOn(params) says; `noise` switches noise.
void Replay(const TraceEpisode& episode, const Params& params, bool noise, uint64_t seed,
            const std::function<void(int t, const WorldState& state)>& on_record);

// ---------------------------------------------------------------------------------------------
// Noise-free conformance

/// Settings of the noise-free check. A printed value v passes iff
/// |sim - v| <= tolerance_units * max(PrintUnit(v), abs_floor); the floor only matters for
/// printed rounding residue of an exact 0 (3e-17) and other values below about 1e-4.
struct CheckSettings {
  double tolerance_units = 1.0;  // k, in print units (6th significant digit of the value)
  double abs_floor = 1e-9;       // smallest unit (in the value's unit: m, m/cycle, deg, ...)
  bool check_state_bits = true;  // compare the players' .rcg state bits
};

/// The continuous quantities that are compared, in table order.
enum class Quantity : int {
  kBallPos,    // m
  kBallVel,    // m/cycle
  kPlayerPos,  // m
  kPlayerVel,  // m/cycle
  kBody,       // deg
  kNeck,       // deg
  kStamina,    // stamina units
  kEffort,     // 1
  kRecovery,   // 1
  kCapacity,   // stamina units
};
inline constexpr int kNumQuantities = 10;

/// Short column name ("ball_pos", "body", ...).
std::string_view QuantityName(Quantity q);

/// The print unit of a value printed with 6 significant digits: 10^(floor(log10|v|) - 5);
/// 0 for v = 0.
double PrintUnit(double v);

/// Largest errors seen for one quantity.
struct QuantityStats {
  double max_abs_error = 0.0;  // in the quantity's unit
  double max_units = 0.0;      // the largest error in print units of the printed value
  int values = 0;              // numbers compared
  int failed = 0;              // numbers outside tolerance
};

/// One compared number that went wrong or was the worst of an episode.
struct ValueReport {
  int t = 0;               // record
  std::string what;        // "ball.vel.x", "l1.body", "pmode", "l1.state", ...
  std::string expected;    // as recorded
  std::string got;         // simulated
  double abs_error = 0.0;  // for numbers; 0 for discrete values
  double units = 0.0;      // error in print units (inf when the printed value is 0)
  double tolerance = 0.0;  // the bound that applied
};

/// Result of one episode.
struct EpisodeResult {
  std::string name;
  std::string category;
  int line = 0;          // line in the traces file
  int records = 0;       // records compared
  bool referee = false;  // the referee was on
  bool passed = true;
  std::array<QuantityStats, kNumQuantities> stats{};
  int discrete_failed = 0;                   // pmode / server_time / score / state-bit mismatches
  double worst_units = 0.0;                  // the largest error in print units over all numbers
  std::optional<ValueReport> worst;          // where worst_units occurred
  std::optional<ValueReport> first_failure;  // the first value outside tolerance
  int failed_values = 0;                     // numbers and discrete values that failed
  // Objects overlap in the recorded start state. The server's trainer moves run the collision
  // resolver at once (PHYSICS.md §16), so record 1 may then differ from any replay of the
  // recorded start state; reported as a hint, it does not change pass/fail.
  bool initial_overlap = false;
};

/// Aggregate over the episodes of one category.
struct CategoryResult {
  std::string category;
  int episodes = 0;
  int failed = 0;
  int records = 0;
  std::array<QuantityStats, kNumQuantities> stats{};
  int discrete_failed = 0;
  double worst_units = 0.0;
};

/// The report of a noise-free check.
struct ConformanceReport {
  std::string file;
  CheckSettings settings;
  int episodes = 0;  // noise-free episodes checked
  int failed = 0;
  int skipped_noisy = 0;            // episodes recorded with noise (not replayable; see CheckNoisy)
  double max_position_error = 0.0;  // m, over ball and player positions
  std::vector<CategoryResult> categories;  // in order of first appearance
  std::vector<EpisodeResult> results;      // in file order

  bool passed() const { return failed == 0 && episodes > 0; }
};

/// Whether two objects overlap in the episode's start state (ball-player or player-player
/// distance below the sum of their radii).
bool InitialOverlap(const TraceEpisode& episode, const Params& params);

/// Replays one noise-free episode and compares every record.
EpisodeResult CheckEpisode(const TraceEpisode& episode, const CheckSettings& settings);

/// Checks every noise-free episode (noisy ones are counted as skipped).
ConformanceReport CheckTraces(const std::vector<TraceEpisode>& episodes,
                              const CheckSettings& settings, const std::string& file = "");

// ---------------------------------------------------------------------------------------------
// Noisy statistics

/// Settings of the noisy check.
struct NoisySettings {
  uint64_t seed = 1;             // our RNG: repeat r of scenario s is seeded from (seed, s, r)
  double z_max = 3.3;            // pass iff |z| < z_max
  double move_threshold = 1e-6;  // m: an object "moves" if its noise-free end position differs
};

/// Two-sample comparison of one end quantity.
struct NoisyNumber {
  std::string quantity;   // "ball.x", "l1.y", ...
  std::string statistic;  // "mean" or "std"
  int n_server = 0;
  int n_sim = 0;
  double server = 0.0;  // the server's sample mean or sample std
  double sim = 0.0;     // ours
  double se = 0.0;      // standard error of the difference
  double z = 0.0;       // (sim - server) / se
  bool passed = true;
};

/// One noisy scenario.
struct NoisyScenarioResult {
  std::string name;
  std::string category;
  int repeats = 0;                   // server repeats = simulated repeats
  int final_t = 0;                   // the record compared
  std::vector<std::string> moving;   // objects compared ("ball", "l1")
  std::vector<double> noise_free;    // their noise-free end x, y (same order as moving, x then y)
  std::vector<NoisyNumber> numbers;  // per object: x mean, x std, y mean, y std
  bool passed = true;
};

/// The report of a noisy check.
struct NoisyReport {
  std::string file;
  NoisySettings settings;
  int skipped_noise_free = 0;                  // noise-free episodes in the file (not used)
  std::vector<NoisyScenarioResult> scenarios;  // in order of first appearance
  int numbers = 0;
  int failed_numbers = 0;
  int failed_scenarios = 0;

  bool passed() const { return failed_numbers == 0 && !scenarios.empty(); }
};

/// Runs the noisy-statistics check on the noisy episodes of a file. Throws TraceError when a
/// scenario's repeats disagree in players or length, or the file has no noisy episode.
NoisyReport CheckNoisy(const std::vector<TraceEpisode>& episodes, const NoisySettings& settings,
                       const std::string& file = "");

/// The two-sample z of means: (m2 - m1) / sqrt(s1^2/n1 + s2^2/n2); 0 if both SE and the
/// difference are 0, +-inf if only SE is 0.
double MeanZ(double m1, double s1, int n1, double m2, double s2, int n2, double* se = nullptr);

/// The two-sample z of sample standard deviations (normal approximation):
/// (s2 - s1) / sqrt(s1^2/(2(n1-1)) + s2^2/(2(n2-1))).
double StdZ(double s1, int n1, double s2, int n2, double* se = nullptr);

}  // namespace stormer::sim::trace

// train-ppq: trains the PPQ tactic's success nets for one attack task (tactics/ppq_train.h): labels
// with-ball moves executed from sampled situations, fits one net per move, picks the priority
// threshold on the progress set and writes the net file.
//
//   train-ppq --task 2v1|2v2|3v2|3v3|4v3 [--seed N] [--situations N] [--threads N] [--out FILE]
// Exit codes: 0 done, 2 bad input, 1 other.
#include <cstdio>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "librl/text.h"
#include "tactics/ppq_train.h"

int main(int argc, char** argv) {
  namespace tactics = stormer::tactics;
  namespace apps = stormer::apps;
  CLI::App app{"train-ppq: learn the PPQ tactic's success-probability nets (METHODS.md 6)"};
  tactics::PpqTrainSettings s;
  std::vector<std::string> tasks;
  for (const tactics::AttackTask& t : tactics::AttackTasks()) tasks.push_back(t.name);
  app.add_option("--task", s.task, "attack task: " + tactics::AttackTaskNames())
      ->check(CLI::IsMember(tasks))
      ->capture_default_str();
  app.add_option("--preset", s.preset, "parameter preset (physics, the skills' nets)")
      ->capture_default_str();
  app.add_option("--nets-dir", s.nets_dir, "the skills' nets (default data/nets)");
  app.add_option("--seed", s.seed, "training seed")
      ->check(CLI::Range(uint64_t{0}, uint64_t{1} << 62))
      ->capture_default_str();
  app.add_option("--threads", s.threads, "OpenMP threads (0 = all cores); same results")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  app.add_option("--situations", s.situations, "labelled with-ball situations")
      ->check(CLI::Range(10, 10000000))
      ->capture_default_str();
  app.add_option("--epochs", s.epochs, "Rprop epochs per net")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--eval-episodes", s.eval_episodes, "progress-set episodes per threshold")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--out", s.out, "net file (default ppq-<task>-<preset>-seed<N>.net)");
  if (const int code = apps::ParseOrExit(app, argc, argv, "train-ppq"); code >= 0) return code;
  return apps::GuardedRun("train-ppq", [&]() {
    const tactics::PpqTrainResult r = tactics::TrainPpq(s, [](const std::string& line) {
      std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    });
    const tactics::MoveSet moves(tactics::FindAttackTask(r.settings.task).num_attackers);
    std::printf("success labels per move:");
    for (size_t m = 0; m < r.positive_rate.size(); ++m) {
      std::printf(" %s %.2f", moves.Name(tactics::kPass + static_cast<int>(m)).c_str(),
                  r.positive_rate[m]);
    }
    std::printf("\nthreshold %.2f; wrote %s (%.1f s)\n", r.nets.threshold, r.settings.out.c_str(),
                r.seconds);
    return 0;
  });
}

// train-2v2: train-attack --task 2v2 under its own name (apps/train_attack_main.h).
//
//   train-2v2 [--learner iql|optimistic|nfq] [--seed N] [--episodes N] [--threads N] [--resume]
#include "apps/train_attack_main.h"

int main(int argc, char** argv) {
  return stormer::apps::TrainAttackMain(argc, argv, "train-2v2", "2v2");
}

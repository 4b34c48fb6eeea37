// train-attack: learns an attack task of the table (apps/train_attack_main.h).
//
//   train-attack --task 2v1|2v2|3v2|3v3|4v3 [--learner iql|optimistic|nfq|lambda] [--seed N]
//                [--episodes N] [--threads N] [--resume]
//   train-attack --list-learners
#include "apps/train_attack_main.h"

int main(int argc, char** argv) {
  return stormer::apps::TrainAttackMain(argc, argv, "train-attack", "");
}

// train-skill: trains one move's value nets (--skill NAME, one of the skill table's moves) by
// RTDP or fitted value iteration, with checkpoints, Ctrl-C stop and resume, and learning curves
// (apps/train_main.h).
//
//   train-skill --skill intercept --preset v19 [--trainer fvi] [--cycles N] [--resume]
#include "apps/train_main.h"

int main(int argc, char** argv) { return stormer::apps::TrainMain(argc, argv, "train-skill", ""); }

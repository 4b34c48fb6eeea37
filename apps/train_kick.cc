// train-kick: trains one kick speed class (--class 1.0|2.0|2.5|3.0) with RTDP; the kick's name
// for `train-skill --skill kick` (apps/train_main.h), with the same flags.
//
//   train-kick --class 2.5 --preset v19 --cycles 30 [--out kick-2.5-v19.net] [--resume]
#include "apps/train_main.h"

int main(int argc, char** argv) {
  return stormer::apps::TrainMain(argc, argv, "train-kick", "kick");
}

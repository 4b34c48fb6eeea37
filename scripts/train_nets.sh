#!/usr/bin/env bash
# Retrains the nets shipped in data/nets/ (or in the directory given as $1) with the documented
# commands: every move with its skill-table defaults (the settings of the shipped nets), seed 1,
# under both presets; then the attack's PPQ nets and learners (three seeds each, v19).
# Deterministic: the same command writes the same weights on any machine and for any --threads.
# Kick speed classes take 10 cycles (3.0: 20), as the README says.
# THREADS (default 1) sets --threads: one thread per run is the fastest on a loaded machine,
# where every lookahead's thread team waits for a descheduled core.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/data/nets}
bin=$root/build/bin
threads=${THREADS:-1}
mkdir -p "$out"
# Every run below starts afresh, and a fresh run refuses to overwrite a checkpoint (left behind by
# an interrupted earlier call of this script).
rm -f "$out"/*.ckpt
for preset in v19 paper; do
  for class in 1.0 2.0 2.5 3.0; do
    [ "$preset" = paper ] && [ "$class" = 3.0 ] && continue  # ball_speed_max 2.7
    cycles=10
    [ "$class" = 3.0 ] && cycles=20
    "$bin/train-kick" --class "$class" --preset "$preset" --cycles "$cycles" --threads "$threads" --quiet \
      --out "$out/kick-$class-$preset.net"
  done
  for move in intercept go-to-position dribble hold-ball; do
    "$bin/train-skill" --skill "$move" --preset "$preset" --threads "$threads" --quiet \
      --out "$out/$move-$preset.net"
  done
  "$bin/train-skill" --skill stop-ball --variant 0.1 --preset "$preset" --threads "$threads" --quiet \
    --out "$out/stop-ball-$preset.net"
  "$bin/train-skill" --skill stop-ball --variant 0.5 --preset "$preset" --threads "$threads" --quiet \
    --out "$out/stop-ball-0.5-$preset.net"
done
rm -f "$out"/*.ckpt

# The attack (v19 only: the task was calibrated under v19), for 2v1, 2v2 and 3v2. Each learner
# of the table (train-attack --list-learners) with seeds 1, 2, 3; the shipped file is the seed
# whose best curve point has the highest progress-set rate (column successes of the CSV; ties:
# the lower seed). The online learners run 40000 episodes in 2v1 / 2v2 and 20000 in 3v2; NFQ
# 6000 (fits are its cost); rollout 4000 (its rollouts are its cost; 3000 in 3v2), its episodes
# played at first with rules' moves, the share falling linearly to none, then a second iteration
# of 4000 (2000 in 3v2, to stay within 15 minutes per seed) over the first's policy.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for task in 2v1 2v2 3v2; do
  "$bin/train-ppq" --task "$task" --seed 1 --threads "$threads" --out "$out/ppq-$task-v19.net"
  for learner in $("$bin/train-attack" --list-learners); do
    extra=(--episodes 40000)
    [ "$task" = 3v2 ] && extra=(--episodes 20000)
    [ "$learner" = nfq ] && extra=(--episodes 6000)
    rollout_first=4000
    rollout_second=4000
    [ "$task" = 3v2 ] && rollout_first=3000 && rollout_second=2000
    [ "$learner" = rollout ] &&
      extra=(--episodes "$rollout_first" --teacher rules --teacher-start 1 --teacher-end 0)
    best=""
    best_goals=-1
    for seed in 1 2 3; do
      base="$work/tactic-$task-$learner-v19-seed$seed"
      "$bin/train-attack" --task "$task" --learner "$learner" --seed "$seed" --threads "$threads" --quiet \
        "${extra[@]}" --out "$base.net"
      if [ "$learner" = rollout ]; then
        # The second iteration: rollouts played by the first iteration's greedy policy.
        "$bin/train-attack" --task "$task" --learner rollout --seed "$seed" --threads "$threads" \
          --quiet --episodes "$rollout_second" --rollout-nets "$base.net" --out "$base-2.net"
        base="$base-2"
      fi
      goals=$(tail -n +2 "$base.csv" | cut -d, -f6 | sort -n | tail -1)
      if [ "$goals" -gt "$best_goals" ]; then
        best_goals=$goals
        best=$base
      fi
    done
    for ext in net csv svg; do cp "$best.$ext" "$out/tactic-$task-$learner-v19.$ext"; done
  done
done

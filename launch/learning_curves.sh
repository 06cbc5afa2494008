#!/usr/bin/env bash
# Runs the learning-curve set: GA, hill climber and random search, each seed,
# on each task given as a run config and an evaluation budget.
#
#   launch/learning_curves.sh OUT_DIR CONFIG EVALUATIONS [CONFIG EVALUATIONS ...]
#   launch/learning_curves.sh curves launch/configs/gait.toml 10000 launch/configs/morphology_small.toml 3000
#
# Writes OUT_DIR/TASK/ALGORITHM-SEED.json (the --summary), .log and
# .champion.toml (the --champion-scene), and one line per run to
# OUT_DIR/TASK/wall.tsv (algorithm, seed, wall seconds). TASK is the config's
# file name without .toml. SEEDS (default "1 2 3 4 5"), ALGORITHMS (default
# "ga hill_climber random_search"), JOBS (default 2) and SPRINGBOK (default
# build/springbok) come from the environment. JOBS runs go side by side at
# one simulation thread each: a run at two threads waits every generation for
# its batch's slowest robot, and bodies of different sizes make that wait
# long. Runs are niced to 19 so a shared machine's other work keeps priority.
# The seed-major job order means a set cut short still has every algorithm
# on the first seeds.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
springbok=${SPRINGBOK:-$root/build/springbok}
seeds=${SEEDS:-1 2 3 4 5}
algorithms=${ALGORITHMS:-ga hill_climber random_search}
jobs=${JOBS:-2}

if (($# < 3 || ($# - 1) % 2 != 0)); then
  echo "usage: $0 OUT_DIR CONFIG EVALUATIONS [CONFIG EVALUATIONS ...]" >&2
  exit 2
fi
out=$1
shift

list=$(mktemp)
trap 'rm -f "$list"' EXIT
while (($# > 0)); do
  config=$1 evaluations=$2
  shift 2
  task=$(basename "$config" .toml)
  mkdir -p "$out/$task"
  for seed in $seeds; do
    for algorithm in $algorithms; do
      echo "$config $evaluations $out/$task $algorithm $seed" >>"$list"
    done
  done
done

# one run: its summary, its log, and its wall time appended to the task's table
run_one() {
  local config=$1 evaluations=$2 dir=$3 algorithm=$4 seed=$5
  local start end
  start=$(date +%s.%N)
  nice -n 19 "$springbok" evolve --config "$config" --algorithm "$algorithm" --seed "$seed" \
    --generations 1000000 --max-evaluations "$evaluations" --threads 1 \
    --summary "$dir/$algorithm-$seed.json" --champion-scene "$dir/$algorithm-$seed.champion.toml" \
    >"$dir/$algorithm-$seed.log"
  end=$(date +%s.%N)
  awk -v a="$algorithm" -v s="$seed" -v t0="$start" -v t1="$end" \
    'BEGIN { printf "%s\t%s\t%.1f\n", a, s, t1 - t0 }' >>"$dir/wall.tsv"
  echo "$dir: $algorithm seed $seed: $(grep "^champion i" "$dir/$algorithm-$seed.log")"
}
export -f run_one
export springbok

# The runs in a process group of their own: stopping this script (Ctrl-C,
# kill) stops them too, rather than leaving them running unseen.
setsid xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ <"$list" &
runs=$!
trap 'kill -TERM -- -"$runs" 2>/dev/null; exit 130' INT TERM   # the EXIT trap removes $list
wait "$runs"

#!/usr/bin/env bash
# Retrain every shipped model with the commands and seeds that made them, then BC, then the
# results page. Two jobs at a time (one per core); each resumes from its checkpoint if stopped.
#   scripts/train_all.sh            (about 2 h on 2 cores)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
. ./env.sh
run() {  # algo task steps seed [randomisation profile]
  local name="$1_task$2"; [ "$2" = all ] && name="$1_all_tasks"
  python -m throw_policy.train --algo "$1" --task "$2" --steps "$3" --seed "$4" --out "models/$name" \
    --n-envs 1 --no-progress ${5:+--randomization "$5"}
}
(run sac 1 20000 1; run sac 2 20000 2; run residual 3 10000 3; run multitask all 20000 4; run sac_dr 2 15000 22 stack) &
(run sac 3 20000 3; run ddpg 1 20000 1; run sac_dr 3 15000 13; run ddpg 2 15000 2; run ddpg 3 15000 3) &
wait
for task in 1 2 3; do
  python -m throw_policy.bc --task "$task" --sources "models/sac_task$task" --out "models/bc_task$task"
done
python -m throw_policy.results

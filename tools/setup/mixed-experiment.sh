#!/usr/bin/env bash
# The main job: a real mixed-language RL-Glue experiment on loopback, where the Gymnasium world
# meets the RL-Glue one (README "Gymnasium and RL-Glue"):
#   rlbridge core                         the RL-Glue core (C++), on a free port
#   python -m rlglue.gymnasium serve      Gymnasium's CartPole-v1 (Python) served as an RL-Glue environment
#   rlbridge serve-agent actor-critic     the agent daemon (C++ neural actor-critic)
#   rlbridge experiment                   the experiment program (C++), printing learning progress
# Every process is started here and stopped on exit, whatever happens. Usage:
#   mixed-experiment.sh RLBRIDGE_BINARY [EPISODES] [PYTHON]
# PYTHON (default build/venv/bin/python, made by tools/setup/python-venv.sh) must have gymnasium.
# The per-episode report goes to main-job/YYYYmmdd-HHMMSS/episodes.csv in the binary's build folder.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
rlbridge=$1
episodes=${2:-200}
python=${3:-$root/build/venv/bin/python}
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# Readiness: the core prints the reference's listening line with the port it bound; we block on
# reading that line (bounded by a timeout) instead of guessing with sleeps.
exec 3< <(exec "$rlbridge" core --port 0 --sessions 1 2> "$work/core.log")
pids+=($!)
port=
while IFS= read -r -t 30 line <&3; do
  if [[ $line =~ ^RL-Glue\ is\ listening\ for\ connections\ on\ port=([0-9]+)$ ]]; then
    port=${BASH_REMATCH[1]}
    break
  fi
done
[[ -n $port ]] || { cat "$work/core.log"; echo "main job: rlbridge core did not report its port"; exit 1; }
cat <&3 > "$work/core.out" &   # keep draining the core's stdout so it can never block on it
pids+=($!)
echo "main job: rlbridge core listening on 127.0.0.1:$port"

# CartPole's velocities have no bounds, so the served task spec carries averages and standard
# deviations estimated over 2000 random steps (--stats-steps) for the agent's input normalisation.
PYTHONPATH=$root/python "$python" -m rlglue.gymnasium serve CartPole-v1 --port "$port" --seed 1 \
  --stats-steps 2000 2> "$work/env.log" &
pids+=($!)
# Settings from checks of 200 episodes on seeds 1-3 (README "Gymnasium and RL-Glue"): CartPole
# pays +1 a step, so with discount 0.99 values near 100 make the actor's steps large enough to
# collapse onto one action (about 9 steps an episode) unless the reward is scaled down.
"$rlbridge" serve-agent actor-critic --problem-type double-int --port "$port" --seed 1 \
  --a_step_size 0.01 --v_step_size 0.01 --discount 0.99 --r_scalator 0.1 2> "$work/agent.log" &
pids+=($!)
echo "main job: Gymnasium CartPole-v1 (Python, rlglue.gymnasium serve) and the C++ neural actor-critic"
echo "main job: connecting; $episodes episodes of at most 500 steps (the return is the steps balanced, 500 at best)"

# A folder per run under the build folder: a rerun never replaces an earlier run's report.
out=$(cd "$(dirname "$rlbridge")/.." && pwd)/main-job/$(date +%Y%m%d-%H%M%S)
report=$out/episodes.csv
if ! "$rlbridge" experiment --port "$port" --episodes "$episodes" --max-steps 500 --out "$out" \
       --report "file=episodes.csv,every=episode,columns=episode;episode_length;episode_return"; then
  echo "--- core log";        cat "$work/core.log"
  echo "--- environment log"; cat "$work/env.log"
  echo "--- agent log";       cat "$work/agent.log"
  echo "main job: the experiment failed"
  exit 1
fi
echo "main job: done; per-episode report in $report"

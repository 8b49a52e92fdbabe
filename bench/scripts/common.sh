# Shared by the bench scripts (sourced, not run).

# random_navigate_models BIN_DIR OUT_DIR N: N random-weight navigate actors
# OUT_DIR/agent<i>.actor for an N-UAV mission, as swarm-bench makes them (seed i + 1).
random_navigate_models() {
  local bin="$1" out="$2" n="$3" i
  mkdir -p "$out"
  for i in $(seq 0 $((n - 1))); do
    "$bin/swarm-model" random --out "$out/agent$i.actor" --mission navigate --role uav \
      --agent "$i" --agents "$n" --obs $((4 + 2 * n + 4 * (n - 1))) --seed $((i + 1)) >/dev/null
  done
}

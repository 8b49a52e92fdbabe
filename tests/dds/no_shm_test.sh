#!/bin/sh
# A realtime mission at 10 Hz (ground station, 3 swarm-onboard processes, the shipped navigate
# models) in a mount namespace of its own whose /dev/shm is a fresh, empty tmpfs: with the
# project's QoS profile nothing of Fast DDS may appear there (no shared-memory transport
# and no data sharing: config/qos/swarm_profiles.xml says why). Needs root (unshare,
# mount), as the network-namespace tests; CI runs as root.
# Usage: no_shm_test.sh BIN_DIR SOURCE_DIR DOMAIN
set -u
BIN="$1"; SRC="$2"; DOMAIN="$3"
[ "$(id -u)" = 0 ] || { echo "FAIL no_shm: needs root (unshare --mount, mount tmpfs)"; exit 1; }
TMP="$(mktemp -d /tmp/swarm_no_shm_XXXXXX)"
unshare --mount --propagation private sh -c '
  mount -t tmpfs swarm-test-shm /dev/shm || { echo "FAIL no_shm: cannot mount a tmpfs on /dev/shm"; exit 1; }
  "$1/swarm-groundstation" --mission "$2/config/missions/navigate.yaml" --seed 3 \
    --mode realtime --rate 10 --launch-onboard --models "$2/models/navigate" --domain "$3" \
    --qos "$2/config/qos/swarm_profiles.xml" --topic-prefix "no_shm_$$" --timeout 20 \
    --out "$4/out" >"$4/gs.log" 2>&1 &
  gs=$!
  # Fast DDS removes its segments when a process ends cleanly: look while the mission flies.
  n=0
  while kill -0 $gs 2>/dev/null && [ $n -lt 600 ]; do
    ls -A /dev/shm >>"$4/shm.txt"; sleep 0.1; n=$((n + 1))
  done
  kill $gs 2>/dev/null
  wait $gs
  echo "ground station exit status $?"
' sh "$BIN" "$SRC" "$DOMAIN" "$TMP"
status=0
grep -q '"steps": 25' "$TMP/out/summary.json" 2>/dev/null ||
  { echo "FAIL no_shm: the mission did not fly its 25 steps:"; cat "$TMP/gs.log"; status=1; }
if [ -s "$TMP/shm.txt" ]; then
  echo "FAIL no_shm: Fast DDS wrote to /dev/shm during the mission:"; head -20 "$TMP/shm.txt"; status=1
fi
[ $status -eq 0 ] && { echo "no_shm: 25 steps flown, /dev/shm left empty"; rm -rf "$TMP"; } ||
  echo "files kept in $TMP"
exit $status

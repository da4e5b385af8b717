# needlesteerd for a test script, which sources this file: start_daemon runs it in the background
# and returns once it is ready to answer (its log says "needlesteerd ready"); stop_daemon stops it
# with SIGTERM and waits for its end. A daemon that stops before it is ready, or is not ready
# within 60 s, fails the script with its log. The script's EXIT trap calls stop_daemon, so that a
# failed check leaves no daemon behind:
#   source "$(dirname "${BASH_SOURCE[0]}")/daemon_helper.sh"
#   trap 'stop_daemon || true' EXIT
#   start_daemon "$daemon" "$work/daemon.log" --set gel.target_nodes=300
#   ...
#   stop_daemon || fail "needlesteerd did not stop cleanly"

daemon_pid=""

# start_daemon PROGRAM LOG [ARGUMENT...]: PROGRAM ARGUMENT... in the background, its output (stdout
# and stderr) to LOG, its pid in daemon_pid.
start_daemon() {
  local program=$1 log=$2
  shift 2
  "$program" "$@" >"$log" 2>&1 &
  daemon_pid=$!
  local waited
  for ((waited = 0; waited < 600; ++waited)); do  # 60 s in steps of 0.1 s
    grep -q "needlesteerd ready" "$log" && return 0
    kill -0 "$daemon_pid" 2>/dev/null || break
    sleep 0.1
  done
  echo "FAILED: needlesteerd did not get ready: $program $*" >&2
  cat "$log" >&2
  stop_daemon || true
  exit 1
}

# stop_daemon: SIGTERM to the daemon start_daemon started, and its end awaited; returns its exit
# status (0: a clean stop; 0 too when none runs).
stop_daemon() {
  [[ -n $daemon_pid ]] || return 0
  local pid=$daemon_pid status=0
  daemon_pid=""
  kill "$pid" 2>/dev/null || true
  wait "$pid" || status=$?
  return "$status"
}

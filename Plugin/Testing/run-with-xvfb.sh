#!/bin/sh
# run-with-xvfb.sh COMMAND ARGS...: run COMMAND under `xvfb-run -a`, retrying (up to 3 runs) only when
# the run failed with ParaView's "bad X server connection" start-up error, which happens now and then
# under Xvfb. Any other failure is returned at once.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3; do
  xvfb-run -a -s "-screen 0 1280x1024x24" "$@" >"$log" 2>&1
  rc=$?
  cat "$log"
  if [ "$rc" -eq 0 ] || ! grep -q "bad X server connection" "$log"; then
    exit "$rc"
  fi
  echo "run-with-xvfb.sh: attempt $attempt hit 'bad X server connection', retrying" >&2
done
exit "$rc"

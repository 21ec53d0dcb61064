#!/bin/sh
# run-pvserver-test.sh MPIEXEC PVSERVER PVPYTHON RANKS SCRIPT ARGS...
# Starts pvserver on RANKS MPI ranks on a free port, runs `PVPYTHON SCRIPT ARGS... --connect PORT`
# as its client, stops the server, and exits with the client's exit code.
set -u
mpiexec=$1 pvserver=$2 pvpython=$3 ranks=$4
shift 4
log=$(mktemp)
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
"$mpiexec" --allow-run-as-root --oversubscribe -n "$ranks" "$pvserver" --server-port="$port" > "$log" 2>&1 &
server=$!
# wait until it accepts connections (at most 60 s)
i=0
until grep -q "Accepting connection" "$log"; do
  i=$((i + 1))
  if [ $i -gt 120 ] || ! kill -0 $server 2>/dev/null; then
    echo "pvserver did not start:" >&2
    cat "$log" >&2
    kill $server 2>/dev/null
    exit 1
  fi
  sleep 0.5
done
"$pvpython" "$@" --connect "$port"
status=$?
# the server exits when its client disconnects; make sure
sleep 1
kill $server 2>/dev/null
wait $server 2>/dev/null
echo "--- pvserver output"
cat "$log"
rm -f "$log"
exit $status

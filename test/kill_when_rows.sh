#!/usr/bin/env bash
# kill_when_rows.sh FILE ROWS COMMAND...: runs COMMAND in a session of its own, waits
# until FILE holds at least ROWS complete lines, then SIGKILLs every process of that
# session at once (as a batch system's kill would: mpirun and each rank, which Open MPI
# puts in process groups of their own) and waits until none is left. Exit 0 once all are
# gone; 1 if FILE never got ROWS lines within 60 s, or a process outlived the kill.
set -u
file=$1 rows=$2
shift 2
setsid "$@" >/dev/null 2>&1 &
sid=$!
members() {  # live (non-zombie) processes of session $sid, from /proc (no procps needed)
  local f line
  for f in /proc/[0-9]*/stat; do
    read -r line 2>/dev/null <"$f" || continue
    set -- ${line##*) }  # after the command name: state ppid pgrp session ...
    [[ $# -ge 4 && $4 == "$sid" && $1 != Z ]] && echo "${f//[^0-9]/}"
  done
}
status=0
for ((i = 0; i < 1200; ++i)); do
  [[ -f $file ]] && (($(wc -l <"$file") >= rows)) && break
  sleep 0.05
done
((i == 1200)) && status=1
kill -KILL $(members) 2>/dev/null
wait "$sid" 2>/dev/null
for ((i = 0; i < 200; ++i)); do
  [[ -z $(members) ]] && exit $status
  sleep 0.05
done
echo "kill_when_rows.sh: processes of session $sid outlived SIGKILL: $(members)" >&2
exit 1

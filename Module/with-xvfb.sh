#!/bin/sh
# Runs a command inside its own Xvfb server:  sh Module/with-xvfb.sh COMMAND [ARGS...]
#
# Xvfb picks a free display itself (-displayfd: it takes the first display whose lock
# file it can create, atomically, and writes the number when it accepts connections), so
# runs started together never share a server or a display number.  Two things made Xvfb
# refuse clients, and VTK then aborts with "bad X server connection":
# - the server reset: when its last client disconnects, an X server resets, and a client
#   connecting meanwhile is refused (a test starting as the other one ends; one re-open in
#   a few dozen, measured); -noreset;
# - the client limit: each vtkRenderWindow holds its own X connection, and Xvfb's default
#   of 256 clients is reached by a program that keeps many windows ("Maximum number of
#   clients reached"); -maxclients 2048.
# Only the server's start-up is retried; the command runs once and its exit status is
# returned.
set -u
[ $# -gt 0 ] || { echo "usage: with-xvfb.sh COMMAND [ARGS...]" >&2; exit 2; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/nnsvolume-xvfb.XXXXXX")
pid=
cleanup()
{
  [ -n "$pid" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
display=
for try in 1 2 3; do
  : >"$dir/display"
  Xvfb -displayfd 3 -nolisten tcp -screen 0 1280x1024x24 -maxclients 2048 -noreset \
    3>"$dir/display" >"$dir/log" 2>&1 &
  pid=$!
  waited=0
  while [ ! -s "$dir/display" ] && kill -0 "$pid" 2>/dev/null && [ $waited -lt 300 ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  display=$(cat "$dir/display")
  [ -n "$display" ] && kill -0 "$pid" 2>/dev/null && break
  echo "with-xvfb.sh: Xvfb did not start (try $try of 3):" >&2
  cat "$dir/log" >&2
  kill "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  pid=
  display=
done
[ -n "$display" ] || exit 1
DISPLAY=":$display" "$@"

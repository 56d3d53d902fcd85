#!/bin/sh
# Runs UI tests on a virtual screen of SIZE (WIDTHxHEIGHT) with a window manager (openbox) decorating the
# windows, as a user's desktop does: on_screen.sh SIZE TEST_BINARY [ARGS...]
size=$1
shift
exec xvfb-run -a -s "-screen 0 ${size}x24" sh -c '
openbox >/dev/null 2>&1 &
wm=$!
METAVOL_TEST_WM=1 "$@"
code=$?
kill $wm 2>/dev/null
exit $code' on_screen "$@"

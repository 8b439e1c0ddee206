#!/bin/sh
# Runs a command (a GUI test under xvfb-run) with the openbox window manager when it is
# installed, so that windows get a frame, a title bar and maximising as on a desktop; without
# it, as it is.
wm=""
if command -v openbox >/dev/null 2>&1; then
    openbox >/dev/null 2>&1 &
    wm=$!
    sleep 1
fi
"$@"
rc=$?
if [ -n "$wm" ]; then
    kill "$wm" 2>/dev/null
fi
exit $rc

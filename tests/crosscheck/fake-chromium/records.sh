#!/bin/sh
# A stand-in for Chromium that says whom it ran as and how it was started, in
# $GLINT_FAKE_CHROMIUM_LOG, and then prints an empty page.
{ echo "uid=$(id -u)"; for a in "$@"; do echo "arg=$a"; done; } > "$GLINT_FAKE_CHROMIUM_LOG"
echo "<html><body></body></html>"

#!/bin/sh
# A stand-in for Chromium on a kernel that gives it no sandbox: without
# --no-sandbox it stops as Chromium does; with it, it records its arguments.
for a in "$@"; do
  if [ "$a" = "--no-sandbox" ]; then exec "$(dirname "$0")/records.sh" "$@"; fi
done
echo "[1:1:0101/000000.000000:FATAL:zygote_host_impl_linux.cc(128)] No usable sandbox! Update your kernel or see https://chromium.googlesource.com/chromium/src/+/main/docs/linux/suid_sandbox_development.md" >&2
exit 1

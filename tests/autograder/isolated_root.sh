#!/usr/bin/env bash
# tests/autograder/isolated_root.sh GLINT SOURCE WORK [MESHES]
# The autograder zip on a machine that has nothing but the C library: a root
# holding only glibc (this system's libc6 objects), a static bash and a static
# busybox (the shell and coreutils every Gradescope image has; they load no
# libraries) and Gradescope's /autograder layout with the zip unpacked in
# /autograder/source. Under chroot, in a private mount namespace, setup.sh runs
# once as it would when Gradescope builds the image, then run_autograder for a
# passing, a failing, a broken and an empty submission; each results.json is
# checked (validate_results.cmake), and the passing run's loader trace must
# show every object coming from the bundle or the C library.
# Exit 77 (ctest SKIP_RETURN_CODE) when the isolation cannot be built here.
# ZIP=FILE uses that autograder.zip instead of writing one (by hand only).
# OMIT=NAME removes that file from the unpacked bundle first: the way to see
# this test fail when the bundle lacks a library (e.g. OMIT=libzstd.so.1).
set -u
GLINT=$1 SOURCE=$2 WORK=$3 MESHES=${4:-}
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "not root: chroot and a mount namespace need it"
for tool in unshare chroot mount; do command -v "$tool" >/dev/null || skip "no $tool"; done
bash_static=$(command -v bash-static) || skip "no bash-static (apt-get install bash-static; scripts/install-deps.sh)"
busybox=$(command -v busybox) || skip "no busybox (apt-get install busybox-static)"
for f in "$bash_static" "$busybox"; do
  # A dynamic one would need libraries in the root that are not the C library's.
  if head -c 4096 "$f" | grep -qa 'ld-linux'; then skip "$f is not static (it names an ELF interpreter)"; fi
done

rm -rf "$WORK"
mkdir -p "$WORK"
out="$WORK/out"
mesh_args=()
[ -n "$MESHES" ] && [ -d "$MESHES" ] && mesh_args=(--meshes "$MESHES")
if [ -n "${ZIP:-}" ]; then  # by hand: an autograder.zip already written, to save the trace
  mkdir -p "$out" && cp "$ZIP" "$out/autograder.zip"
else
  env -u GLINT_ROOT -u GLINT_MESHES "$GLINT" autograder --task lambert --timeout 120 "${mesh_args[@]}" --out "$out" \
    || fail "glint autograder exited $?"
fi
[ -f "$out/autograder.zip" ] || fail "no $out/autograder.zip"
echo "autograder.zip: $(($(stat -c %s "$out/autograder.zip") / 1024)) KiB"

root="$WORK/root"
mkdir -p "$root"/{bin,usr/bin,lib64,lib/x86_64-linux-gnu,tmp,proc,dev,autograder/source,autograder/submission,autograder/results}
chmod 1777 "$root/tmp"
# The C library: the shared objects of libc6, under their own paths.
if command -v dpkg >/dev/null; then
  mapfile -t libc < <(dpkg -L libc6 | grep -E '^/(usr/)?lib[^/]*/([^/]+/)?[^/]+\.so(\.[0-9]+)*$')
else
  mapfile -t libc < <(ls /lib64/ld-linux-x86-64.so.2 /lib/x86_64-linux-gnu/{ld-linux-x86-64,libc,libm,libmvec,libpthread,libdl,librt,libresolv,libutil,libanl,libnsl,libnss_*,libBrokenLocale,libthread_db,libc_malloc_debug}.so* 2>/dev/null)
fi
[ ${#libc[@]} -gt 5 ] || fail "found no C library objects to copy (${libc[*]})"
for f in "${libc[@]}"; do
  mkdir -p "$root$(dirname "$f")"
  cp -L "$f" "$root$f"
done
cp "$bash_static" "$root/bin/bash"
ln -s bash "$root/bin/sh"
ln -s ../../bin/bash "$root/usr/bin/bash"
cp "$busybox" "$root/bin/busybox"
for applet in $("$busybox" --list); do
  case $applet in sh|ash|bash|busybox) continue ;; esac
  [ -e "$root/bin/$applet" ] || ln -s busybox "$root/bin/$applet"
done
ln -s ../../bin/busybox "$root/usr/bin/env"
touch "$root/dev/null"

(cd "$root/autograder/source" && cmake -E tar xf "$out/autograder.zip") || fail "cannot unpack the zip"
for f in setup.sh run_autograder glint/bin/glint glint/libexec/glint; do
  [ -e "$root/autograder/source/$f" ] || fail "the zip has no $f at its root"
done
if [ -n "${OMIT:-}" ]; then
  found=$(find "$root/autograder/source/glint" -name "$OMIT")
  [ -n "$found" ] || fail "OMIT=$OMIT: no such file in the bundle"
  echo "OMIT: removing $found"
  rm -f $found
fi

# in_root COMMAND...: runs COMMAND under chroot in a mount namespace of its own,
# with /proc and /dev/null (Gradescope's containers have both), nothing else.
in_root() {
  unshare --mount --propagation private -- /bin/sh -c '
    root=$1; shift
    mount -t proc proc "$root/proc" && mount --bind /dev/null "$root/dev/null" || exit 90
    exec chroot "$root" /usr/bin/env -i PATH=/usr/bin:/bin HOME=/tmp "$@"' in_root "$root" "$@"
}
in_root /bin/true
case $? in
  0) ;;
  90) skip "cannot mount /proc or /dev/null in a new mount namespace here" ;;
  *) skip "unshare --mount / chroot not permitted here" ;;
esac

echo "--- setup.sh (as Gradescope runs it when it builds the image)"
in_root /bin/bash /autograder/source/setup.sh >"$WORK/setup.log" 2>&1
rc=$?
cat "$WORK/setup.log"
[ $rc -eq 0 ] || fail "setup.sh exited $rc in the isolated root"
[ -x "$root/autograder/run_autograder" ] || fail "setup.sh left no executable /autograder/run_autograder"

# Each submission: fresh submission/ and results/, then run_autograder run as
# Gradescope runs it (executed, so its #! line is used too).
run_submission() {
  local name=$1; shift
  rm -rf "$root/autograder/submission" "$root/autograder/results" "$root/tmp/ld"
  mkdir -p "$root/autograder/submission" "$root/autograder/results" "$root/tmp/ld"
  cp "$@" "$root/autograder/submission/"
  local trace=()
  [ "$name" = pass ] && trace=(LD_DEBUG=files LD_DEBUG_OUTPUT=/tmp/ld/ld)
  in_root "${trace[@]}" /autograder/run_autograder >"$WORK/$name.log" 2>&1
  local rc=$?
  [ $rc -eq 0 ] || { cat "$WORK/$name.log"; fail "$name: run_autograder exited $rc"; }
  local json="$root/autograder/results/results.json"
  [ -s "$json" ] || { cat "$WORK/$name.log"; fail "$name: no /autograder/results/results.json"; }
  cp "$json" "$WORK/$name.json"
  [ "$name" = pass ] && cp -r "$root/tmp/ld" "$WORK/pass-ld"
  cmake -DJSON="$json" -DEXPECT="$name" -P "$SOURCE/tests/autograder/validate_results.cmake" \
    || { cat "$WORK/$name.log"; fail "$name: results.json is not what Gradescope should get"; }
}
run_submission pass "$SOURCE/shaders/lambert.vert" "$SOURCE/shaders/lambert.frag"
run_submission fail "$SOURCE/tests/corpus/lambert/buggy/light-reversed/shader.vert" \
  "$SOURCE/tests/corpus/lambert/buggy/light-reversed/shader.frag"
run_submission broken "$SOURCE/tests/corpus/lambert/broken/syntax-error/shader.vert" \
  "$SOURCE/tests/corpus/lambert/broken/syntax-error/shader.frag"
echo "my shaders are in the other folder" >"$WORK/README.txt"
run_submission empty "$WORK/README.txt"

# The passing run's loader trace (glint and its isolated child): every object
# it ran came from the bundle or is the C library copied in.
mapfile -t loaded < <(cat "$WORK"/pass-ld/ld.* 2>/dev/null | sed -n 's/.*calling init: \(\/[^ ]*\).*/\1/p' | sort -u)
[ ${#loaded[@]} -gt 10 ] || fail "the passing run's loader trace names ${#loaded[@]} objects: was it traced?"
outside=()
bundled=0
for f in "${loaded[@]}"; do
  case $f in
    /autograder/source/glint/*) bundled=$((bundled + 1)) ;;
    *) printf '%s\n' "${libc[@]}" | grep -qx "$f" || [ "$f" = /lib64/ld-linux-x86-64.so.2 ] || outside+=("$f") ;;
  esac
done
[ ${#outside[@]} -eq 0 ] || fail "loaded from neither the bundle nor the C library: ${outside[*]}"
printf '%s\n' "${loaded[@]}" | grep -q '/glint/lib/dri/swrast_dri.so$' || fail "llvmpipe was not loaded from the bundle"
echo "passing run: ${#loaded[@]} objects loaded, $bundled from the bundle, the rest the C library"
echo "all four submissions graded in the isolated root"

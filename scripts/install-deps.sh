#!/usr/bin/env bash
# Installs everything glint needs from Debian 12's archive. Idempotent: packages
# already present are skipped, so a second run costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  clang-14 clang libclang-rt-14-dev  # the sanitize preset: ASan/UBSan runtimes, libFuzzer (-fsanitize=fuzzer)
  clang-format-14 clang-tidy-14 python3  # scripts/lint.sh (.clang-format, .clang-tidy; scripts/lint_tidy.py)
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgles-dev libepoxy-dev
  glslang-dev glslang-tools  # glslang-tools: the CMake package config insists on glslangValidator
  libglm-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libpng-dev libtinyobjloader-dev libzip-dev
  libgtest-dev libgmock-dev librapidcheck-dev
  libbenchmark-dev  # bench/reference_bench.cpp: the reference's stages (bench/run.sh)
  gnuplot-nox
  chromium  # --cross-check browser (WebGL 2 on SwiftShader); tests/report and tests/crosscheck
  piglit    # glint export --piglit: its shader_runner checks the exported files (tests/piglit, bench/)
  help2man  # the man page, generated from glint --help at build time (packaging/)
  file      # cpack's DEB generator finds the ELF files for dpkg-shlibdeps with it
  lintian man-db  # tests/install: lintian on the .deb, man -l on its page
  bash-static busybox-static  # tests/autograder/isolated_root.sh: the shell and tools of a root that holds only glibc and the zip
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

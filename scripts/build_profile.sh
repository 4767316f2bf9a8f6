#!/usr/bin/env bash
# Where a clean build's time goes: clones REV (default HEAD) into a scratch folder, configures Release with a
# compiler launcher that logs each file's wall time, builds with -j$(nproc), and prints the wall time, the
# per-target sums and the ten slowest files. Extra arguments go to cmake (e.g. -DRGBD_UNITY_BUILD=OFF
# for every file on its own). Usage: scripts/build_profile.sh [REV] [cmake args...]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
rev=${1:-HEAD}; shift || true
work=$(mktemp -d /tmp/rgbd_build_profile.XXXXXX)
trap 'rm -rf "$work"' EXIT
git clone -q "$repo" "$work/src" && git -C "$work/src" checkout -q "$rev"
cat >"$work/launcher.sh" <<'LAUNCH'
#!/usr/bin/env bash
# Runs one compiler command and appends "seconds output-file" to $RGBD_PROFILE_LOG.
start=$(date +%s.%N); "$@"; rc=$?; end=$(date +%s.%N)
out=""; prev=""; for a in "$@"; do [ "$prev" = "-o" ] && out=$a; prev=$a; done
echo "$(echo "$end - $start" | bc) $out" >>"$RGBD_PROFILE_LOG"; exit $rc
LAUNCH
chmod +x "$work/launcher.sh"
export RGBD_PROFILE_LOG=$work/files.txt
start=$(date +%s)
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$work/launcher.sh" "$@" >/dev/null
cmake --build "$work/build" -j"$(nproc)" >"$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
end=$(date +%s)
echo "clean build of $(git -C "$work/src" rev-parse --short HEAD) $*: $((end - start)) s wall on $(nproc) cores," \
     "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs) family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | xargs)"
awk '{s+=$1} END {printf "compile time summed over files: %.0f s (%d commands)\n", s, NR}' "$RGBD_PROFILE_LOG"
echo "per target (s, files):"
awk '{n=split($2,a,"/"); t=a[2]; s[t]+=$1; c[t]++} END {for (t in s) printf "  %7.1f %3d %s\n", s[t], c[t], t}' "$RGBD_PROFILE_LOG" | sort -rn
echo "ten slowest files (s):"
sort -rn "$RGBD_PROFILE_LOG" | head -10 | sed 's/^/  /'

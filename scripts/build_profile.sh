#!/usr/bin/env bash
# Where a clean build's time goes, and a before/after comparison of two revisions on one machine.
#
#   scripts/build_profile.sh [REV] [cmake args...]
#       clones REV (default HEAD) into a scratch folder, configures Release the way REV's scripts/build.sh
#       does (its scripts/cmake_generator.sh picks the generator; a -G in the arguments overrides it) with a
#       compiler launcher that logs each file's wall time, builds every default target with -j$(nproc), and
#       prints the wall time, the per-target sums and the ten slowest files.
#   scripts/build_profile.sh --compare REV_A REV_B [REPEATS, default 2]
#       the clean builds of A and B alternately (A B A B ...), so that the machine's drift falls on both
#       sides alike; prints every build, then each side's median wall time.
# Extra arguments go to cmake (e.g. -DRGBD_UNITY_BUILD=OFF for every file on its own).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)

if [ "${1:-}" = "--compare" ]; then
  [ $# -ge 3 ] || { echo "usage: scripts/build_profile.sh --compare REV_A REV_B [REPEATS]" >&2; exit 2; }
  a=$2; b=$3; repeats=${4:-2}
  for rev in "$a" "$b"; do
    git -C "$repo" rev-parse --verify -q "$rev^{commit}" >/dev/null || { echo "build_profile: $rev is not a revision of $repo" >&2; exit 2; }
  done
  log=$(mktemp /tmp/rgbd_build_compare.XXXXXX)
  for ((i = 1; i <= repeats; ++i)); do
    for rev in "$a" "$b"; do
      bash "$0" "$rev" | tee -a "$log"
    done
  done
  echo "== medians over $repeats clean builds each, alternating"
  for rev in "$a" "$b"; do
    short=$(git -C "$repo" rev-parse --short "$rev")
    grep "^clean build of $short" "$log" | sed -E 's/.*: ([0-9]+) s wall.*/\1/' | sort -n |
      awk -v r="$rev" '{v[NR] = $1} END {m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2;
                       printf "  %s: median %s s (", r, m; for (i = 1; i <= NR; ++i) printf "%s%s", v[i], i < NR ? ", " : ""; print ")"}'
  done
  rm -f "$log"
  exit 0
fi

rev=${1:-HEAD}; shift || true
work=$(mktemp -d /tmp/rgbd_build_profile.XXXXXX)
trap 'rm -rf "$work"' EXIT
git clone -q "$repo" "$work/src" && git -C "$work/src" checkout -q "$rev"
cat >"$work/launcher.sh" <<'LAUNCH'
#!/usr/bin/env bash
# Runs one compiler or linker command and appends "seconds output-file" to $RGBD_PROFILE_LOG.
start=$(date +%s.%N); "$@"; rc=$?; end=$(date +%s.%N)
out=""; prev=""; for a in "$@"; do [ "$prev" = "-o" ] && out=$a; prev=$a; done
echo "$(echo "$end - $start" | bc) $out" >>"$RGBD_PROFILE_LOG"; exit $rc
LAUNCH
chmod +x "$work/launcher.sh"
export RGBD_PROFILE_LOG=$work/files.txt
generator=()
if [ -f "$work/src/scripts/cmake_generator.sh" ] && [[ " $* " != *" -G"* ]]; then
  # shellcheck disable=SC1091
  . "$work/src/scripts/cmake_generator.sh"
  read -r -a generator <<<"$(cmake_generator "$work/build")"
fi
start=$(date +%s)
cmake -S "$work/src" -B "$work/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER_LAUNCHER="$work/launcher.sh" -DCMAKE_CXX_LINKER_LAUNCHER="$work/launcher.sh" "$@" >/dev/null
cmake --build "$work/build" -j"$(nproc)" >"$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
end=$(date +%s)
used=$(grep -m1 '^CMAKE_GENERATOR:' "$work/build/CMakeCache.txt" | cut -d= -f2)
echo "clean build of $(git -C "$work/src" rev-parse --short HEAD) ($used) $*: $((end - start)) s wall on $(nproc) cores," \
     "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs) family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | xargs) model $(grep -m1 '^model' /proc/cpuinfo | cut -d: -f2 | xargs)"
awk '$2 ~ /\.o$/ {s+=$1; n++} END {printf "compile time summed over files: %.0f s (%d commands)\n", s, n}' "$RGBD_PROFILE_LOG"
awk '$2 !~ /\.o$/ {s+=$1; n++} END {printf "link time summed over executables: %.0f s (%d links)\n", s, n}' "$RGBD_PROFILE_LOG"
echo "per target (s, files):"
# The target is the path component that ends in .dir (Makefiles and Ninja lay the objects out alike).
awk '$2 ~ /\.o$/ {t="?"; n=split($2,a,"/"); for (i=1;i<=n;++i) if (a[i] ~ /\.dir$/) t=a[i]; sub(/\.dir$/,"",t); s[t]+=$1; c[t]++}
     END {for (t in s) printf "  %7.1f %3d %s\n", s[t], c[t], t}' "$RGBD_PROFILE_LOG" | sort -rn
echo "ten slowest files (s):"
grep '\.o$' "$RGBD_PROFILE_LOG" | sort -rn | awk 'NR <= 10 {print "  " $0}'  # awk reads to the end: no SIGPIPE under pipefail
echo "links (s):"
grep -v '\.o$' "$RGBD_PROFILE_LOG" | sort -rn | sed 's/^/  /'

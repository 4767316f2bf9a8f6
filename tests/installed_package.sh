#!/usr/bin/env bash
# The installed package: `cmake --install` to a temporary prefix, examples/plugin_icp configured and built
# out of tree against it with find_package(RgbdBench), its parameters listed by the installed
# rgbd-bench, and a run of it on a synthetic sequence in which every pair registers.
# Usage: installed_package.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1
src=$2
dir=$3
rm -rf "$dir"
mkdir -p "$dir"
cmake --install "$build" --prefix "$dir/prefix" > "$dir/install.log"
cmake -S "$src/examples/plugin_icp" -B "$dir/icp" -DCMAKE_PREFIX_PATH="$dir/prefix" > "$dir/configure.log" ||
  { cat "$dir/configure.log"; echo "FAIL: configure against the installed package"; exit 1; }
cmake --build "$dir/icp" -j2 > "$dir/build.log" 2>&1 || { tail -30 "$dir/build.log"; echo "FAIL: build"; exit 1; }
bin="$dir/prefix/bin/rgbd-bench"
lib="$dir/icp/libplugin_icp.so"
"$bin" methods --plugin "$lib" | tee "$dir/methods.txt" | head -3
grep -q "normal_radius (double, default 0.05" "$dir/methods.txt" || { echo "FAIL: parameters"; exit 1; }
"$bin" generate --output "$dir/seq" --scene room-4x5 --frames 6 --seed 2 > /dev/null
"$bin" run --quiet --method "plugin:$lib" --dataset "$dir/seq" --output "$dir/run" > "$dir/run.log" 2>&1 ||
  { cat "$dir/run.log"; echo "FAIL: run"; exit 1; }
ok=$(/usr/bin/python3 -c "import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print(sum(x['method_ok']=='1' for x in r), len(r))" "$dir/run/pairs.csv")
echo "pairs the plug-in registered: $ok"
[ "${ok% *}" = "${ok#* }" ] || { echo "FAIL: a pair failed"; exit 1; }
echo "PASS"

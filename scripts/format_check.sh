#!/usr/bin/env bash
# Whether the C++ sources follow .clang-format (Debian's clang-format 14): lists each file clang-format
# would change, with the number of places it would rewrite.
#   bash scripts/format_check.sh [SOURCE_DIR]          report only (exit 0 unless clang-format is missing)
#   FORMAT_CHECK_STRICT=1 bash scripts/format_check.sh  exit 1 when a file is not formatted
#   bash scripts/format_check.sh --fix                  format every checked file in place
# The tree is formatted in one formatting-only commit (--fix); until then the check reports. To enforce it,
# change the 0 on the STRICT line below to 1: CTest format.clang_format then fails on any unformatted file.
set -uo pipefail
STRICT=${FORMAT_CHECK_STRICT:-0}  # 1: enforce
fix=0
[ "${1:-}" = "--fix" ] && { fix=1; shift; }
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root" || exit 2
tool=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$tool" ]; then
  echo "format check: SKIPPED (clang-format-14 not installed: bash scripts/setup.sh installs it)"
  exit 77
fi
mapfile -t files < <(git ls-files -- 'harness/*.cpp' 'harness/*.hpp' 'harness/*.h' 'algorithms/*.cpp' 'algorithms/*.hpp' \
  'apps/*.cpp' 'apps/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'fuzz/*.cpp' 'examples/*.cpp' 'examples/*.hpp' 2>/dev/null)
if [ "$fix" = 1 ]; then
  "$tool" -i --style=file "${files[@]}"
  echo "format check: formatted ${#files[@]} files"
  exit 0
fi
# One clang-format for every file: --dry-run warns once per place it would change.
report=$("$tool" --style=file --dry-run "${files[@]}" 2>&1 | grep -- '-Wclang-format-violations' |
  awk -F: '{n[$1]++} END {for (f in n) printf "%s: %d place(s) not formatted\n", f, n[f]}' | sort)
unformatted=$(printf '%s' "$report" | grep -c . || true)
[ -n "$report" ] && printf '%s\n' "$report"
if [ "$unformatted" -eq 0 ]; then
  echo "format check: PASS (${#files[@]} files)"
  exit 0
fi
echo "format check: $unformatted of ${#files[@]} files not formatted (bash scripts/format_check.sh --fix)"
[ "$STRICT" = 1 ] && exit 1
echo "format check: REPORTED (not enforced: FORMAT_CHECK_STRICT=1 enforces it)"
exit 0

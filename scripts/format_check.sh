#!/usr/bin/env bash
# Whether the C++ sources follow .clang-format (Debian's clang-format 14): lists each file clang-format
# would change, with the number of places it would rewrite, and fails when there is one.
#   bash scripts/format_check.sh [SOURCE_DIR]          exit 1 when a file is not formatted
#   FORMAT_CHECK_STRICT=0 bash scripts/format_check.sh  report only
#   bash scripts/format_check.sh --fix                  format every checked file in place
#   bash scripts/format_check.sh --self-test            a planted unformatted file must fail the check
# Without clang-format the check is skipped (exit 77), except under CI=true, where it fails.
set -uo pipefail
STRICT=${FORMAT_CHECK_STRICT:-1}  # 0: report only
if [ "${1:-}" = "--self-test" ]; then
  here=$(cd "$(dirname "$0")" && pwd)
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/harness"
  cp "$here/../.clang-format" "$tmp/"
  printf 'int  main( ) {return 0;}\n' >"$tmp/harness/planted.cpp"
  printf 'int main() { return 0; }\n' >"$tmp/harness/tidy.cpp"
  git -C "$tmp" init -q && git -C "$tmp" add -A
  out=$(FORMAT_CHECK_STRICT=1 bash "$0" "$tmp" 2>&1)
  rc=$?
  if [ "$rc" = 77 ]; then echo "$out"; exit 77; fi
  if [ "$rc" = 1 ] && grep -q '^harness/planted.cpp: ' <<<"$out" && ! grep -q '^harness/tidy.cpp' <<<"$out"; then
    echo "format self-test: PASS (the planted file fails the check, the tidy one does not)"
    exit 0
  fi
  echo "format self-test: FAIL (exit $rc): $out"
  exit 1
fi
fix=0
[ "${1:-}" = "--fix" ] && { fix=1; shift; }
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root" || exit 2
tool=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$tool" ]; then
  echo "format check: SKIPPED (clang-format-14 not installed: bash scripts/setup.sh installs it)"
  [ "${CI:-}" = true ] && exit 1
  exit 77
fi
mapfile -t files < <(git ls-files -- 'harness/*.cpp' 'harness/*.hpp' 'harness/*.h' 'algorithms/*.cpp' 'algorithms/*.hpp' \
  'apps/*.cpp' 'apps/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'fuzz/*.cpp' 'examples/*.cpp' 'examples/*.hpp' 2>/dev/null)
if [ "${#files[@]}" -eq 0 ]; then
  echo "format check: SKIPPED (no C++ sources tracked by git under $root)"
  exit 77
fi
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
echo "format check: REPORTED (FORMAT_CHECK_STRICT=0: not enforced)"
exit 0

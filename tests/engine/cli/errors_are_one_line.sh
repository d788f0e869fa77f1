#!/usr/bin/env bash
# Every error swath prints is one line of printable text, whatever the arguments it quotes hold:
# file names, option values and commands with newlines, tabs, DEL and escape bytes in them.
# Usage: errors_are_one_line.sh SWATH SCRATCH_DIR
set -u
swath="$1"
dir="$2"
rm -rf "$dir" && mkdir -p "$dir"
failures=0

# expect_errors ARGS...: fails unless swath exits non-zero and every line it prints is one
# error ("swath: ...") of printable text; expect_one_line also wants exactly one such line.
expect_errors() {
  local err="$dir/stderr"
  "$swath" "$@" >/dev/null 2>"$err"
  local status=$?
  lines=$(wc -l <"$err")
  if [ "$status" -eq 0 ]; then
    echo "FAIL: swath $* exited 0"
    failures=$((failures + 1))
    return 1
  fi
  if LC_ALL=C grep -q '[[:cntrl:]]' "$err" || LC_ALL=C grep -qv '^swath: ' "$err"; then
    echo "FAIL: swath $* printed a line that is not an error of its own, or control characters:"
    cat -A "$err"
    failures=$((failures + 1))
    return 1
  fi
}
expect_one_line() {
  expect_errors "$@" || return
  if [ "$lines" -ne 1 ]; then
    echo "FAIL: swath $* printed $lines lines:"
    cat -A "$dir/stderr"
    failures=$((failures + 1))
  fi
}

bad=$'no\nsuch\t\x7f\x1b[31m.json'
expect_one_line info "$bad"
expect_one_line dem2image "$bad" "$dir/dem.tif" "$dir/out.tif"
expect_one_line ortho-grid "$bad" "$dir/out.tif" --step $'4\n5'
expect_one_line ortho-grid "$bad" "$dir/out.tif" --threads $'two\nthree'
expect_one_line ortho "$bad" "$dir/image.tif" "$dir/dem.tif" "$dir/out.tif"
expect_one_line $'bogus\ncommand'
printf 'not a table\n\x7f\n' >"$dir/jobs.csv"
expect_errors plan "$dir/jobs.csv"  # every problem of the table, a line each
# An ISD whose text itself holds a DEL where the parser stops.
printf '{"name_model": "x\x7fy' >"$dir/del.json"
expect_one_line info "$dir/del.json"

if [ "$failures" -ne 0 ]; then
  echo "$failures commands printed errors of more than one line"
  exit 1
fi
echo "every error was one printable line"

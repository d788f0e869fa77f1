#!/usr/bin/env bash
# SIGINT, SIGTERM and SIGHUP sent to real runs of `swath dem2image` at several moments: once the
# handlers are in place (reading the ISD and the DEM), once the temporary output exists
# (computing), half-way through (computing and writing blocks), and once the bar says "done"
# (the last compression, the close and the rename). Each moment is recognised, not guessed
# with a sleep: the process's blocked-signal mask, the temporary file, the progress bar.
# After every run: the exit status is 128 + the signal, the last line of stderr says what was
# interrupted, the process ended within a second of the signal (stretched by the load beyond
# the cores: see below), no temporary file remains, and the output is absent or has the
# reference run's values. A run signalled once the bar said "done" may have finished before
# the signal came: then it exits 0 with its summary line and its output.
#
# The three signals take one path (the waiting thread; only the name and the status differ),
# so each is sent at the two early moments, which cost little, and the two late ones, which
# cost half a run and a whole run, take one or two signals between them (SIGTERM, the
# scheduler's, at the last). The rename moment itself is cli.signal_at_rename's.
#
# SIGKILL, which nothing can catch, leaves its temporary file; the next run writing that output
# (the reference run) must remove it, since its writer has ended, and finish.
#
# usage: interrupt_runs.sh SWATH WORKDIR
set -euo pipefail
swath=$1
work=$2
rm -rf "$work"
mkdir -p "$work"

# A DEM large enough that one thread takes a few seconds over it (the bar shows after 1 s, and
# must be seen at half): the synthetic scene's, resampled to twelve times its size by GDAL
# (6144^2, about 4 s on one quiet core; 2048^2 took under a second once dem2image had its
# writer thread, too short to see the bar at half).
"$swath" synth "$work/scene" --size 512 --seed 7 --quiet
isd=$work/scene/linescan.json
dem=$work/dem.tif
gdal_translate -q -outsize 1200% 1200% -r bilinear -co TILED=YES -co COMPRESS=DEFLATE \
  "$work/scene/dem.tif" "$dem"

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

now() { date +%s.%N; }

# same A B: the same raster (its values and description; see same_output.sh).
source "$(dirname "${BASH_SOURCE[0]}")/same_output.sh"

# Waits until the command "$@" succeeds; false if $pid ends first or SWATH_INTERRUPT_WAIT
# seconds pass (60 by default; a sanitized Debug build needs minutes to reach half-way), and
# $waited says which.
wait_for() {
  local deadline=$(($(date +%s) + ${SWATH_INTERRUPT_WAIT:-60}))
  waited="the run ended before the moment came"
  until "$@"; do
    kill -0 "$pid" 2>/dev/null || return 1
    if [ "$(date +%s)" -ge "$deadline" ]; then
      waited="the moment did not come within ${SWATH_INTERRUPT_WAIT:-60} s"
      return 1
    fi
    sleep 0.01
  done
}

# The three signals blocked in the main thread: swath's handling is in place.
handlers_installed() {
  local mask
  mask=$(awk '/^SigBlk:/ {print $2}' "/proc/$pid/status" 2>/dev/null) || return 1
  [ -n "$mask" ] && (((0x$mask & 0x4003) == 0x4003))
}
temporary_exists() { compgen -G "$out/.lut.tif.*.tmp" >/dev/null; }
bar_at_half() { grep -q -- '50' "$err" 2>/dev/null; }
bar_done() { grep -q -- '- done\.' "$err" 2>/dev/null; }

# SIGKILL once the temporary file exists: it stays. The reference run into that folder
# removes it (its writer is dead), says so, and leaves only its own output.
out=$work/killed
pid=0
mkdir -p "$out"
"$swath" dem2image "$isd" "$dem" "$out/lut.tif" --threads 1 --quiet &
pid=$!
wait_for temporary_exists || fail "SIGKILL, waiting for the temporary file: $waited"
kill -s KILL "$pid"
wait "$pid" 2>/dev/null || true
left=$(compgen -G "$out/.lut.tif.*.tmp" || true)
[ -n "$left" ] || fail "SIGKILL: no temporary file left, so none to sweep"
"$swath" dem2image "$isd" "$dem" "$out/lut.tif" --threads 2 --quiet 2>"$out/stderr" ||
  fail "the run after SIGKILL failed: $(tail -n 1 "$out/stderr")"
for file in $left; do
  grep -qF "swath: removed $file, left by an earlier run" "$out/stderr" ||
    fail "the run after SIGKILL did not say it removed $file: $(cat "$out/stderr")"
done
if [ "$(ls -A "$out")" != "$(printf 'lut.tif\nstderr')" ]; then
  fail "after the run that followed SIGKILL: $(ls -A "$out")"
fi
mv "$out/lut.tif" "$work/reference.tif"

declare -A number=([INT]=2 [TERM]=15 [HUP]=1)
declare -A signals=([handlers_installed]="INT TERM HUP" [temporary_exists]="INT TERM HUP"
                    [bar_at_half]="INT HUP" [bar_done]="TERM")
for moment in handlers_installed temporary_exists bar_at_half bar_done; do
  for sig in ${signals[$moment]}; do
    out=$work/$moment.$sig
    err=$out/stderr
    mkdir -p "$out"
    "$swath" dem2image "$isd" "$dem" "$out/lut.tif" --threads 1 2>"$err" &
    pid=$!
    if ! wait_for "$moment"; then
      kill -s KILL "$pid" 2>/dev/null || true
      wait "$pid" || true
      fail "$moment $sig: $waited"
      continue
    fi
    sent=$(now)
    kill -s "$sig" "$pid"
    load=$(cut -d ' ' -f 1 /proc/loadavg)
    status=0
    wait "$pid" || status=$?
    seconds=$(awk -v a="$sent" -v b="$(now)" 'BEGIN {printf "%.3f", b - a}')
    last=$(tail -n 1 "$err")
    expected=$((128 + number[$sig]))
    echo "$moment SIG$sig: exit $status after ${seconds} s: $last"
    if [ "$moment" = bar_done ] && [ "$status" -eq 0 ] && [ -e "$out/lut.tif" ] &&
       [[ "$last" =~ ^dem2image:.*wrote\ $out/lut.tif$ ]]; then
      # The last close and rename take a few milliseconds: a signal that comes after swath's
      # last look at it finds the work done, the output in place (compared below).
      echo "$moment SIG$sig: the run had finished; its output is checked"
    else
      if [ "$status" -ne "$expected" ]; then
        fail "$moment SIG$sig: exit $status, expected $expected"
      fi
      if ! [[ "$last" =~ ^swath:\ dem2image\ interrupted\ by\ SIG$sig ]]; then
        fail "$moment SIG$sig: last line '$last'"
      fi
    fi
    # A second of this process's time: on a machine with more runnable work than cores (the
    # load when the signal was sent) a process gets cores / load of one, so the wall-clock
    # limit stretches by load / cores; never below a second.
    limit=$(awk -v l="$load" -v c="$(nproc)" 'BEGIN {x = l / c; printf "%.2f", (x > 1 ? x : 1)}')
    if awk -v s="$seconds" -v l="$limit" 'BEGIN {exit !(s >= l)}'; then
      fail "$moment SIG$sig: took $seconds s to stop (limit $limit s at load $load)"
    fi
    if compgen -G "$out/.*.tmp*" >/dev/null; then
      fail "$moment SIG$sig: left $(ls -A "$out")"
    fi
    if [ -e "$out/lut.tif" ] && ! same "$out/lut.tif" "$work/reference.tif"; then
      fail "$moment SIG$sig: lut.tif's values differ from the reference run's"
    fi
  done
done
if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "every interrupted run stopped cleanly"

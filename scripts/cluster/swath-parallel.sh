#!/usr/bin/env bash
# GNU parallel over the lines of `swath plan`: the parts on this machine's cores, or on other
# machines (--sshlogin) that see the same files at the same paths.
#
#   swath plan jobs.csv > parts.txt
#   scripts/cluster/swath-parallel.sh parts.txt 2                 # 2 at once, cores / 2 threads each
#   scripts/cluster/swath-parallel.sh parts.txt 1 --sshlogin 8/node1,8/node2   # 8 a node
#   swath plan jobs.csv --mosaics | parallel -j 2                 # once every part is done
#
# usage: swath-parallel.sh LINES.txt [JOBS] [PARALLEL OPTIONS...]
# Each line without its own --threads gets SWATH_THREADS threads (default: this machine's cores
# over JOBS, at least 1). Running it again redoes only what is missing (the lines carry
# --skip-existing); parallel's job log goes to LINES.txt.joblog.
set -euo pipefail
lines=${1:?usage: swath-parallel.sh LINES.txt [JOBS] [PARALLEL OPTIONS...]}
jobs=${2:-1}
shift $(($# >= 2 ? 2 : 1))
[ -r "$lines" ] || { echo "swath-parallel: cannot read $lines" >&2; exit 2; }
threads=${SWATH_THREADS:-$(($(nproc) / jobs > 0 ? $(nproc) / jobs : 1))}
awk -v t="$threads" '{ if ($2 != "mosaic" && index(" " $0 " ", " --threads ") == 0) $0 = $0 " --threads " t; print }' "$lines" |
  parallel --jobs "$jobs" --halt never --joblog "$lines.joblog" "$@"

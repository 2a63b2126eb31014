#!/bin/bash
# A/B of two planner_bench builds on one machine: each row run by the base and then the new
# build, alternately, three repetitions each, so that the machine's drift falls on both alike.
# Prints one line per row and build: "B|N row cpu[unit]: three CPU times | counters".
# Usage: bench/ab_planner_bench.sh NEW_BINARY BASE_BINARY > ab.txt; bench/ab_table.py ab.txt
set -eu
N=$1
B=$2
rows=(
  'plan/via:6/policy:0/knots:0/timed:0' 'plan/via:6/policy:1/knots:0/timed:0'
  'plan/via:6/policy:0/knots:1/timed:0'
  'plan/via:100/policy:0/knots:0/timed:0' 'plan/via:100/policy:1/knots:0/timed:0'
  'plan/via:1000/policy:0/knots:0/timed:0' 'plan/via:1000/policy:1/knots:0/timed:0'
  'plan/via:2000/policy:0/knots:0/timed:0' 'plan/via:2000/policy:1/knots:0/timed:0'
  'plan/via:5000/policy:0/knots:0/timed:0' 'plan/via:5000/policy:1/knots:0/timed:0'
  'plan/via:100/policy:0/knots:0/timed:1' 'plan/via:1000/policy:0/knots:0/timed:1'
  'plan/via:100/policy:1/knots:0/timed:1' 'plan/via:1000/policy:1/knots:0/timed:1'
  'shortestTime/via:100' 'shortestTime/via:1000'
)
for row in "${rows[@]}"; do
  for who in B N; do
    exe=${!who}
    out=$("$exe" --benchmark_filter="^${row}\$" --benchmark_repetitions=3 --benchmark_format=csv \
      2>/dev/null | grep -v "_mean\|_median\|_stddev\|_cv" | grep "^\"$row")
    cpus=$(echo "$out" | awk -F, '{print $4}' | sort -g | tr '\n' ' ')
    unit=$(echo "$out" | awk -F, '{print $5}' | head -1)
    extra=$(echo "$out" | head -1 | cut -d, -f10-)
    echo "$who $row cpu[$unit]: $cpus| $extra"
  done
done

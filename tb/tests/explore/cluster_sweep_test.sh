#!/usr/bin/env bash
# tools/cluster_sweep.py on a 2-worker LocalCluster against one normgen process: the merged CSVs
# must equal the single-process ones byte for byte but for the `# command=` line.
# Usage: cluster_sweep_test.sh NORMGEN PYTHON TOOL WORK_DIR identical|bad-input|worker-killed
#   identical      summary and per-pixel CSVs in 7 shards (most end inside a point's lines)
#   bad-input      bad sweep options exit 2 with normgen's one line, no CSV written; so do bad
#                  options of the tool, before any cluster starts
#   worker-killed  the first attempt at shard 2 SIGKILLs the Dask worker running it; the shard is
#                  rescheduled and the output is still identical
set -euo pipefail
normgen=$1 python=$2 tool=$3 work=$4 mode=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work"
grid=(--forms patent,reinsch,slerp --widths 10..16:2 --pixels 20,50 --psi-deg 10,45,120)

same_but_command() {  # expected actual
  diff <(grep -v '^# command=' "$1") <(grep -v '^# command=' "$2") >/dev/null ||
    { echo "$2 differs from $1:"; diff "$1" "$2" | head; exit 1; }
  [[ $(grep -c '^# command=cluster_sweep.py ' "$2") == 1 ]] || { echo "$2 lacks the cluster command line"; exit 1; }
  [[ $(grep -vc '^# ' "$2") -gt 2 ]] || { echo "$2 has no rows"; exit 1; }
}

"$normgen" sweep --no-progress "${grid[@]}" --csv single.csv --per-pixel-csv single.pixels.csv
case $mode in
identical)
  "$python" "$tool" --normgen "$normgen" --workers 2 --shards 7 --no-progress --csv merged.csv \
    --per-pixel-csv merged.pixels.csv -- "${grid[@]}"
  same_but_command single.csv merged.csv
  same_but_command single.pixels.csv merged.pixels.csv
  echo "cluster sweep: merged summary and per-pixel CSVs identical" ;;
bad-input)
  set +e
  "$python" "$tool" --normgen "$normgen" --workers 2 --shards 3 --no-progress --csv bad.csv -- --widths 5 2>bad.err
  code=$?
  set -e
  [[ $code == 2 && $(wc -l <bad.err) == 1 && ! -e bad.csv ]] && grep -q -- "--widths must list integers in \[6, 48\], got 5" bad.err ||
    { echo "bad input: exit $code, stderr:"; cat bad.err; exit 1; }
  for bad in "--shards 0 --" "-- --shard 1/2" "--csv /nonexistent-dir/x.csv --"; do
    set +e
    "$python" "$tool" --normgen "$normgen" $bad --pixels 10 2>bad.err
    code=$?
    set -e
    [[ $code == 2 ]] && grep -q "^cluster_sweep.py: error: " bad.err || { echo "$bad: exit $code:"; cat bad.err; exit 1; }
  done
  echo "cluster sweep: bad input exits 2 with one line" ;;
worker-killed)
  # The worker runs normgen through this wrapper, so the wrapper's parent is the worker process.
  cat >normgen-killing-worker <<WRAPPER
#!/usr/bin/env bash
if [[ " \$* " == *" --shard 2/"* ]] && mkdir "$work/killed" 2>/dev/null; then kill -9 \$PPID; exit 1; fi
exec "$normgen" "\$@"
WRAPPER
  chmod +x normgen-killing-worker
  "$python" "$tool" --normgen "$work/normgen-killing-worker" --workers 2 --shards 5 --no-progress --csv merged.csv \
    -- "${grid[@]}" 2>cluster.err || { cat cluster.err; exit 1; }
  [[ -d killed ]] || { echo "no worker was killed"; exit 1; }
  same_but_command single.csv merged.csv
  echo "cluster sweep: a worker killed during shard 2, the merged CSV still identical" ;;
*) echo "unknown mode $mode"; exit 2 ;;
esac

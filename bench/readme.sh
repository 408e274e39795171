#!/usr/bin/env bash
# Re-measure every figure of the README on the current commit (about 30 minutes on 2 cores).
#   bash bench/readme.sh [OUT]          logs and JSON in OUT (default out/readme/<commit>)
# Each step's log begins with the commit and the date; the README cites the commit.
set -uo pipefail
cd "$(dirname "$0")/.."
commit=$(git rev-parse --short HEAD)
out=${1:-out/readme/$commit}
mkdir -p "$out"
step() {  # step NAME COMMAND...: run one measurement, its output in $out/NAME.log
    local name=$1; shift
    { echo "# commit $commit, $(date -u +%FT%TZ): $*"; "$@"; echo "# rc $?"; } > "$out/$name.log" 2>&1
    echo "$name: $(tail -1 "$out/$name.log")"
}
step batch100 iras batch --seeds 1-100 --workers 2 --out "$out/b100" --no-pictures --force
for f in nudge slip nudge_peg slip_peg; do
    step "fault_$f" iras batch --seeds 1-20 --fault "$f" --workers 2 --out "$out/f_$f" --no-pictures --force
done
step demo_fresh python bench/demo.py --fresh --seeds 1-6 --markdown
step planning python bench/planning.py
step planning_pddl python bench/planning.py --section pddl --pddl-time-limit 30 --markdown
step geometry python bench/geometry.py
step throws python -m iras.geometry.throws
step engine python -m bench --markdown
step cell python bench/cell.py
step insertion python bench/insertion.py --jobs 2
step vision python bench/vision.py --n 200 --jobs 2 --eyes teleport

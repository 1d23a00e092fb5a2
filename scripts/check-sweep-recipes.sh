#!/usr/bin/env bash
# docs/SWEEPS.md shows the sweep recipes that CI tests; each shown copy must be exactly its file.
# A copy is the fenced code block right after a line `<!-- recipe: PATH -->` in docs/SWEEPS.md.
set -euo pipefail
cd "$(dirname "$0")/.."

doc=docs/SWEEPS.md
status=0
for file in scripts/slurm/sweep.sbatch scripts/parallel-sweep.sh; do
    shown=$(awk -v marker="<!-- recipe: $file -->" '
        $0 == marker { found = 1; next }
        found == 1 && /^```/ { found = 2; next }
        found == 2 && /^```/ { exit }
        found == 2 { print }' "$doc")
    if [[ -z $shown ]]; then
        echo "check-sweep-recipes: $doc shows no copy of $file (<!-- recipe: $file -->)" >&2
        status=1
    elif ! diff -u --label "$file" --label "$doc's copy" "$file" - <<<"$shown" >&2; then
        echo "check-sweep-recipes: $doc's copy of $file differs from the file" >&2
        status=1
    fi
done
((status == 0)) && echo "check-sweep-recipes: ok: $doc shows scripts/slurm/sweep.sbatch and scripts/parallel-sweep.sh as they are"
exit "$status"

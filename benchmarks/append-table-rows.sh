#!/usr/bin/env bash
# Usage: append-table-rows.sh RESULTS.md "## Section heading" < rows
# Inserts the table rows read from stdin after the last row of the first table under the
# section whose heading line starts with the given text (not at the end of the file,
# where another section's table may be). The file is replaced atomically.
set -euo pipefail
results=$1
heading=$2
rows=$(mktemp)
trap 'rm -f "$rows" "$results.tmp.$$"' EXIT
cat > "$rows"
grep -q -F -- "$heading" "$results" || { echo "append-table-rows.sh: no section '$heading' in $results" >&2; exit 1; }
awk -v heading="$heading" -v rows="$rows" '
  function emit(  line) { while ((getline line < rows) > 0) print line; done = 1 }
  !done && index($0, heading) == 1 { in_section = 1 }
  !done && in_section && /^\|/ { in_table = 1 }
  !done && in_table && !/^\|/ { emit(); in_section = in_table = 0 }
  { print }
  END { if (!done) emit() }
' "$results" > "$results.tmp.$$"
mv "$results.tmp.$$" "$results"

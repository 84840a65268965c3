#!/usr/bin/env bash
# Compares two results.csv files of `cmcl eval` by column name, in any row and column order.
# Columns that change from one run to the next are left out: wall_s, revision and every column
# whose name ends in _ms_median or _ms_total.
#
# usage: scripts/compare-results.sh A.csv B.csv
#        scripts/compare-results.sh --project A.csv   (prints the compared header and rows)
# exit 0 when the two agree, 1 when some row differs (the first differing rows are printed),
# 2 when a file cannot be read or is malformed, or when the headers have different column sets.
set -euo pipefail

project_only=false
if [[ $# -eq 2 && $1 == --project ]]; then
  project_only=true
  shift
  set -- "$1" "$1"
fi
if [[ $# -ne 2 ]]; then
  echo "usage: $0 A.csv B.csv | --project A.csv" >&2
  exit 2
fi
a=$1
b=$2
for f in "$a" "$b"; do
  if [[ ! -f $f || ! -r $f ]]; then
    echo "compare-results: cannot read $f" >&2
    exit 2
  fi
  if [[ -z $(head -n 1 "$f" | tr -d '\r') ]]; then
    echo "compare-results: $f has no header line" >&2
    exit 2
  fi
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export LC_ALL=C

# The fields of one CSV line as RFC 4180 quotes them (the writer quotes a field that holds a
# comma or a quote; no field of results holds a line break), each kept in its quoted form, one
# per line.
split_fields='
  function split_csv(line, out,    n, i, c, quoted, field) {
    n = 0; field = ""; quoted = 0
    for (i = 1; i <= length(line); i++) {
      c = substr(line, i, 1)
      if (c == "\"") quoted = !quoted
      if (c == "," && !quoted) { out[++n] = field; field = ""; continue }
      field = field c
    }
    out[++n] = field
    return n
  }'

# The columns of a header that take part, one per line in header order.
kept_columns() {
  head -n 1 "$1" | tr -d '\r' | awk "$split_fields"'
    { n = split_csv($0, f); for (i = 1; i <= n; i++) print f[i] }' |
    awk '$0 != "wall_s" && $0 != "revision" && $0 !~ /_ms_median$/ && $0 !~ /_ms_total$/'
}
kept_columns "$a" >"$work/order"
sort "$work/order" >"$work/cols-a"
kept_columns "$b" | sort >"$work/cols-b"
for f in "$a" "$b"; do
  dup=$(head -n 1 "$f" | tr -d '\r' | tr ',' '\n' | sort | uniq -d | head -n 1)
  if [[ -n $dup ]]; then
    echo "compare-results: $f names column '$dup' twice" >&2
    exit 2
  fi
done
if ! cmp -s "$work/cols-a" "$work/cols-b"; then
  echo "compare-results: the headers have different columns" >&2
  comm -23 "$work/cols-a" "$work/cols-b" | sed "s|^|  only in $a: |" >&2
  comm -13 "$work/cols-a" "$work/cols-b" | sed "s|^|  only in $b: |" >&2
  exit 2
fi

# Each data row reduced to the kept columns in the order of the first header, then the rows
# sorted.
project() {
  awk -v cols="$work/order" -v file="$1" "$split_fields"'
    BEGIN { n = 0; while ((getline c < cols) > 0) want[++n] = c }
    { sub(/\r$/, "") }
    NR == 1 { width = split_csv($0, h); for (i = 1; i <= width; i++) at[h[i]] = i; next }
    $0 == "" { next }
    {
      m = split_csv($0, f)
      if (m != width) {
        printf "compare-results: %s line %d has %d fields, the header %d\n", file, NR, m, width > "/dev/stderr"
        bad = 1; exit
      }
      line = ""
      for (k = 1; k <= n; k++) line = line (k > 1 ? "," : "") f[at[want[k]]]
      print line
    }
    END { if (bad) exit 3 }
  ' "$1" | sort
}
if ! project "$a" >"$work/rows-a" || ! project "$b" >"$work/rows-b"; then
  exit 2
fi

if $project_only; then
  paste -sd, "$work/order"
  cat "$work/rows-a"
  exit 0
fi
if cmp -s "$work/rows-a" "$work/rows-b"; then
  echo "compare-results: equal ($(wc -l <"$work/rows-a") rows, $(wc -l <"$work/cols-a") columns compared)"
  exit 0
fi
echo "compare-results: $a and $b differ ($(wc -l <"$work/rows-a") and $(wc -l <"$work/rows-b") rows)"
echo "columns: $(paste -sd, "$work/order")"
diff "$work/rows-a" "$work/rows-b" | grep '^[<>]' | sed "s|^< |  A: |; s|^> |  B: |" | head -n 10 || true
exit 1

#!/usr/bin/env bash
# Renders an eglider HTML report in headless Chromium (Debian's `chromium`) and checks it the way
# a reader's browser would see it: it loads without a single console message, and every expected
# section is in the DOM with at least one inline <svg>.
#
#   scripts/browser-check.sh REPORT.html OUTDIR [SECTION_ID ...]
#
# Without section ids, the ids report.json lists beside the HTML are expected. OUTDIR receives
# report.png (a 1280 x 4000 screenshot), dom.html (the DOM after load) and the browser logs.
# When chromium is missing it is installed through scripts/install-deps.sh --browser (as root,
# or with passwordless sudo); if that is impossible (no network, no root) the script exits 77,
# the ctest skip code, and says why. Exit 1: the report failed a check; 2: bad arguments.
set -euo pipefail

usage() {
  echo "usage: $0 REPORT.html OUTDIR [SECTION_ID ...]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
report=$1
out=$2
shift 2
[ -f "$report" ] || { echo "browser-check: no such report: $report" >&2; exit 2; }
mkdir -p "$out"
report_abs=$(cd "$(dirname "$report")" && pwd)/$(basename "$report")
here=$(cd "$(dirname "$0")" && pwd)

fail() {
  echo "browser-check: FAIL: $*" >&2
  exit 1
}

# --- chromium -----------------------------------------------------------------------------------
if ! command -v chromium >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ] && ! sudo -n true 2>/dev/null; then
    echo "browser-check: SKIP: chromium is not installed and installing it needs root" \
      "(run scripts/install-deps.sh --browser)" >&2
    exit 77
  fi
  echo "browser-check: installing Debian's chromium (scripts/install-deps.sh --browser)"
  if ! "$here/install-deps.sh" --browser </dev/null >"$out/install.log" 2>&1 \
    || ! command -v chromium >/dev/null 2>&1; then
    echo "browser-check: SKIP: chromium could not be installed (no network?); see" \
      "$out/install.log" >&2
    exit 77
  fi
fi
echo "browser-check: $(chromium --version 2>/dev/null | head -n 1)"

# --- render ---------------------------------------------------------------------------------------
# A fresh profile each time; --no-sandbox because test machines often run as root, where
# Chromium's sandbox refuses to start. The page needs no network: it is one self-contained file.
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
browser() {
  timeout 180 chromium --headless --no-sandbox --disable-gpu --no-first-run \
    --user-data-dir="$profile" --enable-logging=stderr --v=0 --hide-scrollbars "$@" \
    "file://$report_abs"
}
browser --window-size=1280,4000 --screenshot="$out/report.png" >"$out/screenshot.out" \
  2>"$out/screenshot.log" || fail "chromium exited with $? while taking the screenshot" \
  "(see $out/screenshot.log)"
browser --dump-dom >"$out/dom.html" 2>"$out/dom.log" \
  || fail "chromium exited with $? while dumping the DOM (see $out/dom.log)"
[ -s "$out/report.png" ] || fail "no screenshot was written"
[ -s "$out/dom.html" ] || fail "the DOM dump is empty"

# --- console --------------------------------------------------------------------------------------
# Chromium 156 logs every console message of the page as "INFO:CONSOLE:<line>] "<text>", source:
# <url> (<line>)", whatever its level (older builds wrote "CONSOLE(<line>)"). The report has no
# scripts, so any console message at all is the browser complaining about the page: an error.
# The dbus, GPU and sandbox warnings of a headless machine are not console messages and pass.
console=$(grep -h -E ':CONSOLE[:(]' "$out/screenshot.log" "$out/dom.log" || true)
if [ -n "$console" ]; then
  echo "$console" >&2
  fail "the page wrote console messages (above)"
fi

# --- sections and figures -------------------------------------------------------------------------
# "id" expects the section with at least one <svg>; "id:N" at least N (summary:0 for a section of
# tables). Without ids, the sections of report.json, each with whatever figures the file has.
if [ $# -eq 0 ]; then
  json=${report_abs%.*}.json
  [ -f "$json" ] || fail "no section ids given and no report.json beside the report ($json)"
  # "sections": ["summary", ...] on one line or several: the array's strings.
  mapfile -t ids < <(tr -d '\n' <"$json" | grep -o '"sections": *\[[^]]*\]' \
    | grep -o '"[a-z0-9-]*"' | sed -n '2,$p' | tr -d '"' | sed 's/$/:0/')
  [ ${#ids[@]} -gt 0 ] || fail "report.json lists no sections"
else
  ids=("$@")
fi

# "id count" per section: the <svg> elements inside each <section id=...>, in page order.
svg_counts() {
  grep -o -E '<section id="[^"]*"|</section>|<svg[ >]' "$1" | awk '
    /^<section id=/ { sub(/^<section id="/, ""); sub(/"$/, ""); current = $0; seen[current] = 1;
                      svg[current] += 0; next }
    /^<\/section>/ { current = ""; next }
    /^<svg/ { if (current != "") svg[current]++ }
    END { for (id in seen) print id, svg[id] }'
}
count_in() {
  printf '%s\n' "$1" | awk -v id="$2" '$1 == id { print $2; found = 1; exit } END { if (!found) print "" }'
}
rendered=$(svg_counts "$out/dom.html")
written=$(svg_counts "$report_abs")
bad=0
for spec in "${ids[@]}"; do
  id=${spec%%:*}
  least=1
  [ "$id" = "$spec" ] || least=${spec#*:}
  in_dom=$(count_in "$rendered" "$id")
  in_file=$(count_in "$written" "$id")
  if [ -z "$in_dom" ]; then
    echo "browser-check: section '$id' is not in the rendered page" >&2
    bad=1
  elif [ "$in_dom" -lt "$least" ]; then
    echo "browser-check: section '$id' has $in_dom <svg>, expected at least $least" >&2
    bad=1
  elif [ "$in_dom" != "${in_file:-0}" ]; then
    # A figure the file has but the DOM lacks: the parser lost it (malformed markup).
    echo "browser-check: section '$id': $in_dom <svg> rendered of ${in_file:-0} in the file" >&2
    bad=1
  else
    echo "browser-check: section $id: $in_dom svg"
  fi
done
[ $bad -eq 0 ] || fail "sections or figures missing from the rendered page"
echo "browser-check: OK: ${#ids[@]} sections, no console messages; screenshot $out/report.png"

#!/usr/bin/env bash
# ctest browser:report. Makes the report of a small campaign with every kind of analysis, using
# the built eglider, and checks it in headless Chromium (scripts/browser-check.sh): no console
# messages, every section in the DOM, a figure in each section that has one.
#
#   browser_report_test.sh EGLIDER SOURCE_DIR WORK_DIR
set -euo pipefail
eglider=$1
source_dir=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work"
campaign=$source_dir/campaigns/default.toml

# The default campaign (SYNTHETIC study-calibrated field) with 300 samples, and its analyses at
# the campaign's charge-to-mass ratio.
"$eglider" run "$campaign" --samples 300 --backend cpu --no-report --out results.h5 --quiet
"$eglider" zvc "$campaign" --qm -5.05072e-6 --resolution 256,128 --backend cpu --out zvc.h5 \
  >/dev/null
"$eglider" hover "$campaign" --sweep radius=0.065,0.1,0.25 --sweep distance_au=0.4,1,2.2 \
  --out hover.h5 >/dev/null
"$eglider" equilibria "$campaign" --qm -5.05072e-6 --out equilibria.h5 >/dev/null

# A tiny basin around the default hover point: 12 x 12 starts for six hours.
cat >basin.toml <<'TOML'
[campaign]
name = "basin-browser-test"
kind = "basin"
seed = 1
backend = "cpu"
[body]
mu = 0.0017
radius = 14.0
[orbit]
model = "cw"
period_days = 365.25
[spacecraft]
mass = 1.33
radius = 0.065
charge_to_mass = -5.05072e-6
srp = "cannonball"
c_abs = 0.14
c_spec = 0.43
c_diff = 0.43
[field]
source = "synthetic"
model = "study-calibrated"
outside = "error"
[initial]
position = [-42.0, 0.0, 0.0]
[propagation]
integrator = "dopri5"
duration = 21600.0
max_step = 600.0
[hold]
center = [-42.0, 0.0, 0.0]
radius = 6.0
[basin]
plane = "xy"
half_width = [10.0, 10.0]
resolution = [12, 12]
capture_radius = 2.0
TOML
"$eglider" run basin.toml --no-report --out basin.h5 --quiet

"$eglider" report results.h5 --analysis zvc.h5 --analysis hover.h5 --analysis equilibria.h5 \
  --analysis basin.h5 --out report.html

# summary and reproducibility are tables; every other section draws at least one figure.
exec bash "$source_dir/scripts/browser-check.sh" report.html browser summary:0 outcomes survival \
  distributions drivers reproducibility:0 zvc equilibria hover sweeps basin

#!/usr/bin/env bash
# The bad-input corpus of issue 16: each case gives graceloop one wrong input, as a careless
# user would, and passes when graceloop refuses it clearly: exit code 1, a message matching
# the case's pattern (which names the file, key or dataset), the output it was asked for not
# written and no temporary file (*.tmp*) left behind.
#
# Usage: bad_input.sh GRACELOOP SRCDIR WORKDIR CASE      (one case; CTest runs each as a test)
#        bad_input.sh GRACELOOP SRCDIR WORKDIR fixture   (the valid inputs the cases damage)
#        bad_input.sh --list                             (the case names)
#
# The fixture (WORKDIR/fixture) is a 0.5-day orbit of configs/scenarios/standard.yaml at
# d/o 20 with a coarse start-up force table, its noise series and a gravity recovery to
# degree 8: small, but written by the real stages.
set -uo pipefail

cases() { declare -F | awk '{print $3}' | sed -n 's/^case_//p'; }
if [ "${1:-}" = --list ]; then set -- - - - --list; fi
exe=$1 src=$2 work=$3 name=$4
fix=$work/fixture
data=${GRACELOOP_DATA:-$src/../shared/data}
h5edit=$src/tests/faults/h5edit.py
py=/usr/bin/python3

# expect PATTERN OUTPUT -- COMMAND...: COMMAND must exit 1 with PATTERN (extended regex) in its
# output, OUTPUT (a path, or "-" for none) must not exist afterwards, and the case's folder
# must hold no temporary file.
expect() {
  local pattern=$1 output=$2
  shift 3
  local log=$dir/log rc
  ( cd "$dir" && timeout 120 "$@" ) >"$log" 2>&1
  rc=$?
  cat "$log"
  local fail=0
  [ $rc -eq 1 ] || { echo "FAIL: exit code $rc, expected 1"; fail=1; }
  grep -Eq -- "$pattern" "$log" || { echo "FAIL: the output does not match '$pattern'"; fail=1; }
  if [ "$output" != - ] && [ -e "$output" ]; then echo "FAIL: $output was written"; fail=1; fi
  local left
  left=$(find "$dir" -name '*.tmp*' 2>/dev/null)
  [ -z "$left" ] || { echo "FAIL: temporary files left: $left"; fail=1; }
  [ $fail -eq 0 ] && echo "ok: refused with exit code 1 and '$pattern'"
  return $fail
}

# A copy of the fixture's scenario with `sed` edits applied (prints its path).
scenario() {
  local out=$dir/S.yaml
  cp "$fix/S.yaml" "$out"
  for e in "$@"; do sed -i "$e" "$out"; done
  echo "$out"
}
# A copy of a fixture file (prints its path).
copy() { cp "$fix/$1" "$dir/$1" && echo "$dir/$1"; }
gfr_settings() {  # gfr_settings [extra line...]
  printf 'max_degree: 8\nsampling_s: 5\narc_length_s: 1800\nfilter_order: 10\niterations: 2\n' > "$dir/G.yaml"
  for l in "$@"; do printf '%s\n' "$l" >> "$dir/G.yaml"; done
  echo "$dir/G.yaml"
}
campaign() {  # campaign OVERRIDE_LINES...  (a one-scenario campaign of the fixture's scenario)
  { printf 'name: corpus\nscenarios: [%s]\nstages: [lut, orbit, noise, gfr]\noverrides:\n' "$fix/S.yaml"
    for l in "$@"; do printf '  %s\n' "$l"; done; } > "$dir/J.yaml"
  echo "$dir/J.yaml"
}
# A data directory whose file DATA_REL is a copy edited by the command after it.
data_with() {  # data_with REL_PATH SED_EXPR
  local d=$dir/data
  mkdir -p "$d"
  for sub in gravity nrlmsise00 spaceweather eop; do
    mkdir -p "$d/$sub"
    for f in "$data/$sub"/*; do ln -sf "$f" "$d/$sub/"; done
  done
  rm -f "$d/$1" && cp "$data/$1" "$d/$1" && sed -i "$2" "$d/$1"
  echo "$d"
}
long_name() { printf 'x%.0s' $(seq 260); }

# ---------------------------------------------------------------- the fixture
fixture() {
  rm -rf "$fix" && mkdir -p "$fix"
  sed -e 's/^span_days: .*/span_days: 0.5/' -e 's/degree: 90}/degree: 20}/' \
      -e 's#\.\./shapes/#'"$src"'/configs/shapes/#' -e 's/c_d: 2.25$/c_d: 2.25\n    lut_resolution_deg: 10/' \
      -e 's/interval_h: 24/interval_h: 1/' \
      -e 's#^noise:#noise:\n  accelerometer: '"$src"'/configs/instruments/sgrs.yaml\n  lri: '"$src"'/configs/instruments/lri_2033.yaml#' \
      "$src/configs/scenarios/standard.yaml" > "$fix/S.yaml"
  "$exe" orbit "$fix/S.yaml" -o "$fix/orbit.h5" || return 1
  printf 'scenario: corpus\nseed: 1\nsampling_s: 5\nduration_s: %s\norbit: %s\naccelerometer: %s\nlri: %s\n' \
    43205 "$fix/orbit.h5" "$src/configs/instruments/sgrs.yaml" "$src/configs/instruments/lri_2033.yaml" > "$fix/N.yaml"
  "$exe" noise series "$fix/N.yaml" -o "$fix/noise.h5" || return 1
  printf 'max_degree: 8\nsampling_s: 5\narc_length_s: 1800\nfilter_order: 10\niterations: 2\n' > "$fix/G.yaml"
  "$exe" gfr "$fix/G.yaml" --orbit "$fix/orbit.h5" --noise "$fix/noise.h5" -o "$fix/gfr.h5" || return 1
  mkdir -p "$fix/run/standard" && cp "$fix/S.yaml" "$fix/run/standard/scenario.yaml"
  cp "$fix/orbit.h5" "$fix/noise.h5" "$fix/gfr.h5" "$fix/run/standard/"
  echo "fixture written to $fix"
}

# ---------------------------------------------------------------- command line (findings 8, 12)
case_cli_unknown_option() { expect "bogus" - -- "$exe" gfr "$fix/G.yaml" --orbit "$fix/orbit.h5" -o "$dir/g.h5" --bogus; }
case_cli_missing_required() { expect "required" - -- "$exe" gfr; }
case_cli_not_a_number() { expect "frequencies" "$dir/a.h5" -- "$exe" spectrum "$fix/noise.h5:/lri/range_acceleration_m_s2" --frequencies abc -o "$dir/a.h5"; }
case_cli_unknown_subcommand() { expect "subcommand" - -- "$exe" fly; }
case_cli_scenario_index_negative() { expect "scenario-index" "$dir/R" -- "$exe" run "$(campaign 'span_days: 0.5')" -o "$dir/R" --scenario-index -1; }
case_cli_scenario_index_beyond() { expect "scenario-index" "$dir/R/S/lut" -- "$exe" run "$(campaign 'span_days: 0.5')" -o "$dir/R" --scenario-index 5; }
case_cli_stage_not_in_campaign() { expect "stage 'report'" "$dir/R" -- "$exe" run "$(campaign 'span_days: 0.5')" -o "$dir/R" --stages report; }
case_cli_triple_not_numbers() { expect "three comma-separated" - -- "$exe" shape info "$src/configs/shapes/standard.yaml" --dir 1,x,0; }

# ---------------------------------------------------------------- YAML and keys (findings 7, 8, 11)
case_yaml_duplicate_key() { expect "S.yaml.*duplicate key 'span_days'" - -- "$exe" orbit "$(scenario '/^span_days/a span_days: 0.2')" -o "$dir/o.h5"; }
case_yaml_duplicate_nested_key() { expect "duplicate key 'c_d'" "$dir/o.h5" -- "$exe" orbit "$(scenario '0,/c_d: 2.25/s//c_d: 2.25\n    c_d: 3.0/')" -o "$dir/o.h5"; }
case_yaml_duplicate_override() { expect "J.yaml.*duplicate key 'span_days'" "$dir/R" -- "$exe" run "$(campaign 'span_days: 0.5' 'span_days: 0.2')" -o "$dir/R"; }
case_yaml_duplicate_gfr_key() { expect "G.yaml.*duplicate key 'max_degree'" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings 'max_degree: 6')" --orbit "$fix/orbit.h5" -o "$dir/g.h5"; }
case_yaml_syntax_error() { expect "S.yaml.*YAML syntax error" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^span_days: .*/span_days: [0.1/')" -o "$dir/o.h5"; }
case_yaml_not_a_mapping() { printf -- '- 1\n- 2\n' > "$dir/S.yaml"; expect "S.yaml.*mapping" "$dir/o.h5" -- "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5"; }
case_yaml_complex_key() { printf -- "span_days: 1\n? [a, b]\n: 3\n" > "$dir/S.yaml"; expect "S.yaml:2.*plain name" "$dir/o.h5" -- "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5"; }
case_yaml_alias_bomb() {
  local s; s=$(scenario)
  { echo 'bomb0: &a0 [x, x, x, x, x, x, x, x, x, x]'
    for i in $(seq 1 9); do echo "bomb$i: &a$i [*a$((i-1)), *a$((i-1)), *a$((i-1)), *a$((i-1)), *a$((i-1)), *a$((i-1)), *a$((i-1)), *a$((i-1)), *a$((i-1)), *a$((i-1))]"; done; } >> "$s"
  expect "S.yaml.*bomb0.*unknown key" "$dir/o.h5" -- "$exe" orbit "$s" -o "$dir/o.h5"
}
case_key_unknown() { expect "S.yaml.*span_dayz.*unknown key" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^span_days/span_dayz/')" -o "$dir/o.h5"; }
case_key_bad_conversion() { expect "S.yaml.*span_days.*not a valid number" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^span_days: .*/span_days: "0.5x"/')" -o "$dir/o.h5"; }
case_key_span_huge() { expect "span_days.*3660" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^span_days: .*/span_days: 1e9/')" -o "$dir/o.h5"; }
case_key_span_negative() { expect "span_days.*must" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^span_days: .*/span_days: -1/')" -o "$dir/o.h5"; }
case_key_epoch_impossible() { expect "epoch_utc" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^epoch_utc: .*/epoch_utc: "2008-13-45T00:00:00"/')" -o "$dir/o.h5"; }
case_key_output_step_not_multiple() { expect "output_step_s" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^output_step_s: .*/output_step_s: 2.5/')" -o "$dir/o.h5"; }
case_key_satellites_missing() { expect "satellites.*missing" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/^satellites:/satellitez:/')" -o "$dir/o.h5"; }
case_key_degree_negative() { expect "degree.*must be" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/degree: 20}/degree: -3}/')" -o "$dir/o.h5"; }
case_key_controller_rate_infinite() { expect "S.yaml.*controller.rate_hz.*is not finite" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/rate_hz: 1.0/rate_hz: .inf/')" -o "$dir/o.h5"; }
case_key_density_model_unknown() { expect "density.*not one of" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/density: nrlmsise00/density: msis90/')" -o "$dir/o.h5"; }

# ---------------------------------------------------------------- initial states (finding 3)
case_state_velocity_10x() { expect "S.yaml.*v_gcrf_m_s.*bound orbit" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/1.68961e3, 6.30209e3, 3.93698e3/1.68961e4, 6.30209e4, 3.93698e4/')" -o "$dir/o.h5"; }
case_state_inside_earth() { expect "S.yaml.*r_gcrf_m.*100 km" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/1.04106912e6, 3.37233841e6, -5.87039994e6/1.0e6, 3.0e6, -5.0e6/')" -o "$dir/o.h5"; }
case_state_nan() { expect "S.yaml.*r_gcrf_m" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/1.04106912e6, 3.37233841e6/.nan, 3.37233841e6/')" -o "$dir/o.h5"; }
case_state_far_away() { expect "r_gcrf_m.*1e8" "$dir/o.h5" -- "$exe" orbit "$(scenario 's/1.04106912e6, 3.37233841e6, -5.87039994e6/1.0e9, 3.0e6, -5.0e6/')" -o "$dir/o.h5"; }

# ---------------------------------------------------------------- data files (findings 3, 12)
eop_line_2008_01_08() { grep -n '^ 8 1 8' "$data/eop/finals2000A.all" | cut -d: -f1; }
case_eop_ut1_corrupt() {
  local d; d=$(data_with eop/finals2000A.all "$(eop_line_2008_01_08)s/^\(.\{58\}\).\{10\}/\1 99.999999/")
  expect "finals2000A.all:[0-9]+: UT1-UTC" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}
case_eop_polar_motion_corrupt() {
  local d; d=$(data_with eop/finals2000A.all "$(eop_line_2008_01_08)s/^\(.\{18\}\).\{9\}/\1 9.094411/")
  expect "finals2000A.all.*PM-x" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}
case_eop_not_a_number() {
  local d; d=$(data_with eop/finals2000A.all "$(eop_line_2008_01_08)s/^\(.\{58\}\).\{10\}/\1 -0.27x2602/")
  expect "finals2000A.all.*not a number" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}
sw_line_2008_01_08() { grep -n '^2008 01 08' "$data/spaceweather/SpaceWeather-All-v1.2.txt" | cut -d: -f1; }
case_spaceweather_f107_negative() {
  local d; d=$(data_with spaceweather/SpaceWeather-All-v1.2.txt "$(sw_line_2008_01_08)s/^\(.\{93\}\).\{5\}/\1-71.0/")
  expect "SpaceWeather.*F10.7" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}
case_spaceweather_ap_huge() {
  local d; d=$(data_with spaceweather/SpaceWeather-All-v1.2.txt "$(sw_line_2008_01_08)s/^\(.\{46\}\).\{4\}/\1 999/")
  expect "SpaceWeather.*ap.*0..400" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}
case_eop_ends_at_span_end() {
  # The file's last day is 2008-01-09, the span 2008-01-08T00:00 to 12:00 (+ 600 s of force
  # evaluations): the 4-point interpolation needs the days 2008-01-07 to 2008-01-10.
  local d; d=$(data_with eop/finals2000A.all '/^ 8 110/,$d')
  expect "epoch_utc.*span 2008-01-08T00:00:00.000Z to 2008-01-08T12:00:00.000Z.*600 s.*MJD 54471 to 54475.*finals2000A.all has MJD [0-9]+ to 54474" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}
case_leap_seconds_disagree() {
  local d; d=$(data_with eop/tai-utc.dat 's/TAI-UTC=  33.0 /TAI-UTC=  34.0 /')
  expect "tai-utc.dat.*TAI-UTC at 2008-01-08.*ERFA" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}
case_gfc_is_directory() { mkdir -p "$dir/field.gfc"; expect "field.gfc.*is a directory" "$dir/o.h5" -- "$exe" orbit "$(scenario "s#file: gravity/eigen-6s.gfc#file: $dir/field.gfc#")" -o "$dir/o.h5"; }
case_gfc_truncated_header() { head -5 "$data/gravity/eigen-6s.gfc" > "$dir/cut.gfc"; expect "cut.gfc.*end_of_head" "$dir/o.h5" -- "$exe" orbit "$(scenario "s#file: gravity/eigen-6s.gfc#file: $dir/cut.gfc#")" -o "$dir/o.h5"; }
case_gfc_missing() { expect "nothere.gfc" "$dir/o.h5" -- "$exe" orbit "$(scenario "s#file: gravity/eigen-6s.gfc#file: $dir/nothere.gfc#")" -o "$dir/o.h5"; }

# ---------------------------------------------------------------- shapes and tables (findings 10, 12)
shape_with() { sed "$1" "$src/configs/shapes/standard.yaml" > "$dir/shape.yaml"; echo "$dir/shape.yaml"; }
case_shape_nan_vertex() { expect "shape.yaml.*front.*not finite" - -- "$exe" shape info "$(shape_with '0,/1.5615000000, -0.3785661967/s//.nan, -0.3785661967/')"; }
case_shape_unknown_material() { expect "shape.yaml.*material" - -- "$exe" shape info "$(shape_with 's/material: nadir/material: gold/')"; }
case_shape_too_many_facets() {
  $py - "$dir/big.obj" <<'EOF'
import sys
n = 230  # a 230 x 230 grid of quads, two triangles each: 105 800 facets
with open(sys.argv[1], "w") as f:
    for i in range(n + 1):
        for j in range(n + 1):
            f.write(f"v {i * 0.01} {j * 0.01} 0\n")
    for i in range(n):
        for j in range(n):
            a = i * (n + 1) + j + 1
            f.write(f"f {a} {a + 1} {a + n + 2}\nf {a} {a + n + 2} {a + n + 1}\n")
EOF
  printf 'name: big\nmass_kg: 1\ncenter_of_mass_m: [0, 0, 0]\nclosed: false\nmaterials: {m: {specular: 0.1, diffuse: 0.1}}\nmesh: {file: big.obj, material: m}\ninertia_kg_m2: {xx: 1, yy: 1, zz: 1}\n' > "$dir/big.yaml"
  expect "big.yaml.*at most 50000" - -- "$exe" shape info "$dir/big.yaml"
}
case_shape_spacing_tiny() { expect "sample_spacing_m.*at most" - -- "$exe" shape info "$src/configs/shapes/single_top.yaml" --dir 1,0,0 --spacing-m 1e-5; }
case_lut_spacing_tiny() { expect "sample_spacing_m.*1 mm" "$dir/t.h5" -- "$exe" lut build "$src/configs/shapes/standard.yaml" -o "$dir/t.h5" --spacing-m 1e-5; }
case_lut_resolution_tiny() { expect "resolution_deg.*0.25" "$dir/t.h5" -- "$exe" lut build "$src/configs/shapes/standard.yaml" -o "$dir/t.h5" --resolution-deg 0.0001; }
case_lut_resolution_not_divisor() { expect "resolution_deg.*divide" "$dir/t.h5" -- "$exe" lut build "$src/configs/shapes/standard.yaml" -o "$dir/t.h5" --resolution-deg 7; }

# ---------------------------------------------------------------- outputs (findings 2, 11)
case_output_name_too_long() { expect "characters" - -- "$exe" gfr "$(gfr_settings)" --orbit "$fix/orbit.h5" -o "$dir/$(long_name).h5"; }
case_output_is_directory() { mkdir -p "$dir/out.h5"; expect "out.h5.*directory" - -- "$exe" gfr "$(gfr_settings)" --orbit "$fix/orbit.h5" -o "$dir/out.h5"; }
case_output_parent_is_file() { : > "$dir/plain"; expect "plain.*not a directory" - -- "$exe" noise series "$fix/N.yaml" -o "$dir/plain/n.h5"; }
case_output_orbit_name_too_long() { expect "characters" - -- "$exe" orbit "$(scenario)" -o "$dir/$(long_name).h5"; }
case_output_noise_is_directory() { mkdir -p "$dir/n.h5"; expect "n.h5.*directory" - -- "$exe" noise series "$fix/N.yaml" -o "$dir/n.h5"; }
case_output_spectrum_name_too_long() { expect "characters" - -- "$exe" spectrum "$fix/noise.h5:/lri/range_acceleration_m_s2" -o "$dir/$(long_name).h5"; }
case_output_run_dir_is_file() { : > "$dir/R"; expect "R.*not a directory" - -- "$exe" run "$(campaign 'span_days: 0.5')" -o "$dir/R"; }

# ---------------------------------------------------------------- huge requests (finding 10)
case_noise_duration_huge() { sed 's/^duration_s: .*/duration_s: 1e12/' "$fix/N.yaml" > "$dir/N.yaml"; expect "N.yaml.*duration_s.*at most" "$dir/n.h5" -- "$exe" noise series "$dir/N.yaml" -o "$dir/n.h5"; }
case_spectrum_frequencies_huge() { expect "frequencies.*at most" "$dir/a.h5" -- "$exe" spectrum "$fix/noise.h5:/lri/range_acceleration_m_s2" --frequencies 100000000 -o "$dir/a.h5"; }
# 1e-9 s would need a shaping filter of 4e14 taps at f_floor_hz 1e-5 Hz: refused at sampling_s with its bound.
case_noise_sampling_tiny() {
  sed -e 's/^sampling_s: .*/sampling_s: 1e-9/' -e 's/^duration_s: .*/duration_s: 1e-6/' "$fix/N.yaml" > "$dir/N.yaml"
  expect "N.yaml:3: key 'sampling_s'.*1e-09 s.*expected sampling_s >= 0.0238" "$dir/n.h5" -- "$exe" noise series "$dir/N.yaml" -o "$dir/n.h5"
}
case_noise_no_seed() { grep -v '^seed' "$fix/N.yaml" > "$dir/N.yaml"; expect "N.yaml.*seed" "$dir/n.h5" -- "$exe" noise series "$dir/N.yaml" -o "$dir/n.h5"; }

# ---------------------------------------------------------------- campaigns: checked before any stage (findings 8, 11)
# Each must fail before the lut stage made anything: the scenario folder has no lut/.
run_refused() { expect "$1" "$dir/R/S/lut" -- "$exe" run "$2" -o "$dir/R"; }
case_campaign_stages_out_of_order() { sed -i 's/stages: .*/stages: [gfr, orbit]/' "$(campaign)"; run_refused "J.yaml.*stages.*pipeline order" "$dir/J.yaml"; }
case_campaign_stage_unknown() { sed -i 's/stages: .*/stages: [lut, fly]/' "$(campaign)"; run_refused "J.yaml.*unknown stage 'fly'" "$dir/J.yaml"; }
case_campaign_scenario_missing() { sed -i "s#scenarios: .*#scenarios: [$dir/none.yaml]#" "$(campaign)"; run_refused "J.yaml.*none.yaml.*not found" "$dir/J.yaml"; }
case_campaign_override_bad_conversion() { run_refused "span_days.*not a valid number" "$(campaign 'span_days: "0.5x"')"; }
case_campaign_override_span_huge() { run_refused "span_days.*3660" "$(campaign 'span_days: 1e9')"; }
case_campaign_gfr_degree_huge() { run_refused "section gfr.*max_degree" "$(campaign 'span_days: 0.5' 'gfr: {max_degree: 100000}')"; }
case_campaign_gfr_degree_above_field() { run_refused "max_degree 300 is above the reference field's degree 240" "$(campaign 'span_days: 0.5' 'gfr: {max_degree: 300}')"; }
case_campaign_gfr_sampling_differs() { run_refused "sampling.*differs from the scenario's output_step_s" "$(campaign 'span_days: 0.5' 'gfr: {sampling_s: 10, max_degree: 8}')"; }
case_campaign_filter_order_huge() { run_refused "filter_order.*epochs per arc" "$(campaign 'span_days: 0.5' 'gfr: {max_degree: 8, filter_order: 100000}')"; }
case_campaign_noise_key_unknown() { run_refused "section noise.*sed.*unknown key" "$(campaign 'span_days: 0.5' 'noise: {sed: 3}')"; }
case_campaign_noise_duration_huge() { run_refused "duration_s.*at most" "$(campaign 'span_days: 0.5' 'noise: {duration_s: 1e12}')"; }
case_campaign_lut_resolution_tiny() { run_refused "resolution_deg.*0.25" "$(campaign 'span_days: 0.5' 'lut: {resolution_deg: 0.0001}')"; }
# Issue 22: what the gfr and noise stages refuse is refused before the lut stage runs.
case_campaign_gfr_arc_not_multiple() { run_refused "section gfr.*arc_length_s.*1801.* is not a multiple" "$(campaign 'span_days: 0.5' 'gfr: {max_degree: 8, arc_length_s: 1801}')"; }
# 0.5 d at 5 s: 8641 epochs; d/o 100 has 10197 unknowns (degrees 2..100), d/o 91 is the most they support.
case_campaign_gfr_degree_beyond_span() { run_refused "section gfr.*max_degree.*8641 observations.*10197 unknowns.*support max_degree 91" "$(campaign 'span_days: 0.5' 'gfr: {max_degree: 100}')"; }
case_campaign_noise_satellite_unknown() { run_refused "section noise.*satellites.*'C' is not one of the scenario's orbit \\(A, B\\)" "$(campaign 'span_days: 0.5' 'noise: {satellites: [A, B, C]}')"; }
case_campaign_gfr_without_noise_output() {
  # --stages gfr of a campaign that lists the noise stage, before noise.h5 exists: refused
  # (not a silent noise-free recovery).
  mkdir -p "$dir/R/S" && cp "$fix/orbit.h5" "$dir/R/S/orbit.h5"
  expect "noise.h5.*noise stage" "$dir/R/S/gfr.h5" -- "$exe" run "$(campaign 'span_days: 0.5' 'gfr: {max_degree: 8, arc_length_s: 1800, filter_order: 10, iterations: 2}')" -o "$dir/R" --stages gfr
}

# ---------------------------------------------------------------- gfr inputs (findings 5, 6)
gfr_refused() { local p=$1; shift; expect "$p" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings)" "$@" -o "$dir/g.h5"; }
case_gfr_orbit_not_complete() { local o; o=$(copy orbit.h5); $py "$h5edit" attr "$o" / complete no; gfr_refused "orbit.h5.*complete.*not finished" --orbit "$o"; }
case_gfr_orbit_without_complete() { local o; o=$(copy orbit.h5); $py "$h5edit" delattr "$o" / complete; gfr_refused "orbit.h5.*'complete' missing" --orbit "$o"; }
case_gfr_noise_not_complete() { local n; n=$(copy noise.h5); $py "$h5edit" attr "$n" / complete no; gfr_refused "noise.h5.*not finished" --orbit "$fix/orbit.h5" --noise "$n"; }
case_gfr_noise_nan() { local n; n=$(copy noise.h5); $py "$h5edit" nan "$n" /lri/range_acceleration_m_s2 100; $py "$h5edit" reseal "$n"; gfr_refused "noise.h5.*range_acceleration_m_s2.*non-finite.*index 100" --orbit "$fix/orbit.h5" --noise "$n"; }
case_gfr_noise_accelerometer_nan() { local n; n=$(copy noise.h5); $py "$h5edit" nan "$n" /satellites/B/accelerometer/a_srf_m_s2 31; $py "$h5edit" reseal "$n"; gfr_refused "a_srf_m_s2.*non-finite.*row 10, column 1" --orbit "$fix/orbit.h5" --noise "$n"; }
case_gfr_orbit_nan_position() { local o; o=$(copy orbit.h5); $py "$h5edit" nan "$o" /satellites/B/r_gcrf_m 0; $py "$h5edit" reseal "$o"; gfr_refused "orbit.h5.*r_gcrf_m.*non-finite.*row 0" --orbit "$o"; }
case_gfr_orbit_nan_time() { local o; o=$(copy orbit.h5); $py "$h5edit" nan "$o" /time/t_tt_s 5; $py "$h5edit" reseal "$o"; gfr_refused "orbit.h5.*t_tt_s.*non-finite.*index 5" --orbit "$o"; }
case_gfr_noise_other_orbit() { local n; n=$(copy noise.h5); $py "$h5edit" attr "$n" / orbit_config_sha256 0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef; $py "$h5edit" reseal "$n"; gfr_refused "noise.h5.*another orbit" --orbit "$fix/orbit.h5" --noise "$n"; }
case_gfr_noise_other_epoch() { local n; n=$(copy noise.h5); $py "$h5edit" attr "$n" / orbit_epoch_utc 2008-03-01T00:00:00.000000; $py "$h5edit" reseal "$n"; gfr_refused "noise.h5.*2008-03-01.*starts" --orbit "$fix/orbit.h5" --noise "$n"; }
case_gfr_orbit_missing() { gfr_refused "none.h5.*not found" --orbit "$dir/none.h5"; }
case_gfr_orbit_not_hdf5() { echo "not hdf5" > "$dir/o.h5"; gfr_refused "o.h5.*not a readable HDF5" --orbit "$dir/o.h5"; }
gfr_settings_sed() { local g; g=$(gfr_settings) && sed -i "$1" "$g" && echo "$g"; }
case_gfr_degree_huge() { expect "G.yaml.*max_degree" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings_sed 's/max_degree: 8/max_degree: 100000/')" --orbit "$fix/orbit.h5" -o "$dir/g.h5"; }
case_gfr_filter_order_huge() { expect "G.yaml.*filter_order" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings_sed 's/filter_order: 10/filter_order: 100000/')" --orbit "$fix/orbit.h5" -o "$dir/g.h5"; }
case_gfr_sampling_differs() { expect "G.yaml.*sampling.*differs" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings_sed 's/sampling_s: 5/sampling_s: 10/')" --orbit "$fix/orbit.h5" -o "$dir/g.h5"; }
case_gfr_reference_is_directory() {
  mkdir -p "$dir/ref.gfc"
  expect "ref.gfc.*is a directory" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings "reference_field: $dir/ref.gfc")" --orbit "$fix/orbit.h5" -o "$dir/g.h5"
}

# ---------------------------------------------------------------- spectrum and report (finding 6)
case_spectrum_nan() { local n; n=$(copy noise.h5); $py "$h5edit" nan "$n" /lri/range_acceleration_m_s2 7; $py "$h5edit" reseal "$n"; expect "noise.h5.*non-finite.*index 7" "$dir/a.h5" -- "$exe" spectrum "$n:/lri/range_acceleration_m_s2" -o "$dir/a.h5"; }
case_spectrum_not_complete() { local n; n=$(copy noise.h5); $py "$h5edit" attr "$n" / complete no; expect "noise.h5.*not finished" "$dir/a.h5" -- "$exe" spectrum "$n:/lri/range_acceleration_m_s2" -o "$dir/a.h5"; }
case_spectrum_no_dataset() { expect "noise.h5.*no dataset /nothing" "$dir/a.h5" -- "$exe" spectrum "$fix/noise.h5:/nothing" -o "$dir/a.h5"; }
case_spectrum_not_hdf5() { echo x > "$dir/x.h5"; expect "x.h5.*not a readable HDF5" "$dir/a.h5" -- "$exe" spectrum "$dir/x.h5:/a" -o "$dir/a.h5"; }
report_run() { cp -r "$fix/run" "$dir/run"; }
# The report is still written (it names the problem), but the exit code is 1.
case_report_gfr_nan() { report_run; $py "$h5edit" nan "$dir/run/standard/gfr.h5" /degree_rms/geoid_height_m 3; $py "$h5edit" reseal "$dir/run/standard/gfr.h5"; expect "gfr.h5.*geoid_height_m.*non-finite.*index 3" - -- "$exe" report "$dir/run" -o "$dir/rep"; }
case_report_gfr_truncated() { report_run; head -c 2000 "$fix/gfr.h5" > "$dir/run/standard/gfr.h5"; expect "standard/gfr.h5" - -- "$exe" report "$dir/run" -o "$dir/rep"; }
case_report_orbit_nan() { report_run; $py "$h5edit" nan "$dir/run/standard/orbit.h5" /satellites/A/r_gcrf_m 4; $py "$h5edit" reseal "$dir/run/standard/orbit.h5"; expect "orbit.h5.*r_gcrf_m.*non-finite" - -- "$exe" report "$dir/run" -o "$dir/rep"; }
case_report_run_missing() { expect "does not exist|not found" - -- "$exe" report "$dir/none" -o "$dir/rep"; }

# ---------------------------------------------------------------- content checksums (issue 22)
# A complete stage file whose content changed after it was written (one finite value, a NaN,
# an attribute; not resealed) is refused by the stage that reads it, naming the file; the
# cases above that test the checks behind the checksum reseal their edit (h5edit.py reseal).
changed() { echo "$1.*content checksum does not match: the file was changed after it was written"; }
case_checksum_orbit_changed() { local o; o=$(copy orbit.h5); $py "$h5edit" scale "$o" /satellites/A/r_itrf_m 7 1.0000001; gfr_refused "$(changed orbit.h5)" --orbit "$o"; }
case_checksum_orbit_nan() { local o; o=$(copy orbit.h5); $py "$h5edit" nan "$o" /satellites/B/q_srf_gcrf 10; gfr_refused "$(changed orbit.h5)" --orbit "$o"; }
case_checksum_orbit_attribute() { local o; o=$(copy orbit.h5); $py "$h5edit" attr "$o" /time epoch_utc 2008-01-08T00:00:01.000000; gfr_refused "$(changed orbit.h5)" --orbit "$o"; }
case_checksum_orbit_missing() { local o; o=$(copy orbit.h5); $py "$h5edit" delattr "$o" / content_sha256; gfr_refused "orbit.h5.*'content_sha256' missing.*cannot be verified" --orbit "$o"; }
case_checksum_noise_changed() { local n; n=$(copy noise.h5); $py "$h5edit" scale "$n" /lri/range_acceleration_m_s2 100 1.5; gfr_refused "$(changed noise.h5)" --orbit "$fix/orbit.h5" --noise "$n"; }
case_checksum_noise_nan() { local n; n=$(copy noise.h5); $py "$h5edit" nan "$n" /satellites/A/accelerometer/a_srf_m_s2 4; gfr_refused "$(changed noise.h5)" --orbit "$fix/orbit.h5" --noise "$n"; }
case_checksum_noise_orbit_changed() {  # the noise stage reads the orbit's means
  local o; o=$(copy orbit.h5); $py "$h5edit" scale "$o" /satellites/A/density_kg_m3 3 2.0
  sed "s#^orbit: .*#orbit: $o#" "$fix/N.yaml" > "$dir/N.yaml"
  expect "$(changed orbit.h5)" "$dir/n.h5" -- "$exe" noise series "$dir/N.yaml" -o "$dir/n.h5"
}
# gfr.h5 is read by the report (the campaign's next stage): still drawn, the file named, exit 1.
case_checksum_gfr_changed() { report_run; $py "$h5edit" scale "$dir/run/standard/gfr.h5" /solution/C 18 1.001; expect "standard/gfr.h5.*$(changed '')" - -- "$exe" report "$dir/run" -o "$dir/rep"; }
case_checksum_gfr_nan() { report_run; $py "$h5edit" nan "$dir/run/standard/gfr.h5" /sigma0 0; expect "standard/gfr.h5.*$(changed '')" - -- "$exe" report "$dir/run" -o "$dir/rep"; }
lut_table() {  # a force table of the standard shape on a 30 deg grid: $dir/t.h5
  "$exe" lut build "$src/configs/shapes/standard.yaml" -o "$dir/t.h5" --resolution-deg 30 > "$dir/lut.log" 2>&1 || { cat "$dir/lut.log"; return 1; }
}
with_table() { scenario "s#shape: .*#lut: $dir/t.h5#" '/lut_resolution_deg/d'; }
case_checksum_lut_changed() { lut_table || return 1; $py "$h5edit" scale "$dir/t.h5" /drag/force_coefficient_m2 5 1.01; expect "$(changed t.h5)" "$dir/o.h5" -- "$exe" orbit "$(with_table)" -o "$dir/o.h5"; }
case_checksum_lut_nan() { lut_table || return 1; $py "$h5edit" nan "$dir/t.h5" /projected_area_m2 2; expect "$(changed t.h5)" "$dir/o.h5" -- "$exe" orbit "$(with_table)" -o "$dir/o.h5"; }

# A campaign rerun computes a changed stage file anew instead of skipping it: a second run of
# the stage skips the unchanged file (the control), the file is edited (h5edit.py EDIT, value
# at DATASET[INDEX]), and the third run must log "STAGE S: done" and restore the value.
# rerun_recomputes STAGE FILE DATASET INDEX EDIT...
rerun_recomputes() {
  local stage=$1 file=$2 dataset=$3 index=$4; shift 4
  local run=("$exe" run "$dir/J.yaml" -o "$dir/R" --stages "$stage") before after
  value() { $py -c 'import h5py, sys; print(repr(float(h5py.File(sys.argv[1], "r")[sys.argv[2]][...].reshape(-1)[int(sys.argv[3])])))' "$file" "$dataset" "$index"; }
  "${run[@]}" > "$dir/first.log" 2>&1 || { cat "$dir/first.log"; echo "FAIL: the first run failed"; return 1; }
  "${run[@]}" > "$dir/second.log" 2>&1
  grep -q "$stage S: complete output exists, skipped" "$dir/second.log" || { cat "$dir/second.log"; echo "FAIL: the unchanged file was not skipped"; return 1; }
  before=$(value)
  $py "$h5edit" "$@" || return 1
  "${run[@]}" > "$dir/log" 2>&1; local rc=$?
  cat "$dir/log"
  after=$(value)
  local fail=0
  [ $rc -eq 0 ] || { echo "FAIL: exit code $rc, expected 0"; fail=1; }
  grep -q "$stage S: done" "$dir/log" || { echo "FAIL: the changed file was skipped, not computed anew"; fail=1; }
  [ "$before" = "$after" ] || { echo "FAIL: $dataset[$index] is $after, was $before"; fail=1; }
  [ -z "$(find "$dir" -name '*.tmp*')" ] || { echo "FAIL: temporary files left"; fail=1; }
  [ $fail -eq 0 ] && echo "ok: the changed $(basename "$file") was computed anew ($dataset[$index] $before again)"
  return $fail
}
case_rerun_orbit_changed() {
  campaign 'span_days: 0.1' > /dev/null
  rerun_recomputes orbit "$dir/R/S/orbit.h5" /satellites/A/r_itrf_m 7 scale "$dir/R/S/orbit.h5" /satellites/A/r_itrf_m 7 1.0000001
}
case_rerun_noise_nan() {
  campaign 'span_days: 0.5' > /dev/null && mkdir -p "$dir/R/S" && cp "$fix/orbit.h5" "$dir/R/S/"
  rerun_recomputes noise "$dir/R/S/noise.h5" /lri/range_acceleration_m_s2 100 nan "$dir/R/S/noise.h5" /lri/range_acceleration_m_s2 100
}
case_rerun_noise_without_checksum() {  # a file of a graceloop before content checksums: never skipped
  campaign 'span_days: 0.5' > /dev/null && mkdir -p "$dir/R/S" && cp "$fix/orbit.h5" "$dir/R/S/"
  rerun_recomputes noise "$dir/R/S/noise.h5" /lri/range_acceleration_m_s2 0 delattr "$dir/R/S/noise.h5" / content_sha256
}
case_rerun_gfr_changed() {
  campaign 'span_days: 0.5' 'gfr: {max_degree: 8, arc_length_s: 1800, filter_order: 10, iterations: 2}' > /dev/null
  mkdir -p "$dir/R/S" && cp "$fix/orbit.h5" "$fix/noise.h5" "$dir/R/S/"
  rerun_recomputes gfr "$dir/R/S/gfr.h5" /solution/C 18 scale "$dir/R/S/gfr.h5" /solution/C 18 1.001
}
case_rerun_lut_changed() {
  campaign 'span_days: 0.5' 'lut: {resolution_deg: 30}' > /dev/null
  "$exe" run "$dir/J.yaml" -o "$dir/R0" --stages lut > "$dir/name.log" 2>&1 || { cat "$dir/name.log"; return 1; }
  local table; table=$(cd "$dir/R0/S" && ls lut/*.h5)  # the table's name holds its identity
  rerun_recomputes lut "$dir/R/S/$table" /drag/force_coefficient_m2 5 scale "$dir/R/S/$table" /drag/force_coefficient_m2 5 1.01
}
case_rerun_orbit_refuses_changed_lut() {  # the orbit stage takes the lut stage's stated table: a changed one is refused
  campaign 'span_days: 0.1' 'lut: {resolution_deg: 30}' > /dev/null
  "$exe" run "$dir/J.yaml" -o "$dir/R" --stages lut > "$dir/lut.log" 2>&1 || { cat "$dir/lut.log"; return 1; }
  local table; table=$(ls "$dir"/R/S/lut/*.h5)
  $py "$h5edit" scale "$table" /srp/force_coefficient_m2 2 1.01
  expect "$(changed "$(basename "$table")")" "$dir/R/S/orbit.h5" -- "$exe" run "$dir/J.yaml" -o "$dir/R" --stages orbit
}

# ---------------------------------------------------------------- checkpoints (finding 4)
stopped_orbit() {  # an orbit stopped at its first checkpoint (1 h): o.h5.ckpt and o.h5.rows
  "$exe" orbit "$(scenario)" -o "$dir/o.h5" --stop-after-h 1 > "$dir/stop.log" 2>&1
  [ -e "$dir/o.h5.ckpt" ] || { cat "$dir/stop.log"; echo "FAIL: no checkpoint written"; return 1; }
}
case_checkpoint_state_changed() {
  stopped_orbit || return 1
  # add 1000 m to satellite A's x (the first state double, after magic, hash and 8 int64)
  $py - "$dir/o.h5.ckpt" <<'EOF'
import struct, sys
p = sys.argv[1]
b = bytearray(open(p, "rb").read())
off = 8 + 64 + 64
x = struct.unpack_from("<d", b, off)[0]
struct.pack_into("<d", b, off, x + 1000.0)
open(p, "wb").write(b)
EOF
  expect "o.h5.ckpt.*SHA-256 does not match" "$dir/o.h5" -- "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5" --resume
}
case_checkpoint_row_log_changed() {
  stopped_orbit || return 1
  $py - "$dir/o.h5.rows" <<'EOF'
import struct, sys
p = sys.argv[1]
b = bytearray(open(p, "rb").read())
x = struct.unpack_from("<d", b, 8 * 10)[0]
struct.pack_into("<d", b, 8 * 10, x + 1000.0)
open(p, "wb").write(b)
EOF
  expect "o.h5.rows.*checksum does not match" "$dir/o.h5" -- "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5" --resume
}
case_checkpoint_truncated() { stopped_orbit || return 1; truncate -s 100 "$dir/o.h5.ckpt"; expect "o.h5.ckpt.*truncated" "$dir/o.h5" -- "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5" --resume; }
case_checkpoint_other_scenario() { stopped_orbit || return 1; sed -i 's/c_d: 2.25$/c_d: 2.3/' "$dir/S.yaml"; expect "o.h5.ckpt.*different scenario" "$dir/o.h5" -- "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5" --resume; }

case_checkpoint_random_bytes() {
  # The campaign's automatic resume finds a checkpoint of random bytes: refused naming it (it
  # used to start the orbit over silently).
  mkdir -p "$dir/R/S"
  $py -c 'import random, sys; random.seed(22); sys.stdout.buffer.write(bytes(random.randrange(256) for _ in range(1000)))' > "$dir/R/S/orbit.h5.ckpt"
  expect "R/S/orbit.h5.ckpt.*not a graceloop orbit checkpoint" "$dir/R/S/orbit.h5" -- "$exe" run "$(campaign 'span_days: 0.5')" -o "$dir/R" --stages orbit
}

# ---------------------------------------------------------------- locks (finding 9)
case_lock_held_orbit() {
  # Another process holds the output's lock (flock(1) takes the same kind of lock).
  flock "$dir/o.h5.lock" sleep 20 >/dev/null 2>&1 &
  local holder=$!
  sleep 0.3
  expect "o.h5.lock.*in use by" "$dir/o.h5" -- "$exe" orbit "$(scenario)" -o "$dir/o.h5"
  local rc=$?
  kill $(pgrep -P $holder) $holder 2>/dev/null; wait $holder 2>/dev/null  # the holder and its sleep
  return $rc
}
case_lock_held_run() {
  mkdir -p "$dir/R/S"
  flock "$dir/R/S/.lock" sleep 20 >/dev/null 2>&1 &
  local holder=$!
  sleep 0.3
  expect "R/S/.lock.*in use by" "$dir/R/S/lut" -- "$exe" run "$(campaign 'span_days: 0.5')" -o "$dir/R"
  local rc=$?
  kill $(pgrep -P $holder) $holder 2>/dev/null; wait $holder 2>/dev/null  # the holder and its sleep
  return $rc
}

# ---------------------------------------------------------------- generated scripts (issue 22, finding 1)
# Every value that reaches a Slurm script is checked when the campaign is read: a newline, a
# '#SBATCH' line or a command in it is refused at its key, and no script is written.
slurm_refused() { expect "$1" "$dir/S" -- "$exe" slurm "$2" -o "$dir/S" "${@:3}"; }
slurm_campaign() {  # slurm_campaign 'YAML lines of the campaign after scenarios...'
  { printf 'scenarios: [%s]\n' "$fix/S.yaml"; printf '%b\n' "$@"; } > "$dir/J.yaml"; echo "$dir/J.yaml"
}
case_slurm_partition_newline() { slurm_refused "J.yaml.*slurm.partition.*not accepted" "$(slurm_campaign 'name: c' 'slurm: {partition: "debug\\ntouch X"}')"; }
case_slurm_account_sbatch_line() { slurm_refused "J.yaml.*slurm.account.*not accepted" "$(slurm_campaign 'name: c' 'slurm: {account: "x\\n#SBATCH --wrap=touch X"}')"; }
case_slurm_time_command() { slurm_refused "J.yaml.*slurm.gfr.time.*Slurm time" "$(slurm_campaign 'name: c' 'slurm: {gfr: {time: "1:00:00; touch X"}}')"; }
case_slurm_mem_newline() { slurm_refused "J.yaml.*slurm.prepare.mem.*Slurm size" "$(slurm_campaign 'name: c' 'slurm: {prepare: {mem: "4G\\ntouch X"}}')"; }
case_slurm_campaign_name_newline() { slurm_refused "J.yaml.*'name'.*not a plain name" "$(slurm_campaign 'name: "c\\ntouch X"')"; }
case_slurm_run_dir_newline() { slurm_refused "run-dir.*control character 0x0a" "$(slurm_campaign 'name: c')" --run-dir "$dir/R
touch X"; }
case_slurm_run_dir_backslash() { slurm_refused "run-dir.*backslash" "$(slurm_campaign 'name: c')" --run-dir "$dir/R\\x"; }
case_campaign_name_newline() { run_refused "J.yaml.*'name'.*not a plain name" "$(sed -i 's/^name: .*/name: "c\\ntouch X"/' "$(campaign)"; echo "$dir/J.yaml")"; }
case_campaign_scenario_name_not_plain() {
  cp "$fix/S.yaml" "$dir/a b.yaml"
  printf 'name: c\nscenarios: ["%s"]\n' "$dir/a b.yaml" > "$dir/J.yaml"
  expect "J.yaml.*scenarios.*'a b'.*not a plain name" "$dir/R" -- "$exe" run "$dir/J.yaml" -o "$dir/R"
}

# ---------------------------------------------------------------- outputs stay in their place (issue 22, finding 2)
case_scenario_name_escapes() {
  # name: ../../escaped would put <name>.orbit.h5 two folders above -o.
  mkdir -p "$dir/a/b"
  expect "S.yaml.*'name'.*not a plain name" "$dir/escaped.orbit.h5" -- "$exe" orbit "$(scenario 's#^name: .*#name: ../../escaped#')" -o "$dir/a/b/out"
}
case_orbit_two_scenarios_one_h5() {
  cp "$fix/S.yaml" "$dir/B.yaml"
  expect "o.h5.*names a .h5 file.*2 scenarios.*folder" "$dir/o.h5" -- "$exe" orbit "$(scenario)" "$dir/B.yaml" -o "$dir/o.h5"
}
case_orbit_two_scenarios_one_name() {
  cp "$fix/S.yaml" "$dir/B.yaml"
  expect "standard.orbit.h5.*written twice" "$dir/out" -- "$exe" orbit "$(scenario)" "$dir/B.yaml" -o "$dir/out"
}
# An output that is also an input is refused before any work, and the input is left as it was.
unchanged() {  # unchanged FILE ORIGINAL CASE_STATUS
  cmp -s "$1" "$2" && echo "ok: $1 unchanged" || { echo "FAIL: $1 was changed"; return 1; }
  return "$3"
}
case_gfr_output_is_orbit_input() {
  local o; o=$(copy orbit.h5)
  expect "o.*rbit.h5.*-o.*also an input" - -- "$exe" gfr "$(gfr_settings)" --orbit "$o" -o "$o"; unchanged "$o" "$fix/orbit.h5" $?
}
case_gfr_output_is_noise_input_by_link() {
  local n; n=$(copy noise.h5); ln -s noise.h5 "$dir/link.h5"
  expect "link.h5.*also an input" - -- "$exe" gfr "$(gfr_settings)" --orbit "$fix/orbit.h5" --noise "$n" -o "$dir/link.h5"; unchanged "$n" "$fix/noise.h5" $?
}
case_noise_output_is_orbit_input() {
  local o; o=$(copy orbit.h5)
  sed "s#^orbit: .*#orbit: $o#" "$fix/N.yaml" > "$dir/N.yaml"
  expect "orbit.h5.*-o.*also an input" - -- "$exe" noise series "$dir/N.yaml" -o "$o"; unchanged "$o" "$fix/orbit.h5" $?
}
case_spectrum_output_is_input() {
  local n; n=$(copy noise.h5)
  expect "noise.h5.*also an input" - -- "$exe" spectrum "$n:/lri/range_acceleration_m_s2" -o "$n"; unchanged "$n" "$fix/noise.h5" $?
}

# ---------------------------------------------------------------- every writer takes the lock (issue 22, finding 3)
# lock_held LOCKFILE PATTERN OUTPUT -- COMMAND...: with LOCKFILE held by flock(1), COMMAND is
# refused naming the holder, and its output is not written.
lock_held() {
  local lockfile=$1 pattern=$2 output=$3
  shift 3
  mkdir -p "$(dirname "$lockfile")"
  flock "$lockfile" sleep 20 >/dev/null 2>&1 &
  local holder=$!
  for _ in $(seq 50); do [ -e "$lockfile" ] && break; sleep 0.05; done
  sleep 0.2
  expect "$pattern" "$output" "$@"
  local rc=$?
  kill $(pgrep -P $holder) $holder 2>/dev/null; wait $holder 2>/dev/null  # the holder and its sleep
  return $rc
}
case_lock_held_noise_series() { lock_held "$dir/n.h5.lock" "n.h5.lock.*in use by" "$dir/n.h5" -- "$exe" noise series "$fix/N.yaml" -o "$dir/n.h5"; }
case_lock_held_noise_series_2ranks() {
  lock_held "$dir/n.h5.lock" "n.h5.lock.*in use by" "$dir/n.h5" -- mpiexec -n 2 --oversubscribe --allow-run-as-root "$exe" noise series "$fix/N.yaml" -o "$dir/n.h5"
}
case_lock_held_noise_budget() {
  lock_held "$dir/b.h5.lock" "b.h5.lock.*in use by" "$dir/b.h5" -- "$exe" noise budget "$src/configs/instruments/sgrs.yaml" --orbit "$fix/orbit.h5" --satellite A -o "$dir/b.h5"
}
case_lock_held_lut_build() { lock_held "$dir/t.h5.lock" "t.h5.lock.*in use by" "$dir/t.h5" -- "$exe" lut build "$src/configs/shapes/standard.yaml" -o "$dir/t.h5" --resolution-deg 30; }
case_lock_held_spectrum() { lock_held "$dir/a.h5.lock" "a.h5.lock.*in use by" "$dir/a.h5" -- "$exe" spectrum "$fix/noise.h5:/lri/range_acceleration_m_s2" -o "$dir/a.h5"; }
case_lock_held_report() { report_run; lock_held "$dir/rep/.lock" "rep/.lock.*in use by" "$dir/rep/index.html" -- "$exe" report "$dir/run" -o "$dir/rep"; }
case_lock_held_slurm() { lock_held "$dir/S/.lock" "S/.lock.*in use by" "$dir/S/submit.sh" -- "$exe" slurm "$(slurm_campaign 'name: c')" -o "$dir/S"; }
case_lock_held_montecarlo() {
  printf 'orbit: %s\nrealisations: 1\nmodels: [welch]\nnoise:\n  scenario: corpus\n  seed: 1\n  sampling_s: 5\n  duration_s: 43205\n  accelerometer: %s\n  lri: %s\ngfr:\n  max_degree: 8\n  sampling_s: 5\n  arc_length_s: 1800\n  filter_order: 10\n  iterations: 2\n' \
    "$fix/orbit.h5" "$src/configs/instruments/sgrs.yaml" "$src/configs/instruments/lri_2033.yaml" > "$dir/mc.yaml"
  lock_held "$dir/mc/.lock" "mc/.lock.*in use by" "$dir/mc/montecarlo.h5" -- "$exe" montecarlo "$dir/mc.yaml" -o "$dir/mc"
}
# ---------------------------------------------------------------- inputs that never end (issue 22, finding 1)
# Every reader refuses a path that is no regular file (found by stat, before open: a FIFO
# blocks open() and /dev/zero reads forever) and a file above its kind's size limit.
case_input_gravity_is_device() { expect "/dev/zero.*character device" "$dir/o.h5" -- "$exe" orbit "$(scenario "s#file: gravity/eigen-6s.gfc#file: /dev/zero#")" -o "$dir/o.h5"; }
case_input_eop_is_fifo() {
  mkfifo "$dir/finals.fifo"
  expect "finals.fifo.*FIFO" "$dir/o.h5" -- "$exe" orbit "$(scenario "s#earth_rotation: {model: iers}#earth_rotation: {model: iers, eop_file: $dir/finals.fifo}#")" -o "$dir/o.h5"
}
case_input_scenario_is_fifo() { mkfifo "$dir/S.yaml"; expect "S.yaml.*FIFO" "$dir/o.h5" -- "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5"; }
case_input_leap_seconds_too_large() {
  local d; d=$(data_with eop/tai-utc.dat 's/^//')
  truncate -s 2000000 "$d/eop/tai-utc.dat"  # 2 MB (NUL bytes appended): over the 1 MB limit
  expect "tai-utc.dat.*at most 1000000 bytes" "$dir/o.h5" -- "$exe" --data-dir "$d" orbit "$(scenario)" -o "$dir/o.h5"
}

# ---------------------------------------------------------------- work without bounds (issue 22, finding 2)
# Each count, step and rate is bounded by the work it implies, checked before any work.
# An orbit refusal must also leave no row log or checkpoint.
orbit_refused() {  # orbit_refused PATTERN SED_EXPR...
  local p=$1; shift
  expect "$p" "$dir/o.h5" -- "$exe" orbit "$(scenario "$@")" -o "$dir/o.h5" || return 1
  [ ! -e "$dir/o.h5.rows" ] && [ ! -e "$dir/o.h5.ckpt" ] || { echo "FAIL: o.h5.rows or o.h5.ckpt left behind"; return 1; }
}
case_work_integrator_step_tiny() { orbit_refused "S.yaml:[0-9]+: key 'integrator.step_s'.*0.1..30" 's/step_s: 5, order: 12/step_s: 0.001, order: 12/'; }
case_work_integrator_steps_span() { orbit_refused "integrator.step_s.*force-model evaluations.*at most 1e\+09" 's/^span_days: .*/span_days: 3000/' 's/step_s: 5, order: 12/step_s: 0.1, order: 12/'; }
case_work_attitude_substeps_huge() { orbit_refused "attitude.substeps.*RK4 steps.*at most 4e\+09" '/^attitude:/a\  substeps: 1000000000'; }
case_work_controller_rate_huge() { orbit_refused "attitude.controller.rate_hz.*RK4 steps.*at most 4e\+09" 's/rate_hz: 1.0,/rate_hz: 1e9,/'; }
case_work_gfr_iterations_huge() { expect "G.yaml.*iterations.*within 1..20" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings_sed 's/iterations: 2/iterations: 1000000/')" --orbit "$fix/orbit.h5" -o "$dir/g.h5"; }
case_work_gfr_refinement_huge() { expect "G.yaml.*refinement_steps.*within 0..10" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings 'refinement_steps: 1000000000')" --orbit "$fix/orbit.h5" -o "$dir/g.h5"; }
case_work_gfr_absorbed_draws_huge() { expect "G.yaml.*absorbed_noise_draws.*within 0..1000" "$dir/g.h5" -- "$exe" gfr "$(gfr_settings 'absorbed_noise_draws: 1000000000')" --orbit "$fix/orbit.h5" --noise "$fix/noise.h5" -o "$dir/g.h5"; }
case_work_noise_duration_years() {
  # 4.9e9 s at 5 s is 9.8e8 samples, under the 1e9-sample limit, and its 55 GB may fit the disk
  sed 's/^duration_s: .*/duration_s: 4.9e9/' "$fix/N.yaml" > "$dir/N.yaml"
  expect "N.yaml.*duration_s.*at most 3660 d" "$dir/n.h5" -- "$exe" noise series "$dir/N.yaml" -o "$dir/n.h5"
}
case_work_montecarlo_realisations_huge() {
  { printf 'orbit: %s\nrealisations: 1000000000\nmodels: [welch]\n' "$fix/orbit.h5"
    printf 'noise: {scenario: corpus, seed: 1, sampling_s: 5, duration_s: 43205, accelerometer: %s, lri: %s}\n' \
      "$src/configs/instruments/sgrs.yaml" "$src/configs/instruments/lri_2033.yaml"
    printf 'gfr: {max_degree: 8, sampling_s: 5, arc_length_s: 1800, filter_order: 10, iterations: 2}\n'; } > "$dir/MC.yaml"
  expect "MC.yaml.*realisations.*within 1..1000" "$dir/MC" -- "$exe" montecarlo "$dir/MC.yaml" -o "$dir/MC"
}

# ---------------------------------------------------------------- physics that cannot be (issue 22, finding 3)
gfc_with() {  # gfc_with SED_EXPR: a data directory whose gravity field is edited
  data_with gravity/eigen-6s.gfc "$1"
}
orbit_refused_with_data() {  # orbit_refused_with_data PATTERN DATA_DIR
  expect "$1" "$dir/o.h5" -- "$exe" --data-dir "$2" orbit "$(scenario)" -o "$dir/o.h5" || return 1
  [ ! -e "$dir/o.h5.rows" ] || { echo "FAIL: o.h5.rows left behind"; return 1; }
}
case_physics_gfc_c00_zero() { orbit_refused_with_data "eigen-6s.gfc:77: C00 = 0\.0+e\+00: expected 1" "$(gfc_with 's/^gfc    0    0  1.00000000000e+00/gfc    0    0  0.00000000000e+00/')"; }
case_physics_gfc_columns_swapped() {
  local d; d=$(data_with gravity/eigen-6s.gfc 's/^//')
  awk '$1 ~ /^gfct?$/ { t = $4; $4 = $5; $5 = t } { print }' "$data/gravity/eigen-6s.gfc" > "$d/gravity/eigen-6s.gfc"
  orbit_refused_with_data "eigen-6s.gfc:77: C00 = 0.*expected 1.*swapped" "$d"
}
case_physics_gfc_coefficient_huge() { orbit_refused_with_data "eigen-6s.gfc:[0-9]+: coefficient \(4,2\).*at most 1e-2" "$(gfc_with 's/^\(gfct   4    2 \) *[-0-9.e+]*/\1 1.0e+300/')"; }
case_physics_gfc_gm_in_km() { orbit_refused_with_data "eigen-6s.gfc:[0-9]+: key 'earth_gravity_constant'.*not the Earth's" "$(gfc_with 's/^earth_gravity_constant .*/earth_gravity_constant    398600.4415/')"; }
case_physics_gfc_radius_in_km() { orbit_refused_with_data "eigen-6s.gfc:[0-9]+: key 'radius'.*not the Earth's" "$(gfc_with 's/^radius .*/radius    6378.13646/')"; }
case_physics_inertia_triangle() { orbit_refused "S.yaml:[0-9]+: key 'satellites.A.inertia_kg_m2'.*triangle inequality" '0,/^  A:$/s//  A:\n    inertia_kg_m2: {xx: 1, yy: 1, zz: 100, xy: 0, xz: 0, yz: 0}/'; }
case_physics_srp_flux_infinite() { orbit_refused "S.yaml:[0-9]+: key 'forces.srp.flux_w_m2'.*within 0..10000" 's/flux_w_m2: 1368/flux_w_m2: .inf/'; }
case_physics_integrator_step_huge() { orbit_refused "S.yaml:[0-9]+: key 'integrator.step_s'.*within 0.1..30" 's/step_s: 5, order: 12/step_s: 1e9, order: 12/'; }

if [ "$name" = --list ]; then cases; exit 0; fi
if [ "$name" = fixture ]; then fixture; exit $?; fi
declare -F "case_$name" >/dev/null || { echo "bad_input.sh: no case '$name' (see --list)"; exit 2; }
[ -s "$fix/gfr.h5" ] || { echo "bad_input.sh: the fixture is missing: run the 'fixture' case first"; exit 2; }
dir=$work/$name
rm -rf "$dir" && mkdir -p "$dir"
"case_$name"

#!/usr/bin/env bash
# Values that validate must simulate: for each out-of-range key (the inputs that crashed,
# hung or failed late), `skinsim validate` and `skinsim run` report the same
# FILE:LINE:COL error, exit 2, and run writes nothing. Then the run's guards: an output
# estimate beyond the limit refuses (exit 2), a stall watch stops run and study (exit 3), and a
# study's edited case file is recomputed on --resume with the count on stderr.
# Usage: plausibility_check.sh SKINSIM SOURCE_DIR
set -u
skinsim=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
export SKINSIM_CACHE_DIR="$work/cache"

# check NAME YAML KEY_PATH: the scenario `YAML` (one line) is refused at KEY_PATH.
check() {
  local name=$1 yaml=$2 key=$3
  printf '%s\n' "$yaml" > "$name.yaml"
  "$skinsim" validate "$name.yaml" > v.out 2> v.err
  local vrc=$?
  "$skinsim" run "$name.yaml" -o "out-$name" -q --no-plot > r.out 2> r.err
  local rrc=$?
  local vline rline
  vline=$(grep -m1 ': error: ' v.err || true)
  rline=$(grep -m1 ': error: ' r.err || true)
  if [ $vrc -ne 2 ] || [ $rrc -ne 2 ]; then
    echo "FAIL $name: exit codes validate $vrc, run $rrc (want 2, 2)"; cat v.err r.err; fail=1
  elif ! [[ "$vline" =~ ^$name\.yaml:1:[0-9]+:\ error:\ $key: ]]; then
    echo "FAIL $name: validate said: $vline (want $name.yaml:1:COL: error: $key: ...)"; fail=1
  elif [ "$vline" != "$rline" ]; then
    echo "FAIL $name: validate and run differ:"; echo "  $vline"; echo "  $rline"; fail=1
  elif [ -e "out-$name" ]; then
    echo "FAIL $name: run wrote out-$name"; fail=1
  fi
}

check gravity20 'arm: {dynamics: {gravity_m_s2: 1e20}}' 'arm\.dynamics\.gravity_m_s2'
check gravity200 'arm: {dynamics: {gravity_m_s2: 1e200}}' 'arm\.dynamics\.gravity_m_s2'
check gravity308 'arm: {dynamics: {gravity_m_s2: 1e308}}' 'arm\.dynamics\.gravity_m_s2'
check viscous 'arm: {dynamics: {viscous1_nms: 1e308}}' 'arm\.dynamics\.viscous1_nms'
check velscale 'arm: {servo: {velocity_scale_deg_s: 1e308}}' 'arm\.servo\.velocity_scale_deg_s'
check kp 'arm: {servo: {kp1_nm_rad: 1e12}}' 'arm\.servo\.kp1_nm_rad'
check inertia 'arm: {dynamics: {m22_link_kgm2: 1e-30}}' 'arm\.dynamics\.m22_link_kgm2'
check massmatrix 'arm: {dynamics: {m12_const_kgm2: 5000}}' 'arm\.dynamics\.m12_const_kgm2'
check far15 'world: {obstacles: [{shape: box, x_m: 1e15}]}' 'world\.obstacles\[0\]\.x_m'
check far308 'world: {obstacles: [{shape: cylinder, y_m: -1e308}]}' 'world\.obstacles\[0\]\.y_m'
check farpoint 'world: {obstacles: [{shape: polygon, points_m: [0, 0, 1e9, 0, 0, 1]}]}' \
  'world\.obstacles\[0\]\.points_m'
check huge 'world: {obstacles: [{shape: box, size_x_m: 1e300}]}' 'world\.obstacles\[0\]\.size_x_m'
check crossing 'world: {obstacles: [{shape: polygon, x_m: 2, points_m: [0, 0, 1, 1, 1, 0, 0, 1]}]}' \
  'world\.obstacles\[0\]\.points_m'
check collinear 'world: {obstacles: [{shape: polygon, x_m: 2, points_m: [0, 0, 1, 0, 2, 0]}]}' \
  'world\.obstacles\[0\]\.points_m'
check tracens 'sim: {trace_signal_period: 1 ns}' 'sim\.trace_signal_period'
check watchdogns 'sim: {watchdog_period: 1 ns}' 'sim\.watchdog_period'
check plannerns 'computers: {planner: {period: 1 ns}}' 'computers\.planner\.period'
check pumans 'computers: {puma: {period: 1 ns}}' 'computers\.puma\.period'
check sensconns 'computers: {senscon: {period: 1 ns}}' 'computers\.senscon\.period'
check dwell 'controller: {senscon: {dwell_s: 1e-9}}' 'controller\.senscon\.dwell_s'
check maxtime 'sim: {max_time: 1e9}' 'sim\.max_time'
check bits17 'hardware: {adc: {bits: 17}}' 'hardware\.adc\.bits'
check bits24 'hardware: {adc: {bits: 24}}' 'hardware\.adc\.bits'
check conversion 'hardware: {adc: {conversion_s: 0}}' 'hardware\.adc\.conversion_s'
check rays 'hardware: {optics: {rays_per_beam: 200000}}' 'hardware\.optics\.rays_per_beam'
check detector90 'hardware: {optics: {detector_half_angle_deg: 90}}' \
  'hardware\.optics\.detector_half_angle_deg'
check detector0 'hardware: {optics: {detector_half_angle_deg: 0}}' \
  'hardware\.optics\.detector_half_angle_deg'
check specular 'hardware: {optics: {specular_tolerance_deg: 90}}' \
  'hardware\.optics\.specular_tolerance_deg'
check beam90 'hardware: {layout: {beam_half_angle_deg: 90}}' 'hardware\.layout\.beam_half_angle_deg'
check cje 'hardware: {receiver: {cje_f: 0}}' 'hardware\.receiver\.cje_f'
check clamp0 'hardware: {receiver: {vco_clamp: 0}}' 'hardware\.receiver\.vco_clamp'
check hysteresis 'hardware: {receiver: {digital_hysteresis: 1}}' 'hardware\.receiver\.digital_hysteresis'
check outgain 'hardware: {receiver: {out_gain: -1}}' 'hardware\.receiver\.out_gain'
check gain 'hardware: {receiver: {amp_gain: 1e300}}' 'hardware\.receiver\.amp_gain'
check f0 'hardware: {modules: [{f0_hz: 1e300}, {}, {}, {}, {}]}' 'hardware\.modules\[0\]\.f0_hz'

# Found by the random-scenario property test (tests/scheduler/cosim/random_scenarios_test.cpp),
# each a run-time InputError without a position before: the kept regressions.
# Seed 8: a polygon the world (rotated, then moved) found crossing itself.
check seed8polygon 'world: {obstacles: [{name: o1, x_m: 0.16962471340066632, y_m: -0.88737991104980118, angle_deg: 203.56699162690563, shape: polygon, points_m: [-0.011037128539629185, 0.013598346478776951, -0.22883145499097304, 0.35711849993987649, 0.0056109226243394438, -0.001948509140326856, -0.06896915088122367, 0.13697722204750165, 0.00034213883311431551, -0.0031246320890312481, -0.020644337207549265, 0.005131838855173875, -0.0042249780241735094, 0.0028051241211548843, 0.020209350454366084, 0.015361824314617297, -0.00093424731251634324, 0.0026035756025261764]}]}' \
  'world\.obstacles\[0\]\.points_m'
# Seed 14: module 4 fans half of the pairs round each link end.
check tipfan 'hardware: {layout: {tip_fan_pairs: 3}}' 'hardware\.layout\.tip_fan_pairs'
# Seed 37: a cost entry renamed, so an operation of Senscon's program has no cost.
check costop 'hardware: {costs: [{op: port_write, best_s: 1e-6, worst_s: 2e-6}]}' 'hardware\.costs'
# Seed 68: DPP follows joint limits closer than it senses them.
check dpplimits 'controller: {planner: {limit_sense_deg: 1}}' 'controller\.planner\.limit_sense_deg'
check stopradius 'controller: {planner: {stop_radius_deg: 0}}' 'controller\.planner\.stop_radius_deg'
check adc9 'hardware: {adc: {bits: 9}}' 'hardware\.adc\.bits'
# Seed 100244: a 5e-9 deg LED cone made non-finite rays.
check thincone 'hardware: {layout: {beam_half_angle_deg: 4.8382144969368838e-09}}' \
  'hardware\.layout\.beam_half_angle_deg'

# checkset NAME KEY SET...: the defaults with these --set are refused alike by validate and
# run at KEY (the --set or a key without a position in the file).
checkset() {
  local name=$1 key=$2
  shift 2
  printf '{}\n' > "$name.yaml"
  local sets=()
  for x in "$@"; do sets+=(--set "$x"); done
  "$skinsim" validate "$name.yaml" "${sets[@]}" > v.out 2> v.err
  local vrc=$?
  "$skinsim" run "$name.yaml" -o "out-$name" -q --no-plot "${sets[@]}" > r.out 2> r.err
  local rrc=$?
  local vline rline
  vline=$(grep -m1 ': error: ' v.err || true)
  rline=$(grep -m1 ': error: ' r.err || true)
  if [ $vrc -ne 2 ] || [ $rrc -ne 2 ] || ! [[ "$vline" == *": error: $key: "* ]] ||
     [ "$vline" != "$rline" ] || [ -e "out-$name" ]; then
    echo "FAIL $name: validate $vrc: $vline / run $rrc: $rline"; fail=1
  fi
}
# Seed 12: a cost's worst_s below its best_s, patched by --set (list-element checks were
# dropped from the final pass over the --set values).
checkset costset 'hardware.costs[2].worst_s' 'hardware.costs[2].worst_s=1.0661825349665738e-08'
# Seed 20: the arm's upper arm longer than the planner assumes, so Senscon's sensor map
# had a site beyond the link.
checkset sites 'controller.planner.l1_m' 'arm.geometry.l1_m=0.5'

# The same through --set: the error names the --set.
"$skinsim" run "$src/scenarios/paper/rectangle.yaml" -o out-set -q --no-plot \
  --set arm.dynamics.gravity_m_s2=1e20 > /dev/null 2> set.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'arm.dynamics.gravity_m_s2: expected a number in \[0, 100\]' set.err; then
  echo "FAIL --set gravity: exit $rc"; cat set.err; fail=1
fi

# The output guard: about 2.6 TB of signals; refused at once, nothing written.
"$skinsim" run "$src/scenarios/paper/rectangle.yaml" -o out-big -q --no-plot \
  --set sim.max_time=1e5 --set host.leg_timeout=1e5 --set 'sim.trace_signal_period=10 us' \
  > /dev/null 2> big.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'the run would write about .* GB of traces' big.err || [ -e out-big ]; then
  echo "FAIL output guard: exit $rc"; cat big.err; fail=1
fi
# ... and the event guard.
"$skinsim" run "$src/scenarios/paper/rectangle.yaml" -o out-events -q --no-plot \
  --max-events 1000 > /dev/null 2> events.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'the run would dispatch about' events.err; then
  echo "FAIL event guard: exit $rc"; cat events.err; fail=1
fi

# The stall watch: with a 1 ms timeout even the setup counts as stuck; the run is stopped
# through the signal path (exit 3, a message, no output folder, no staging left).
"$skinsim" run "$src/scenarios/paper/rectangle.yaml" -o out-stall -q --no-plot \
  --stall-timeout 0.001 > /dev/null 2> stall.err
rc=$?
if [ $rc -ne 3 ] || ! grep -q 'no progress' stall.err || [ -e out-stall ] ||
  ls -d out-stall.tmp-* > /dev/null 2>&1; then
  echo "FAIL stall watch: exit $rc"; cat stall.err; ls; fail=1
fi
# ... and a study: stopped alike, exit 3, its incomplete.json says by the stall watch.
cp "$src/scenarios/paper/rectangle.yaml" stall-base.yaml
cat > stall-study.yaml <<'YAML'
study: {name: stalls, kind: run, base_scenario: stall-base.yaml}
parameters:
  - {key: sim.max_time, values: [0.2, 0.3]}
YAML
"$skinsim" study stall-study.yaml -o st-stall -q --no-plot -j 1 --stall-timeout 0.001 \
  > /dev/null 2> stall-study.err
rc=$?
if [ $rc -ne 3 ] || ! grep -q 'stopped by the stall watch' stall-study.err ||
  ! grep -q 'stopped_by.*the stall watch' st-stall/incomplete.json; then
  echo "FAIL study stall watch: exit $rc"; cat stall-study.err st-stall/incomplete.json; fail=1
fi

# A study's edited case file is recomputed on --resume, and stderr says how many.
printf 'name: base\n' > base.yaml
cat > study.yaml <<'YAML'
study: {name: small, kind: selftest, base_scenario: base.yaml, seed: 5}
parameters:
  - {key: world.arm_albedo, values: [0.25, 0.5, 0.75]}
YAML
"$skinsim" study study.yaml -o st --no-plot -q > /dev/null 2>&1 || { echo "FAIL study run"; fail=1; }
cp st/results.csv results.before
# The value on the line after the metric "sum" (json_text prints one item a line).
sed -i '/"sum",/{n;s/[-0-9.e][-0-9.e]*/12345/}' st/cases/1.json
grep -q 12345 st/cases/1.json || { echo "FAIL: the edit did not apply"; cat st/cases/1.json; fail=1; }
"$skinsim" study study.yaml -o st --resume --no-plot > /dev/null 2> resume.err
if ! grep -q '1 case file(s) in st do not match; recomputing them' resume.err; then
  echo "FAIL resume message"; cat resume.err; fail=1
fi
cmp -s st/results.csv results.before || { echo "FAIL results changed after resume"; fail=1; }

[ $fail -eq 0 ] && echo "plausibility: all checks passed"
exit $fail

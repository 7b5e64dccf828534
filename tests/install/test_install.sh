#!/usr/bin/env bash
# tests/install: test_install.sh CMAKE BUILD_DIR BINDIR LIBDIR DATADIR SHORT_SCENARIO
# Installs BUILD_DIR into a fresh temporary prefix, checks what went where, then runs the installed
# `sonoservo` from there (working directory: the temporary folder, no LD_LIBRARY_PATH): `sim` on an
# installed scenario and the demo launch file on loopback DDS. Removes the prefix on exit.
set -euo pipefail
cmake=$1 build=$2 bindir=$3 libdir=$4 datadir=$5 short_scenario=$6
domain=$(( ${SONOSERVO_TEST_DOMAIN_BASE:-150} + 75 ))

work=$(mktemp -d "${TMPDIR:-/tmp}/sonoservo-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }

if ! "$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1; then
  cat "$work/install.log"; fail "cmake --install $build --prefix $prefix"
fi
cd "$work"
unset LD_LIBRARY_PATH

# What goes where.
exe=$prefix/$bindir/sonoservo
share=$prefix/$datadir/sonoservo
for f in "$exe" "$prefix/$bindir/sonoservo_volume" \
         "$prefix/$libdir"/libsonoservo_{perception,control,launch}_components.so \
         "$prefix/$libdir"/libsonoservo_robot_component.so \
         "$share"/bringup/{sim,sim_mixed}.launch.yaml "$share"/bringup/scenarios/ellipsoid_model_l1.yaml \
         "$share"/bringup/phantoms/ellipsoid.yaml "$share"/bringup/dds/{fastdds,cyclonedds}_loopback.xml \
         "$share"/idl/sonoservo_msgs.idl; do
  [[ -e $f ]] || fail "not installed: ${f#"$prefix"/}"
done

# Every project library the executable loads comes from the prefix (RUNPATH $ORIGIN/../lib, and
# $ORIGIN on the libraries for the ones they load themselves), none from the build tree.
ldd "$exe" > ldd.txt || { cat ldd.txt; fail "ldd $exe"; }
grep -q 'not found' ldd.txt && { cat ldd.txt; fail "unresolved libraries"; }
project_libs=$(grep -c 'libsonoservo_' ldd.txt || true)
[[ $project_libs -ge 4 ]] || { cat ldd.txt; fail "expected the 4 component libraries, ldd lists $project_libs"; }
lib_real=$(realpath "$prefix/$libdir")
while read -r name _ path _; do
  [[ $(realpath "$path") == "$lib_real/$name" ]] || { cat ldd.txt; fail "$name resolves to $path, outside the prefix"; }
done < <(grep 'libsonoservo_' ldd.txt)

# `sonoservo sim` on an installed scenario (DDS-free, faster than real time).
start=$SECONDS
status=0
"$exe" sim --scenario "$share/bringup/scenarios/ellipsoid_model_l1.yaml" --out sim > sim.log 2>&1 || status=$?
[[ $status -eq 0 ]] || { cat sim.log; fail "sonoservo sim exited $status"; }
grep -q '"ok": true' sim/summary.json || { cat sim.log; fail "sim: summary.json without ok: true"; }
[[ -s sim/trace.csv ]] || fail "sim: no trace.csv"
echo "sim from the prefix: $((SECONDS - start)) s"

# The demo from the prefix: the installed launch file (one container, spawned as a child process
# of the installed executable), the short scenario, a test domain on loopback.
cp "$short_scenario" short.yaml
start=$SECONDS
status=0
"$exe" launch "$share/bringup/sim.launch.yaml" --scenario short.yaml --domain "$domain" --out demo > demo.log 2>&1 ||
  status=$?
[[ $status -eq 0 ]] || { cat demo.log; fail "sonoservo launch exited $status"; }
grep -q '"ok": true' demo/summary.json || { cat demo.log; fail "launch: summary.json without ok: true"; }
grep -q '"converged": true' demo/summary.json || { cat demo.log; fail "launch: target not reached"; }
[[ -s demo/trace.csv ]] || fail "launch: no trace.csv"
ls demo/*.png > /dev/null 2>&1 || { cat demo.log; fail "launch: no plots"; }
echo "demo from the prefix (domain $domain): $((SECONDS - start)) s"
cat demo.log

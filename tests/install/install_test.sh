#!/usr/bin/env bash
# The installed SDK as another team meets it (issue 17):
#  1. `cmake --install BUILD --prefix P` (a temporary P) and the layout it gives: bin/skidloc,
#     every lib/libskidloc_*.so, every public header, share/skidloc/config/, the CMake package;
#     no test program, no build-tree file, no source or build path in any installed binary;
#  2. tests/plugins/example_estimator.cpp and example_stage.cpp built out of tree from a copy,
#     against P only (tests/install/example_project: find_package(skidloc), skidloc::estimation,
#     skidloc::pipeline);
#  3. with the source and build trees hidden (a private mount namespace, when run as root):
#     P/bin/skidloc replays a committed rawlog with the defaults of P/share/skidloc, with the
#     out-of-tree plugin's estimator, with its stage in a config's `stages:`, with
#     SKIDLOC_DATA_DIR, with docs/howto-write-a-stage.md's stage (its code, CMakeLists.txt
#     and config taken out of the page and built against P); MRPT's rawlog-edit reads the
#     replay's estimates.rawlog with P/lib/libskidloc_mrpt.so; errors name SKIDLOC_DATA_DIR.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR CMAKE CXX RAWLOG_EDIT
set -euo pipefail
build=$(cd "$1" && pwd -P)
src=$(cd "$2" && pwd -P)
cmake=$3 cxx=$4 rawlog_edit=$5

tmp=$(mktemp -d "${TMPDIR:-/tmp}/skidloc_install_test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
tmp=$(cd "$tmp" && pwd -P)
prefix=$tmp/prefix

fail() {
	echo "install_test: FAIL: $*" >&2
	exit 1
}
step() { echo "install_test: $*"; }
for t in jq strings readelf; do
	command -v "$t" > /dev/null || fail "'$t' not found (Debian packages jq, binutils: scripts/setup.sh)"
done

step "cmake --install $build --prefix $prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" 2>&1 ||
	fail "cmake --install failed: $(tail -n 5 "$tmp/install.log")"

step "layout"
modules=(kinematics dynamics io estimation monitor sim mapping dds pipeline eval)
expected=(bin/skidloc lib/libskidloc_mrpt.so
	lib/cmake/skidloc/skidlocConfig.cmake lib/cmake/skidloc/skidlocConfigVersion.cmake
	lib/cmake/skidloc/skidlocTargets.cmake
	share/skidloc/config/skidloc.yaml share/skidloc/config/robot.yaml
	share/skidloc/config/scenarios/figure8.yaml share/skidloc/config/dds/loopback.xml
	share/skidloc/config/mrpt/icp-slam.ini share/skidloc/config/mrpt/pf-localization.ini)
for m in "${modules[@]}"; do expected+=("lib/libskidloc_$m.so"); done
# Every public header of every module and of the plugin.
for inc in "$src"/modules/*/include "$src"/plugins/*/include; do
	while IFS= read -r h; do expected+=("include/$h"); done < <(cd "$inc" && find . -name '*.h' | sed 's|^\./||')
done
for f in "${expected[@]}"; do [ -f "$prefix/$f" ] || fail "not installed: $f"; done
# The modules' private/ headers (their own sources' and the tests') are not part of the SDK.
for priv in "$src"/modules/*/private; do
	[ -d "$priv" ] || continue
	while IFS= read -r h; do
		[ ! -e "$prefix/include/$h" ] || fail "a private header is installed: include/$h"
	done < <(cd "$priv" && find . -name '*.h' | sed 's|^\./||')
done
step "  ${#expected[@]} files where expected"
[ "$(ls "$prefix/bin")" = skidloc ] || fail "bin/ holds more than skidloc: $(ls "$prefix/bin" | tr '\n' ' ')"
extra=$(cd "$prefix" && find . \( -name '*_test' -o -name '*benchmark*' -o -name 'fuzz_*' -o \
	-name '*example_estimator*' -o -name '*example_stage*' -o -name 'skidloc_build_tree.txt' -o -name '*.cpp' \) -print)
[ -z "$extra" ] || fail "installed but not part of the SDK: $extra"

step "no source or build path in the installed binaries and package"
found=$(strings -a "$prefix/bin/skidloc" "$prefix"/lib/*.so | grep -F -e "$src" -e "$build" | sort -u | head -n 5 || true)
[ -z "$found" ] || fail "installed binaries name the source or build tree: $found"
found=$(grep -rlF -e "$src" -e "$build" "$prefix/lib/cmake" "$prefix/include" || true)
[ -z "$found" ] || fail "installed files name the source or build tree: $found"
for f in "$prefix/bin/skidloc" "$prefix"/lib/*.so; do
	readelf -d "$f" | grep -qF 'path: [$ORIGIN/../lib]' ||
		fail "$f: RUNPATH is not \$ORIGIN/../lib: $(readelf -d "$f" | grep -i path || echo none)"
done

step "out-of-tree plugin: find_package(skidloc) with CMAKE_PREFIX_PATH=$prefix"
mkdir -p "$tmp/example" "$tmp/data"
cp "$src/tests/install/example_project/CMakeLists.txt" "$src/tests/plugins/example_estimator.cpp" \
	"$src/tests/plugins/example_stage.cpp" "$tmp/example/"
cp "$src/rawlogs/straight.rawlog" "$tmp/data/"
"$cmake" -S "$tmp/example" -B "$tmp/example/build" -DCMAKE_BUILD_TYPE=Release \
	-DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
	-DEXAMPLE_ESTIMATOR_SOURCE="$tmp/example/example_estimator.cpp" \
	-DEXAMPLE_STAGE_SOURCE="$tmp/example/example_stage.cpp" > "$tmp/example.log" 2>&1 ||
	fail "configuring the example project failed: $(grep -A3 -m1 'Error' "$tmp/example.log" || tail -n 5 "$tmp/example.log")"
grep -qx "skidloc_DIR:PATH=$prefix/lib/cmake/skidloc" "$tmp/example/build/CMakeCache.txt" ||
	fail "find_package(skidloc) did not use $prefix: $(grep skidloc_DIR "$tmp/example/build/CMakeCache.txt")"
"$cmake" --build "$tmp/example/build" > "$tmp/example_build.log" 2>&1 ||
	fail "building the example plugin failed: $(tail -n 10 "$tmp/example_build.log")"
plugin=$tmp/example/build/libexample_estimator.so
[ -f "$plugin" ] || fail "no $plugin"
! readelf -d "$plugin" | grep -qF -e "$src" -e "$build" || fail "$plugin links the build tree"
stage=$tmp/example/build/libexample_stage.so
[ -f "$stage" ] || fail "no $stage"
! readelf -d "$stage" | grep -qF -e "$src" -e "$build" || fail "$stage links the build tree"

step "docs/howto-write-a-stage.md: its files, built against $prefix"
# Every fenced block whose info string names a file ("```cpp file=slide_log.cpp"), as it is.
mkdir -p "$tmp/howto"
awk -v dir="$tmp/howto" '
	/^```[a-z]* file=/ { sub(/^```[a-z]* file=/, ""); out = dir "/" $0; printf "" > out; next }
	/^```/ && out != "" { close(out); out = ""; next }
	out != "" { print >> out }' "$src/docs/howto-write-a-stage.md"
for f in slide_log.cpp CMakeLists.txt stages.yaml; do
	[ -s "$tmp/howto/$f" ] || fail "docs/howto-write-a-stage.md has no block 'file=$f'"
done
"$cmake" -S "$tmp/howto" -B "$tmp/howto/build" -DCMAKE_BUILD_TYPE=Release \
	-DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/howto.log" 2>&1 ||
	fail "configuring the how-to's project failed: $(grep -A3 -m1 'Error' "$tmp/howto.log" || tail -n 5 "$tmp/howto.log")"
"$cmake" --build "$tmp/howto/build" > "$tmp/howto_build.log" 2>&1 ||
	fail "building the how-to's stage failed: $(tail -n 10 "$tmp/howto_build.log")"
[ -f "$tmp/howto/build/libacme_slide_log.so" ] || fail "the how-to's build made no libacme_slide_log.so"
cp "$src/rawlogs/circle_sand.rawlog" "$tmp/data/"

# The runs of the installed program: in a script of their own, so that they can run with the
# source and build trees hidden.
cat > "$tmp/run_installed.sh" << 'RUNS'
set -euo pipefail
prefix=$1 tmp=$2 plugin=$3 rawlog_edit=$4 hidden=$5 stage=$6
fail() {
	echo "install_test: FAIL: $*" >&2
	exit 1
}
step() { echo "install_test: $*"; }
unset LD_LIBRARY_PATH SKIDLOC_DATA_DIR
exe=$prefix/bin/skidloc
rawlog=$tmp/data/straight.rawlog
for d in $hidden; do [ -z "$(ls -A "$d")" ] || fail "$d is not hidden"; done
json() { jq -r "$2" "$1/summary.json"; }
# Runs the command; its stderr in $tmp/err, its exit code in rc.
runs() {
	rc=0
	"$@" > "$tmp/out" 2> "$tmp/err" || rc=$?
}

step "skidloc --version (libraries found through RUNPATH)"
"$exe" --version > /dev/null || fail "$exe --version"

step "replay with the installed defaults"
runs "$exe" replay --quiet --no-map --rawlog "$rawlog" --out "$tmp/run_default"
[ "$rc" = 0 ] || fail "replay with the defaults: exit $rc: $(cat "$tmp/err")"
[ "$(json "$tmp/run_default" .config)" = "$prefix/share/skidloc/config/skidloc.yaml" ] ||
	fail "default config: $(json "$tmp/run_default" .config), not $prefix/share/skidloc/config/skidloc.yaml"
[ "$(json "$tmp/run_default" .estimator)" = skidloc::SlipAwareEKF ] ||
	fail "default estimator: $(json "$tmp/run_default" .estimator)"

step "replay with the out-of-tree plugin's estimator"
runs "$exe" replay --quiet --no-map --rawlog "$rawlog" --out "$tmp/run_plugin" \
	--estimator acme::ConstantVelocity --plugins "$plugin"
[ "$rc" = 0 ] || fail "replay --plugins $plugin: exit $rc: $(cat "$tmp/err")"
[ "$(json "$tmp/run_plugin" .estimator)" = acme::ConstantVelocity ] ||
	fail "estimator used: $(json "$tmp/run_plugin" .estimator)"
# Its own motion: x = 1 m/s (its default speed) times the time since the first estimate.
awk '/^#/ { next } n++ == 0 { t0 = $1 } { d = $2 - ($1 - t0); if (d < 0) d = -d; if (d > 1e-5 || $3 != 0) bad++ }
	END { if (n < 100 || bad) { print n " poses, " bad + 0 " not the plugin'"'"'s"; exit 1 } }' \
	"$tmp/run_plugin/trajectory.tum" || fail "trajectory.tum is not the plugin estimator's"
runs "$exe" replay --quiet --no-map --rawlog "$rawlog" --out "$tmp/run_noplugin" --estimator acme::ConstantVelocity
[ "$rc" != 0 ] && grep -q -- --plugins "$tmp/err" || fail "without --plugins acme::ConstantVelocity was found"

step "replay with the out-of-tree plugin's stage in a config's stages:"
cfg=$tmp/stage.yaml
sed "s|^robot: robot.yaml|robot: $prefix/share/skidloc/config/robot.yaml|" \
	"$prefix/share/skidloc/config/skidloc.yaml" > "$cfg"
printf 'stages:\n  - {class_name: acme::EstimateCounter, params: {file: counted.txt}}\n' >> "$cfg"
runs "$exe" replay --quiet --no-map --rawlog "$rawlog" --out "$tmp/run_stage" --config "$cfg" --plugins "$stage"
[ "$rc" = 0 ] || fail "replay with the stage: exit $rc: $(cat "$tmp/err")"
counted=$(cut -d' ' -f1 "$tmp/run_stage/counted.txt" 2> /dev/null || true)
[ -n "$counted" ] && [ "$counted" = "$(json "$tmp/run_stage" .poses_written)" ] &&
	[ "$(json "$tmp/run_stage" .acme_counter.estimates)" = "$counted" ] ||
	fail "the stage counted ${counted:-nothing}, not the $(json "$tmp/run_stage" .poses_written) estimates written"

step "replay with docs/howto-write-a-stage.md's stage and config"
cfg=$tmp/howto.yaml
sed "s|^robot: robot.yaml|robot: $prefix/share/skidloc/config/robot.yaml|" \
	"$prefix/share/skidloc/config/skidloc.yaml" > "$cfg"
cat "$tmp/howto/stages.yaml" >> "$cfg"
runs "$exe" replay --quiet --no-map --rawlog "$tmp/data/circle_sand.rawlog" --out "$tmp/run_howto" \
	--config "$cfg" --plugins "$tmp/howto/build/libacme_slide_log.so"
[ "$rc" = 0 ] || fail "replay with the how-to's stage: exit $rc: $(cat "$tmp/err")"
csv=$tmp/run_howto/slides.csv
[ -f "$csv" ] && [ ! -e "$csv.tmp" ] || fail "the how-to's stage left no $csv (or its .tmp)"
# One line per slide alert of alerts.jsonl, with its start and end.
want=$(jq -r 'select(.event == "end" and .kind == "slide") | "\(.start) \(.end)"' "$tmp/run_howto/alerts.jsonl" |
	awk '{ printf "%.3f,%.3f\n", $1, $2 }')
got=$(tail -n +2 "$csv" | cut -d, -f1,2)
[ -n "$want" ] && [ "$got" = "$want" ] ||
	fail "slides.csv has $(tail -n +2 "$csv" | wc -l) slides, alerts.jsonl $(echo "$want" | grep -c . || true): $got / $want"
[ "$(json "$tmp/run_howto" .acme_slide_log.slides)" = "$(echo "$want" | wc -l)" ] ||
	fail "summary.json's acme_slide_log: $(json "$tmp/run_howto" .acme_slide_log)"

step "rawlog-edit --plugins $prefix/lib/libskidloc_mrpt.so --info"
objects() { sed -n 's/^Overall number of objects *: *//p'; }
n_in=$("$rawlog_edit" --info -i "$rawlog" 2>&1 | objects || true)
poses=$(json "$tmp/run_default" .poses_written)
info=$("$rawlog_edit" --plugins "$prefix/lib/libskidloc_mrpt.so" --info -i "$tmp/run_default/estimates.rawlog" 2>&1) ||
	fail "rawlog-edit --plugins: $info"
n_out=$(echo "$info" | objects)
[ -n "$n_in" ] && [ "$n_out" = $((n_in + poses)) ] ||
	fail "rawlog-edit read ${n_out:-no} objects of estimates.rawlog, not $n_in + $poses: $info"
bare=$("$rawlog_edit" --info -i "$tmp/run_default/estimates.rawlog" 2>&1 | objects || true)
[ "$bare" != "$n_out" ] || fail "rawlog-edit reads estimates.rawlog without the plugin too: the check proves nothing"

step "scenarios and the DDS profile from the installed data"
runs "$exe" sim --scenario no_such_scenario --out "$tmp/sim/x.rawlog"
[ "$rc" != 0 ] && [ "$(wc -l < "$tmp/err")" = 1 ] &&
	grep -qF "$prefix/share/skidloc/config/scenarios/no_such_scenario.yaml" "$tmp/err" &&
	grep -qF SKIDLOC_DATA_DIR "$tmp/err" || fail "sim with an unknown scenario: exit $rc: $(cat "$tmp/err")"
runs "$exe" stability --json
[ "$rc" = 0 ] || fail "stability with the installed config: $(cat "$tmp/err")"
# No publisher: times out (exit 3) once the participant is up with the default profile.
runs "$exe" echo --topic odom --count 1 --timeout 0.3
[ "$rc" = 3 ] || fail "echo with the installed DDS profile: exit $rc: $(cat "$tmp/err")"

step "SKIDLOC_DATA_DIR"
mkdir -p "$tmp/own"
cp -r "$prefix/share/skidloc/config" "$tmp/own/"
runs env SKIDLOC_DATA_DIR="$tmp/own" "$exe" replay --quiet --no-map --rawlog "$rawlog" --out "$tmp/run_env"
[ "$rc" = 0 ] && [ "$(json "$tmp/run_env" .config)" = "$tmp/own/config/skidloc.yaml" ] ||
	fail "SKIDLOC_DATA_DIR=$tmp/own: exit $rc, config $(json "$tmp/run_env" .config 2> /dev/null): $(cat "$tmp/err")"
rm "$tmp/own/config/skidloc.yaml"
runs env SKIDLOC_DATA_DIR="$tmp/own" "$exe" replay --quiet --no-map --rawlog "$rawlog" --out "$tmp/run_missing"
[ "$rc" != 0 ] && [ "$(wc -l < "$tmp/err")" = 1 ] && grep -qF "$tmp/own/config/skidloc.yaml" "$tmp/err" &&
	grep -qF SKIDLOC_DATA_DIR "$tmp/err" || fail "a missing data file: exit $rc: $(cat "$tmp/err")"
echo "install_test: the installed program runs${hidden:+ with $hidden hidden}"
RUNS

hidden=$src
case "$build/" in "$src"/*) ;; *) hidden="$hidden $build" ;; esac
args=("$prefix" "$tmp" "$plugin" "$rawlog_edit")
# run_installed.sh's 5th argument is the hidden trees; the stage comes after it.
if [ "$(id -u)" = 0 ] && unshare -m -n true 2> /dev/null; then
	# A private mount and network namespace: the trees are empty folders there, and only the
	# loopback interface exists (for echo's DDS participant). Nothing changes outside it.
	unshare -m -n bash -c 'set -e; for d in $1; do mount -t tmpfs none "$d"; done; ip link set lo up 2> /dev/null || true
		shift; exec bash "$@"' sh "$hidden" "$tmp/run_installed.sh" "${args[@]}" "$hidden" "$stage"
else
	echo "install_test: not root or no unshare: the source and build trees stay visible"
	bash "$tmp/run_installed.sh" "${args[@]}" "" "$stage"
fi
step "PASS"

#!/usr/bin/env bash
# The kit as a user meets it: builds quatref from this source tree, installs it
# into PREFIX_DIR, then configures, builds and tests properties/example (toyquat)
# against that installation only, in a fresh build dir. Non-zero on any failure.
# Usage: properties/example/run-consumer-test.sh PREFIX_DIR
#   QUATREF_BUILD_DIR  quatref's build dir to reuse (default: .build, as tools/build)
#   QUATREF_JOBS       parallel build and test jobs (default 2)
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 PREFIX_DIR" >&2; exit 2; }
start=$SECONDS
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
mkdir -p "$1"
prefix="$(cd "$1" && pwd)"
export QUATREF_BUILD_DIR="${QUATREF_BUILD_DIR:-$root/.build}"
jobs="${QUATREF_JOBS:-2}"

"$root/tools/build"
cmake --install "$QUATREF_BUILD_DIR" --prefix "$prefix" >/dev/null
installed=$SECONDS

# A fresh build dir each time: nothing cached from an earlier quatref.
example_build="$(mktemp -d "${TMPDIR:-/tmp}/quatref-example.XXXXXX")"
trap 'rm -rf "$example_build"' EXIT
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -Werror: the installed headers must compile warning-free in a user's build too.
cmake -S "$here" -B "$example_build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_FLAGS=-Werror \
  "${launcher[@]}" >/dev/null
set +e  # progress lines dropped; the build's own status decides, not grep's
cmake --build "$example_build" --parallel "$jobs" | grep -vE '^\[[0-9]+/[0-9]+\] '
status=${PIPESTATUS[0]}
set -e
[ "$status" -eq 0 ] || { echo "run-consumer-test: the example does not build" >&2; exit 1; }
built=$SECONDS
ctest --test-dir "$example_build" --output-on-failure --parallel "$jobs"
# The installed tool finds the installed vectors by itself (no --vectors, no source tree).
(cd / && "$prefix/bin/quatref" check --impl fast --quiet) ||
  { echo "run-consumer-test: the installed quatref check failed on its installed vectors" >&2; exit 1; }
packaged=$SECONDS

# The same example with quatref from FetchContent (git, this commit), as a subproject:
# its libraries, the kit and the conformance function, not its tools or tests.
fetched=skipped
if [ -z "${QUATREF_SKIP_FETCHCONTENT:-}" ] && commit="$(git -C "$root" rev-parse HEAD 2>/dev/null)"; then
  fetch_build="$(mktemp -d "${TMPDIR:-/tmp}/quatref-fetch.XXXXXX")"
  trap 'rm -rf "$example_build" "$fetch_build"' EXIT
  cmake -S "$here" -B "$fetch_build" -G Ninja -DQUATREF_CONSUME=fetchcontent -DQUATREF_GIT_REPOSITORY="$root" \
    -DQUATREF_GIT_TAG="$commit" -DCMAKE_CXX_FLAGS=-Werror "${launcher[@]}" >/dev/null
  set +e
  cmake --build "$fetch_build" --parallel "$jobs" | grep -vE '^\[[0-9]+/[0-9]+\] '
  status=${PIPESTATUS[0]}
  set -e
  [ "$status" -eq 0 ] || { echo "run-consumer-test: the example does not build with FetchContent" >&2; exit 1; }
  ctest --test-dir "$fetch_build" --output-on-failure --parallel "$jobs" >"$fetch_build/ctest.log" ||
    { cat "$fetch_build/ctest.log"; echo "run-consumer-test: the FetchContent build's tests failed" >&2; exit 1; }
  [ ! -e "$fetch_build/_deps/quatref-build/tools/quatref" ] ||
    { echo "run-consumer-test: a subproject quatref built its tools" >&2; exit 1; }
  fetched="$((SECONDS - packaged)) s (commit ${commit:0:12})"
fi
echo "run-consumer-test: passed in $((SECONDS - start)) s: quatref built and installed in $prefix" \
  "$((installed - start)) s, the example configured and built $((built - installed)) s, tested $((packaged - built)) s;" \
  "with FetchContent: $fetched"

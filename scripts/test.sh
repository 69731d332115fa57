#!/usr/bin/env bash
# Copyright 2026 grasp3 maintainers
#
# Redistribution and use in source and binary forms, with or without
# modification, are permitted provided that the following conditions are met:
#
#    * Redistributions of source code must retain the above copyright
#      notice, this list of conditions and the following disclaimer.
#
#    * Redistributions in binary form must reproduce the above copyright
#      notice, this list of conditions and the following disclaimer in the
#      documentation and/or other materials provided with the distribution.
#
#    * Neither the name of the grasp3 maintainers nor the names of its
#      contributors may be used to endorse or promote products derived from
#      this software without specific prior written permission.
#
# THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
# AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
# IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
# ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
# LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
# CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
# SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
# INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
# CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
# ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
# POSSIBILITY OF SUCH DAMAGE.

# The whole test suite: set up (scripts/bootstrap.sh), add the test and lint tools and every
# extra the tests use (requirements/dev.txt, when it changed; installed while the CMake build
# runs), then pytest over test/.
# DDS traffic is kept on this machine and on a domain of its own, so that parallel runs and
# other ROS programs do not see each other. Extra arguments go to pytest.
# When ../shared/ros2-tools/ sits beside the repository (CI), its real `ros2` CLI, launch and
# launch_ros are installed into the venv (about 60 s the first time, alongside the CMake build
# after the dev set; a few seconds after) and the launch
# and `ros2` CLI tests must run (GRASP3_REQUIRE_ROS2_TOOLS=1); without it (a user's fresh clone)
# they skip.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
venv="$root/.venv"
kit="$root/../shared/ros2-tools"
# The venv and its wheels first; then the test tools (and the ros2-tools kit) are installed
# alongside the package's CMake build: pip is mostly one core of unpacking, the compilers use
# both, and neither touches what the other writes (the build runs the venv's rosidl
# generators, none of which the dev set or the kit changes: one constraints file).
bash "$root/scripts/bootstrap.sh" --deps-only
# mypy's cache beside pip's, outside the clone: a fresh clone's mypy test then checks only what
# changed (numpy's stubs alone take about 35 s cold); mypy checks every entry against its file
export MYPY_CACHE_DIR="${MYPY_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/grasp3/mypy}"
stamp="$venv/.grasp3-dev.sha256"
want="$({ cat requirements/dev.txt requirements/plot.txt requirements/inputs.txt \
  requirements/dask.txt requirements/constraints.txt; } | sha256sum | cut -d' ' -f1)"
alongside() {
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "test: installing requirements/dev.txt (pytest, lint, mypy; the plot, inputs, dask extras)"
    "$venv/bin/python" -m pip --disable-pip-version-check --no-input -q install \
      -c requirements/constraints.txt -r requirements/dev.txt \
      2> >(grep -v '^WARNING: Location .* is ignored: it is neither a file nor a directory' >&2)
    echo "$want" > "$stamp"
  fi
  if [ -f "$kit/install.sh" ]; then      # after the dev set: the kit adds pytest only if absent
    local started=$SECONDS
    bash "$kit/install.sh" "$venv"
    echo "test: ros2-tools from $(cd "$kit" && pwd) ready in $((SECONDS - started)) s"
  fi
}
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
alongside > "$log" 2>&1 &
helper=$!
build_status=0
bash "$root/scripts/bootstrap.sh" || build_status=$?
helper_status=0
wait "$helper" || helper_status=$?
cat "$log"
[ "$build_status" -eq 0 ] || exit "$build_status"
[ "$helper_status" -eq 0 ] || { echo "test: error: installing the test tools failed" >&2; exit 1; }
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( RANDOM % 100 + 1 ))}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export GRASP3_REQUIRE_ROS=1   # the ROS tests must run here, not skip
# as the kit's env.sh: the venv is the one ament prefix (the package's share/ is installed
# there), its bin/ first on PATH; also without the kit, for a venv that has it already
export AMENT_PREFIX_PATH="$root/.venv"
export PATH="$root/.venv/bin:$PATH"
if [ -f "$kit/install.sh" ]; then
  export GRASP3_REQUIRE_ROS2_TOOLS=1   # the launch and ros2 CLI tests must run, not skip
else
  echo "test: no ../shared/ros2-tools beside the repository: the launch and ros2 CLI tests skip"
fi
echo "test: ROS_DOMAIN_ID=$ROS_DOMAIN_ID ROS_AUTOMATIC_DISCOVERY_RANGE=$ROS_AUTOMATIC_DISCOVERY_RANGE"
status=0
# One pytest-xdist worker per core (at most 4; GRASP3_TEST_WORKERS=0 runs serially), a test file
# per worker at a time so that a module's node process is started once.
workers="${GRASP3_TEST_WORKERS:-$(nproc 2>/dev/null || echo 1)}"
[ "$workers" -gt 4 ] && workers=4
parallel=()
[ "$workers" -gt 1 ] && parallel=(-n "$workers" --dist loadfile)
"$root/.venv/bin/python" -m pytest -q "${parallel[@]}" test "$@" || status=$?
if [ "$status" -eq 5 ]; then
  echo "test: error: pytest collected no tests" >&2
fi
exit "$status"

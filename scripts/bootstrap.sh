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

# Set up everything the node and the CLI need, from nothing, idempotently:
#   1. .venv (Python 3.11) if absent;
#   2. requirements/node.txt and requirements/build.txt (pinned; ROS 2 Jazzy from PyPI) with
#      requirements/constraints.txt, only when one of them changed (scripts/test.sh adds
#      requirements/dev.txt: the test and lint tools and every extra the tests use);
#   3. an editable pip install of grasp3_core, grasp3_cli, grasp3_ros and the `grasp3` CLI
#      (setup.py, distribution grasp3-planner), when setup.py changed;
#   4. the package's CMake build (its interfaces, only the C and Python ones a Python node
#      loads; the compiled kernels grasp3_core._kernels, next to the sources for the editable
#      install; the executables, launch/, config/) installed into the venv: configured once,
#      rebuilt only what changed (Ninja and ccache when the machine has them).
# With --deps-only, steps 1 to 3 only (scripts/test.sh installs the test tools alongside step 4).
# Re-running it when nothing changed takes a few seconds.  docs/kernels.md.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
build="$root/build/cmake"
req="$root/requirements"
python="${GRASP3_PYTHON:-python3.11}"

deps_only=0
case "${1:-}" in
  --deps-only) deps_only=1 ;;
  '') ;;
  *) echo "usage: bootstrap.sh [--deps-only]" >&2; exit 2 ;;
esac

say() { echo "bootstrap: $*" >&2; }
die() { echo "bootstrap: error: $*" >&2; exit 1; }
hash_of() { { cat "$@" 2>/dev/null || true; } | sha256sum | cut -d' ' -f1; }
# pip: drop the noise of this machine's pip configuration about absent local indexes
quiet_pip() { "$vpy" -m pip --disable-pip-version-check --no-input -q "$@" \
  2> >(grep -v '^WARNING: Location .* is ignored: it is neither a file nor a directory' >&2); }

# --- tools: a fresh Debian machine has them; install them if not (root, Debian's packages)
missing=()
command -v cmake >/dev/null || missing+=(cmake)
command -v c++ >/dev/null || missing+=(g++)
command -v make >/dev/null || missing+=(make)
if [ ${#missing[@]} -gt 0 ]; then
  command -v apt-get >/dev/null || die "missing ${missing[*]} and no apt-get to install them"
  say "installing ${missing[*]}"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# --- 1. the venv
if [ ! -x "$venv/bin/python" ]; then
  command -v "$python" >/dev/null || die "$python not found (set GRASP3_PYTHON to a Python 3.11)"
  say "creating $venv"
  "$python" -m venv "$venv"
fi
vpy="$venv/bin/python"
"$vpy" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' \
  || die "$venv is not Python 3.11 (the ROS wheels are cp311); remove it and re-run"

# --- 2. pinned wheels of the node's run time and of the build, when their files changed
stamp="$venv/.grasp3-requirements.sha256"
want="$(hash_of "$req/node.txt" "$req/build.txt" "$req/constraints.txt")"
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  say "installing requirements/node.txt and requirements/build.txt"
  quiet_pip install -c "$req/constraints.txt" -r "$req/node.txt" -r "$req/build.txt"
  echo "$want" > "$stamp"
  rm -f "$venv/.grasp3-cmake.sha256"   # new wheels: configure the CMake build afresh
fi

# --- 3. editable install of the Python packages, when setup.py changed or it points elsewhere
stamp="$venv/.grasp3-editable.sha256"
want="$(hash_of "$root/setup.py" "$root/pyproject.toml" "$root/setup.cfg")-$root"
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  [ -f "$root/setup.py" ] || die "no setup.py in $root"
  say "pip install -e ."
  # Before 0.2.0 the distribution was named `grasp3`, like the egg-info rosidl installs for the
  # generated interfaces: drop that old editable install (a dist-info; rosidl's is an egg-info).
  if ls "$("$vpy" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"/grasp3-*.dist-info \
      >/dev/null 2>&1; then
    quiet_pip uninstall -y grasp3
  fi
  # the kernels are built by the CMake build below (step 4), not by pip
  GRASP3_SKIP_KERNELS=1 quiet_pip install --no-deps --no-build-isolation --use-pep517 -e "$root"
  echo "$want" > "$stamp"
fi

# the bytecode of the editable packages, written once here: the first `grasp3 plan` of a fresh
# clone then costs what a warm one does, also where PYTHONDONTWRITEBYTECODE is set (compileall
# rewrites only what changed)
"$vpy" -m compileall -q -j 0 "$root/grasp3_core" "$root/grasp3_cli" "$root/grasp3_ros" >/dev/null \
  || die "compiling the Python packages failed"
[ "$deps_only" -eq 1 ] && exit 0

# --- 4. CMake build and install into the venv
# CMake reconfigures by itself when CMakeLists.txt or a file it read changes; configure here only
# when there is no build yet, the venv's wheels changed, or these options did.
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache
                                          -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
options=("${generator[@]}" -Wno-dev
  -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_INSTALL_PREFIX="$venv"
  -DPython3_EXECUTABLE="$vpy"
  -DPython3_FIND_VIRTUALENV=ONLY
  -Dpybind11_DIR="$("$vpy" -m pybind11 --cmakedir)"
  -DGRASP3_INSTALL_PYTHON=OFF
  -DGRASP3_PYTHON_INTERFACES_ONLY=ON
  -DGRASP3_KERNELS_DESTINATION="$root/grasp3_core"
  -DBUILD_TESTING=OFF
  "${launcher[@]}")
stamp="$venv/.grasp3-cmake.sha256"
want="$(printf '%s\n' "$build" "${options[@]}" | sha256sum | cut -d' ' -f1)"
if [ ! -f "$build/CMakeCache.txt" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  say "configuring the CMake build in $build"
  rm -rf "$build"
  mkdir -p "$build"
  env CMAKE_PREFIX_PATH="$venv" AMENT_PREFIX_PATH="$venv" \
    cmake -S "$root" -B "$build" "${options[@]}" > "$build/configure.log" 2>&1 \
    || { tail -40 "$build/configure.log" >&2; die "CMake configure failed (log: $build/configure.log)"; }
  echo "$want" > "$stamp"
  rm -f "$build/.installed"
fi
env CMAKE_PREFIX_PATH="$venv" AMENT_PREFIX_PATH="$venv" \
  cmake --build "$build" -j "$(nproc)" > "$build/build.log" 2>&1 \
  || { tail -40 "$build/build.log" >&2; die "CMake build failed (log: $build/build.log)"; }
# install unless the build did nothing since the last install (Ninja says so)
if [ ! -f "$build/.installed" ] || ! grep -q '^ninja: no work to do' "$build/build.log" \
    || [ ! -f "$venv/lib/grasp3/grasp3_node" ]; then
  cmake --install "$build" > "$build/install.log" 2>&1 \
    || { tail -40 "$build/install.log" >&2; die "CMake install failed (log: $build/install.log)"; }
  touch "$build/.installed"
fi

# --- the venv as an underlay of a colcon workspace: colcon chains an AMENT_PREFIX_PATH entry
# only when it has local_setup.* files (else it warns); these put the venv on the ament and
# CMake prefix paths and its bin/ on PATH (docs/ros.md, "colcon against the venv")
text="$(sed "s|@VENV@|$venv|g" <<'SETUP'
# generated by grasp3's scripts/bootstrap.sh: this venv as an ament prefix (for colcon)
case ":${AMENT_PREFIX_PATH:-}:" in *":@VENV@:"*) ;;
  *) export AMENT_PREFIX_PATH="@VENV@${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;; esac
case ":${CMAKE_PREFIX_PATH:-}:" in *":@VENV@:"*) ;;
  *) export CMAKE_PREFIX_PATH="@VENV@${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}" ;; esac
case ":${PATH}:" in *":@VENV@/bin:"*) ;; *) export PATH="@VENV@/bin:$PATH" ;; esac
SETUP
)"
for shell in sh bash zsh; do
  file="$venv/local_setup.$shell"
  [ "$(cat "$file" 2>/dev/null)" = "$text" ] || printf '%s\n' "$text" > "$file"
done

# --- check: the generated interfaces, rclpy with an RMW, the kernels and the node executable
"$vpy" -c 'import rclpy, grasp3.msg, grasp3.srv, grasp3_core._kernels, grasp3_cli, grasp3_ros' \
  || die "the venv cannot import rclpy, grasp3 (interfaces), grasp3_core._kernels, grasp3_cli and grasp3_ros"
[ -x "$venv/lib/grasp3/grasp3_node" ] || die "$venv/lib/grasp3/grasp3_node was not installed"
say "ready ($venv)"

#!/usr/bin/env bash
# The whole test suite: set up (scripts/bootstrap.sh), then pytest over test/.
# DDS traffic is kept on this machine and on a domain of its own, so that parallel runs and
# other ROS programs do not see each other. Extra arguments go to pytest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/bootstrap.sh"
cd "$root"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( RANDOM % 100 + 1 ))}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export GRASP3_REQUIRE_ROS=1   # the ROS tests must run here, not skip
echo "test: ROS_DOMAIN_ID=$ROS_DOMAIN_ID ROS_AUTOMATIC_DISCOVERY_RANGE=$ROS_AUTOMATIC_DISCOVERY_RANGE"
status=0
"$root/.venv/bin/python" -m pytest -q test "$@" || status=$?
if [ "$status" -eq 5 ]; then
  echo "test: error: pytest collected no tests" >&2
fi
exit "$status"

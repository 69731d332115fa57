#!/usr/bin/env bash
# The newcomer's command: set everything up from nothing (scripts/bootstrap.sh), then run the
# main job: the grasp3 node on the embedded default part, planned through its service.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/bootstrap.sh"
exec "$root/.venv/lib/grasp3/grasp3_demo" "$@"

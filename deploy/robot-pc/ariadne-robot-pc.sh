#!/usr/bin/env bash
# Launch script of the robot-pc host: starts ariadne-sensor with the robot's settings.
#   deploy/robot-pc/ariadne-robot-pc.sh [ENV_FILE]   (default /etc/ariadne/ariadne.env)
# Start order does not matter: every component waits for its peers (docs/deployment.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec "$here/../ariadne-host.sh" sensor "$@"

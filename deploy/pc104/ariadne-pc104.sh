#!/usr/bin/env bash
# Launch script of the pc104 host: starts ariadne-motor with the robot's settings.
#   deploy/pc104/ariadne-pc104.sh [ENV_FILE]   (default /etc/ariadne/ariadne.env)
# Start order does not matter: every component waits for its peers (docs/deployment.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec "$here/../ariadne-host.sh" motor "$@"

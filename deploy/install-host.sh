#!/usr/bin/env bash
# Installs the systemd units of one Ariadne host, after `cmake --install build` (prefix
# /usr/local). Idempotent; never overwrites an existing /etc/ariadne/<robot>.env.
#   sudo deploy/install-host.sh robot-pc|pc104|offboard ROBOT_NAME
# Then edit /etc/ariadne/ROBOT_NAME.env (the same file on all three hosts) and start the units
# as docs/deployment.md says.
set -euo pipefail
die() { echo "install-host.sh: $*" >&2; exit 2; }
[ $# -eq 2 ] || die "usage: install-host.sh robot-pc|pc104|offboard ROBOT_NAME"
host="$1"; robot="$2"
[[ "$robot" =~ ^[A-Za-z0-9_-]+$ ]] || die "robot name '$robot' may only use letters, digits, _ and -"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
case "$host" in
  robot-pc) units=(ariadne-sensor@.service) ;;
  pc104) units=(ariadne-motor@.service) ;;
  offboard) units=(ariadne-mapper@.service ariadne-discovery-server@.service) ;;
  *) die "unknown host '$host' (robot-pc, pc104, offboard)" ;;
esac
[ "$(id -u)" -eq 0 ] || die "run as root (installs into /etc)"
[ -x /usr/local/share/ariadne/ariadne-host.sh ] ||
  die "/usr/local/share/ariadne/ariadne-host.sh is missing: run 'sudo cmake --install build' first"

id ariadne >/dev/null 2>&1 || useradd --system --no-create-home --shell /usr/sbin/nologin ariadne
install -d -m 0755 /etc/ariadne
if [ ! -f "/etc/ariadne/$robot.env" ]; then
  install -m 0644 "$here/ariadne.env.example" "/etc/ariadne/$robot.env"
  echo "install-host.sh: wrote /etc/ariadne/$robot.env: edit it (same file on every host)"
fi
install -m 0644 "$here/sysctl/60-ariadne-dds.conf" /etc/sysctl.d/60-ariadne-dds.conf
sysctl --system >/dev/null
for u in "${units[@]}"; do install -m 0644 "$here/$host/$u" "/etc/systemd/system/$u"; done
systemctl daemon-reload
echo "install-host.sh: installed ${units[*]} for robot '$robot'; next (docs/deployment.md):"
for u in "${units[@]}"; do echo "  systemctl enable --now ${u%@.service}@$robot.service"; done

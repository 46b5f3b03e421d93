#!/usr/bin/env bash
# Starts one Ariadne component on this host with the robot's DDS settings; what every host's
# launch script (deploy/<host>/) and systemd unit runs. docs/deployment.md explains each step.
#
#   ariadne-host.sh COMPONENT [ENV_FILE]
#     COMPONENT  sensor | motor | mapper | discovery-server
#     ENV_FILE   the robot's settings (default: $ARIADNE_ENV_FILE, else /etc/ariadne/ariadne.env;
#                template: deploy/ariadne.env.example). Variables already set in the environment
#                (e.g. by systemd's EnvironmentFile=) are used as they are when no file exists.
#
# ARIADNE_DISCOVERY chooses the participant profile:
#   multicast         ariadne_profiles.xml, profile $ARIADNE_DDS_PROFILE (default "default")
#   unicast           a profiles file written by make-profiles.sh from $ARIADNE_HOSTS
#   discovery-server  a profiles file written by make-profiles.sh from $ARIADNE_DISCOVERY_SERVER
# The component then reads ARIADNE_DOMAIN_ID, ARIADNE_DDS_PROFILE and ARIADNE_DDS_PROFILES_FILE.
set -euo pipefail

die() { echo "ariadne-host.sh: $*" >&2; exit 2; }
[ $# -ge 1 ] || die "usage: ariadne-host.sh sensor|motor|mapper|discovery-server [ENV_FILE]"
component="$1"
env_file="${2:-${ARIADNE_ENV_FILE:-/etc/ariadne/ariadne.env}}"
if [ -f "$env_file" ]; then
  set -a
  # shellcheck disable=SC1090
  . "$env_file"
  set +a
elif [ $# -ge 2 ]; then
  die "environment file '$env_file' does not exist"
fi

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [ -n "${ARIADNE_PREFIX:-}" ]; then prefix="$ARIADNE_PREFIX"
elif [ -d "$here/../../bin" ]; then prefix="$(cd "$here/../.." && pwd)"   # <prefix>/share/ariadne/
elif [ -d "$here/../build/bin" ]; then prefix="$(cd "$here/../build" && pwd)"  # source tree
else prefix="/usr/local"; fi
bin="$prefix/bin"
share="$prefix/share/ariadne"
[ -d "$bin" ] || die "no $bin: set ARIADNE_PREFIX to the install prefix (or the build dir)"
runtime_dir="${RUNTIME_DIRECTORY:-${XDG_RUNTIME_DIR:-/tmp}/ariadne}"
mkdir -p "$runtime_dir"

: "${ARIADNE_DOMAIN_ID:=0}"
: "${ARIADNE_DISCOVERY:=multicast}"
export ARIADNE_DOMAIN_ID

case "$ARIADNE_DISCOVERY" in
  multicast)
    export ARIADNE_DDS_PROFILES_FILE="${ARIADNE_DDS_PROFILES_FILE:-$share/dds/ariadne_profiles.xml}"
    export ARIADNE_DDS_PROFILE="${ARIADNE_DDS_PROFILE:-default}"
    ;;
  unicast)
    [ -n "${ARIADNE_HOSTS:-}" ] || die "ARIADNE_DISCOVERY=unicast needs ARIADNE_HOSTS (every host's IPv4)"
    export ARIADNE_DDS_PROFILES_FILE="$runtime_dir/profiles-unicast.xml"
    # shellcheck disable=SC2086
    "$share/dds/make-profiles.sh" unicast --out "$ARIADNE_DDS_PROFILES_FILE" $ARIADNE_HOSTS
    export ARIADNE_DDS_PROFILE=unicast
    ;;
  discovery-server)
    [ -n "${ARIADNE_DISCOVERY_SERVER:-}" ] || die "ARIADNE_DISCOVERY=discovery-server needs ARIADNE_DISCOVERY_SERVER (IP[:PORT])"
    export ARIADNE_DDS_PROFILES_FILE="$runtime_dir/profiles-discovery-client.xml"
    # shellcheck disable=SC2086
    "$share/dds/make-profiles.sh" discovery-client --out "$ARIADNE_DDS_PROFILES_FILE" $ARIADNE_DISCOVERY_SERVER
    export ARIADNE_DDS_PROFILE=discovery_client
    ;;
  *) die "ARIADNE_DISCOVERY='$ARIADNE_DISCOVERY' is not multicast, unicast or discovery-server" ;;
esac

echo "ariadne-host.sh: $component on domain $ARIADNE_DOMAIN_ID, discovery $ARIADNE_DISCOVERY," \
     "profile $ARIADNE_DDS_PROFILE of $ARIADNE_DDS_PROFILES_FILE"
# shellcheck disable=SC2086
case "$component" in
  sensor) exec "$bin/ariadne-sensor" ${ARIADNE_SENSOR_ARGS:-} ;;
  motor) exec "$bin/ariadne-motor" ${ARIADNE_MOTOR_ARGS:-} ;;
  mapper) exec "$bin/ariadne-mapper" ${ARIADNE_MAPPER_ARGS:-} ;;
  discovery-server)
    server="${ARIADNE_DISCOVERY_SERVER:?ARIADNE_DISCOVERY_SERVER=IP[:PORT] is needed}"
    server="${server%% *}"; server="${server#*@}"
    ip="${server%%:*}"; port=11811
    [[ "$server" == *:* ]] && port="${server#*:}"
    # fast-discovery-server directly: the `fastdds discovery` wrapper misreports a dying child.
    exec fast-discovery-server -i 0 -l "$ip" -p "$port"
    ;;
  *) die "unknown component '$component' (sensor, motor, mapper, discovery-server)" ;;
esac

#!/usr/bin/env bash
# Fails when anything under <repo>/common includes Fast DDS / Fast CDR headers or a type generated
# from <repo>/idl/*.idl, or when a CMake file under common/ names those libraries.
#   check_dependency_rule.sh REPO     check a checkout
#   check_dependency_rule.sh --self-test   prove the check catches each kind of violation
set -euo pipefail

check() {
  local repo=$1 status=0
  local common=$repo/common
  [ -d "$common" ] || { echo "no common/ folder under $repo" >&2; return 2; }
  local hits
  hits=$(grep -rnE '#[[:space:]]*include[[:space:]]*[<"](fastdds|fastrtps|fastcdr)/' "$common" || true)
  if [ -n "$hits" ]; then echo "Fast DDS header included under common/:"; echo "$hits"; status=1; fi
  local idl
  for idl in "$repo"/idl/*.idl; do
    [ -e "$idl" ] || continue
    local base; base=$(basename "$idl" .idl)
    hits=$(grep -rnE "#[[:space:]]*include[[:space:]]*[<\"]([^\">]*/)?${base}(PubSubTypes|TypeObject)?\.(h|hpp)[\">]" "$common" || true)
    if [ -n "$hits" ]; then echo "generated IDL type ${base} included under common/:"; echo "$hits"; status=1; fi
  done
  hits=$(grep -rnE '(fastrtps|fastcdr|fastdds|ariadne_idl|ariadne::idl)' --include=CMakeLists.txt --include='*.cmake' "$common" || true)
  if [ -n "$hits" ]; then echo "CMake under common/ names Fast DDS or the IDL target:"; echo "$hits"; status=1; fi
  return $status
}

self_test() {
  local tmp; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' RETURN
  mkdir -p "$tmp/common/x" "$tmp/idl"
  echo 'module ariadne { struct Foo { long a; }; };' > "$tmp/idl/Foo.idl"
  echo '#include "geometry/Pose2.hpp"' > "$tmp/common/x/ok.cpp"
  check "$tmp" >/dev/null || { echo "self-test: clean tree reported as broken"; return 1; }
  local bad
  for bad in '#include <fastdds/dds/domain/DomainParticipant.hpp>' '#include "fastcdr/Cdr.h"' \
             '#include "FooPubSubTypes.h"' '#include <idl/Foo.h>'; do
    echo "$bad" > "$tmp/common/x/bad.cpp"
    if check "$tmp" >/dev/null; then echo "self-test: missed '$bad'"; return 1; fi
    rm "$tmp/common/x/bad.cpp"
  done
  echo 'target_link_libraries(x PUBLIC fastrtps)' > "$tmp/common/x/CMakeLists.txt"
  if check "$tmp" >/dev/null; then echo "self-test: missed a CMake link to fastrtps"; return 1; fi
  echo "self-test passed"
}

case "${1:-}" in
  --self-test) self_test ;;
  "") echo "usage: $0 REPO | --self-test" >&2; exit 2 ;;
  *) check "$1" && echo "dependency rule holds under $1/common" ;;
esac

#!/bin/sh
# Runs a command (a DDS test) inside a fresh network namespace where only the loopback
# interface exists and is up, so that nothing it sends can leave the machine. Needs root and
# unshare(1); otherwise the command runs as is (the loopback profile still keeps Fast DDS on
# 127.0.0.1). Used by ctest as the DDS tests' CROSSCOMPILING_EMULATOR.
if [ "$(id -u)" = 0 ] && unshare -n true 2>/dev/null; then
  exec unshare -n sh -c 'ip link set lo up && exec "$@"' sh "$@"
fi
exec "$@"

#!/bin/sh
# Runs a command (a DDS test) inside a fresh network namespace where only the loopback
# interface exists and is up, so that nothing it sends can leave the machine. Needs root and
# unshare(1); otherwise the command runs as is (the loopback profile still keeps Fast DDS on
# 127.0.0.1). Used by ctest as the DDS tests' CROSSCOMPILING_EMULATOR.
if [ "$(id -u)" = 0 ] && command -v ip > /dev/null && unshare -n sh -c "ip link set lo up" 2>/dev/null; then
  exec unshare -n sh -c 'ip link set lo up && exec "$@"' sh "$@"
fi
# No namespace: a domain of its own per test process, so that tests running in parallel on the
# same loopback do not hear each other (skidloc reads ROS_DOMAIN_ID, as ROS 2 does).
ROS_DOMAIN_ID=$(( $$ % 200 + 20 ))
export ROS_DOMAIN_ID
exec "$@"

#!/usr/bin/env bash
# Start a real one-node SLURM cluster on this machine for tests/cluster/test_slurm.py.
#
# Installs Debian's slurm-wlm, slurmdbd, munge and mariadb-server (apt, as root), writes a
# one-node slurm.conf for this host, starts munged, MariaDB, slurmdbd, slurmctld and
# slurmd directly (no systemd), and waits until `sinfo` shows the node idle and `sacct`
# answers. Accounting is on, as on a real site: Snakemake's SLURM executor and submitit
# both follow their jobs with `sacct`. Idempotent: a cluster already up is left as it is.
#
# Needs root and Debian's package archive. On any failure it writes the reason to
# $AWJPIPE_SLURM_STATUS (default /tmp/awjpipe-slurm.status) and exits non-zero; the
# test then skips with that reason.
set -uo pipefail

STATUS=${AWJPIPE_SLURM_STATUS:-/tmp/awjpipe-slurm.status}
STATE=${AWJPIPE_SLURM_STATE:-/var/lib/awjpipe-slurm}
PACKAGES="slurm-wlm slurmdbd munge mariadb-server"

fail() { echo "SLURM not started: $*" | tee "$STATUS" >&2; exit 1; }
ready() { sinfo -h -N -o '%T' 2>/dev/null | grep -qx idle && sacct -n -X >/dev/null 2>&1; }
last_lines() { tail -n 3 "$1" 2>/dev/null | tr '\n' ' '; }

if command -v sinfo >/dev/null && ready; then
    echo "ready $(sinfo -h -N -o '%N %T %c CPUs')" | tee "$STATUS"; exit 0
fi
[ "$(id -u)" = 0 ] || fail "needs root to install and start slurmd (running as $(id -un))"

if ! command -v slurmd >/dev/null || ! command -v slurmdbd >/dev/null \
        || ! command -v mariadbd >/dev/null; then
    command -v apt-get >/dev/null || fail "no apt-get: install $PACKAGES by hand"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get update -qq && apt-get install -y -qq $PACKAGES; } >/tmp/awjpipe-slurm-apt.log 2>&1 \
        || fail "apt-get install $PACKAGES failed: $(last_lines /tmp/awjpipe-slurm-apt.log)"
fi

HOST=$(hostname -s)
# Two job slots per core: the test DAG's jobs are seconds of Snakemake start-up around
# runs of a second or two, so one slot per core left the cores half idle while both test
# workers waited on the queue. Real sites give a node its real CPUs.
CPUS=$((2 * $(nproc)))
MEM_MB=$(awk '/MemTotal/ {print int($2 / 1024) - 512}' /proc/meminfo)
mkdir -p "$STATE"/{ctld,slurmd} /etc/slurm /run/munge /var/log/munge /var/lib/munge /run/mysqld

# munge: one key, shared by the controller and the node (the same machine)
[ -s /etc/munge/munge.key ] || mungekey --create --keyfile=/etc/munge/munge.key 2>/dev/null \
    || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
chown -R munge:munge /etc/munge /run/munge /var/log/munge /var/lib/munge
chmod 0400 /etc/munge/munge.key
pgrep -x munged >/dev/null || runuser -u munge -- munged || fail "munged did not start"
munge -n | unmunge >/dev/null 2>&1 || fail "munge cannot encode and decode a credential"

# accounting: MariaDB on its local socket only, slurmdbd in front of it
chown mysql:mysql /run/mysqld
[ -d /var/lib/mysql/mysql ] || mariadb-install-db --user=mysql >/dev/null 2>&1 \
    || fail "mariadb-install-db failed"
if ! mariadb -e 'select 1' >/dev/null 2>&1; then
    (runuser -u mysql -- mariadbd --datadir=/var/lib/mysql --socket=/run/mysqld/mysqld.sock \
        --skip-networking >"$STATE/mariadb.log" 2>&1 &)
    for _ in $(seq 30); do mariadb -e 'select 1' >/dev/null 2>&1 && break; sleep 1; done
fi
mariadb -e "CREATE USER IF NOT EXISTS 'slurm'@'localhost' IDENTIFIED BY 'awjpipe';
            GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost';" 2>/dev/null \
    || fail "MariaDB did not start: $(last_lines "$STATE/mariadb.log")"
cat >/etc/slurm/slurmdbd.conf <<CONF
AuthType=auth/munge
DbdHost=localhost
SlurmUser=root
StorageType=accounting_storage/mysql
StorageHost=localhost
StorageUser=slurm
StoragePass=awjpipe
StorageLoc=slurm_acct_db
LogFile=$STATE/slurmdbd.log
PidFile=$STATE/slurmdbd.pid
CONF
chmod 600 /etc/slurm/slurmdbd.conf
pgrep -x slurmdbd >/dev/null || slurmdbd || fail "slurmdbd did not start: $(last_lines "$STATE/slurmdbd.log")"
for _ in $(seq 30); do sacctmgr -n list cluster >/dev/null 2>&1 && break; sleep 1; done
sacctmgr -i add cluster awjpipe >/dev/null 2>&1   # says "already exists" on a second start

# proctrack/linuxproc and task/none: no cgroups needed inside a container. DefMemPerCPU:
# a job that names no memory takes 2 GB per CPU, not the whole node.
cat >/etc/slurm/slurm.conf <<CONF
ClusterName=awjpipe
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/slurmd
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=2000
ReturnToService=2
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
JobAcctGatherType=jobacct_gather/linux
AccountingStoreFlags=job_comment
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2
# the node's CPUs as configured above, not as slurmd counts them
SlurmdParameters=config_overrides
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=local Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF

pgrep -x slurmctld >/dev/null || slurmctld || fail "slurmctld did not start: $(last_lines "$STATE/slurmctld.log")"
pgrep -x slurmd >/dev/null || slurmd || fail "slurmd did not start: $(last_lines "$STATE/slurmd.log")"

for _ in $(seq 60); do
    if ready; then
        srun -N1 -t 1 hostname >/dev/null 2>&1 || fail "srun hostname failed on an idle node"
        echo "ready $(sinfo -h -N -o '%N %T %c CPUs')" | tee "$STATUS"; exit 0
    fi
    sleep 1
done
fail "node not idle or sacct silent after 60 s: $(sinfo -h -N -o '%N %T %E' 2>&1) $(last_lines "$STATE/slurmd.log")"

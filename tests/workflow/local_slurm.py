"""A real single-node SLURM on localhost for the cluster test: munged, slurmctld and slurmd
from Debian's slurm-wlm, configured in a temporary folder, started, and stopped after.

slurmd runs "configless" (it fetches slurm.conf from slurmctld and caches it where the
client commands look, /run/slurm/conf), because the executor plugin clears every SLURM_*
variable, SLURM_CONF included, inside the jobs it submits. munged listens on its default
socket, which configless slurmd expects, with a key made here; one already running (a
machine with SLURM set up) is used as it is. Accounting is off: job states come from squeue,
and finished jobs stay listed for MinJobAge seconds.

One such cluster runs on a machine at a time, the others waiting on :data:`LOCK_FILE`:
configless slurmd's config cache is the machine's, so the client commands in the jobs of a
second cluster would reach the first's controller (two test sessions at once failed so, with
"srun: error: Unable to confirm allocation for job 1: Invalid job id specified").
"""

import contextlib
import fcntl
import os
import socket
import subprocess
import time
from pathlib import Path

MUNGE_SOCKET = Path("/run/munge/munge.socket.2")
LOCK_FILE = Path("/tmp/leishsim-local-slurm.lock")
CONFIG = """\
ClusterName=leishsim
SlurmctldHost=localhost(127.0.0.1)
SlurmctldParameters=enable_configless
SlurmctldPort={controller_port}
SlurmdPort={node_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/slurmctld.pid
SlurmdPidFile={root}/slurmd.pid
SlurmctldLogFile={root}/slurmctld.log
SlurmdLogFile={root}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory_mb} State=UNKNOWN
PartitionName={partition} Nodes=localhost Default=YES MaxTime=INFINITE State=UP
"""
PARTITION = "local"


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def wait_for(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.5)
    raise TimeoutError(f"local SLURM: {what} not ready within {timeout} s")


def node_idle(environment):
    state = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True, env=environment)
    return state.returncode == 0 and state.stdout.strip() == "idle"


@contextlib.contextmanager
def local_slurm(root, *, cpus=2, memory_mb=4000):
    """Start the cluster under ``root`` (a Path); yields the environment (with SLURM_CONF)
    for submitting to it. Its partition is :data:`PARTITION`."""
    with open(LOCK_FILE, "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        with _cluster(Path(root), cpus, memory_mb) as environment:
            yield environment


@contextlib.contextmanager
def _cluster(root, cpus, memory_mb):
    for folder in ("state", "spool", "munge"):
        (root / folder).mkdir(parents=True, exist_ok=True)
    started = []
    environment = {**os.environ, "SLURM_CONF": str(root / "slurm.conf")}
    try:
        if not MUNGE_SOCKET.exists():
            key = root / "munge" / "munge.key"
            key.write_bytes(os.urandom(1024))
            key.chmod(0o600)
            MUNGE_SOCKET.parent.mkdir(parents=True, exist_ok=True)
            subprocess.run(["munged", "--force", f"--key-file={key}", f"--pid-file={root}/munge/munged.pid",
                            f"--log-file={root}/munge/munged.log", f"--seed-file={root}/munge/seed"], check=True)
            started.append(("munged", root / "munge" / "munged.pid"))
        controller_port = free_port()
        (root / "slurm.conf").write_text(CONFIG.format(root=root, cpus=cpus, memory_mb=memory_mb, partition=PARTITION,
                                                       controller_port=controller_port, node_port=free_port()))
        subprocess.run(["slurmctld", "-f", str(root / "slurm.conf")], check=True, env=environment)
        started.append(("slurmctld", root / "slurmctld.pid"))
        subprocess.run(["slurmd", "--conf-server", f"127.0.0.1:{controller_port}", "-N", "localhost"], check=True,
                       env=environment)
        started.append(("slurmd", root / "slurmd.pid"))
        wait_for(lambda: node_idle(environment), 60, "the node")
        yield environment
    finally:
        for name, pid_file in reversed(started):
            stop(name, pid_file)
        with contextlib.suppress(FileNotFoundError):
            Path("/run/slurm/conf").unlink()  # configless slurmd's link to its config cache


def stop(name, pid_file, timeout=30):
    """Stop a daemon by the process id in its pid file: SIGTERM, then wait for it to exit."""
    with contextlib.suppress(FileNotFoundError, ValueError, ProcessLookupError):
        pid = int(Path(pid_file).read_text().split()[0])
        os.kill(pid, 15)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            os.kill(pid, 0)  # raises ProcessLookupError once it has exited
            time.sleep(0.2)
        raise TimeoutError(f"local SLURM: {name} (pid {pid}) did not stop")

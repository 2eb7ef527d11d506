//! A sweep on a real single-node Slurm (slurm-wlm and munge from Debian, installed by
//! `tools/setup`): the test writes its own munge key and slurm.conf in a temp folder, starts
//! munged, slurmctld and slurmd on this machine, submits a 2-task array of `flowsim eval`
//! shards with `sbatch --wait`, merges them with `flowsim report`, and checks the merge against
//! an unsharded run. The daemons it started are stopped on every path out (`Drop`).
use crate::common::{self, root};

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const DAEMONS: [&str; 5] = ["munged", "slurmctld", "slurmd", "sbatch", "scontrol"];

fn find(bin: &str) -> PathBuf {
    ["/usr/sbin", "/usr/bin", "/sbin", "/bin"]
        .iter()
        .map(|d| Path::new(d).join(bin))
        .find(|p| p.exists())
        .unwrap_or_else(|| {
            panic!("{bin} is not installed: run tools/setup (it installs slurm-wlm and munge)")
        })
}

/// A port nobody listens on now.
fn free_port() -> u16 {
    std::net::TcpListener::bind("0.0.0.0:0")
        .and_then(|l| l.local_addr())
        .expect("bind a free port")
        .port()
}

fn run(cmd: &mut Command) -> String {
    let o = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        o.status.success(),
        "{cmd:?}: {}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// munged, slurmctld and slurmd of one temp folder; dropping it stops them.
struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
}

impl Cluster {
    fn start(dir: &Path) -> Cluster {
        let munge = dir.join("munge");
        std::fs::create_dir_all(&munge).expect("mkdir munge");
        for d in ["state", "spool"] {
            std::fs::create_dir_all(dir.join(d)).expect("mkdir");
        }
        use std::os::unix::fs::PermissionsExt;
        let key = munge.join("munge.key");
        let mut bytes = vec![0u8; 1024];
        std::io::Read::read_exact(
            &mut std::fs::File::open("/dev/urandom").expect("/dev/urandom"),
            &mut bytes,
        )
        .expect("random munge key");
        std::fs::write(&key, bytes).expect("munge key");
        std::fs::set_permissions(&key, std::fs::Permissions::from_mode(0o400)).expect("chmod key");
        std::fs::set_permissions(&munge, std::fs::Permissions::from_mode(0o711)).expect("chmod");
        let socket = munge.join("munge.socket");
        let cluster = Cluster {
            dir: dir.to_path_buf(),
            conf: dir.join("slurm.conf"),
        };
        // --force: munged refuses a socket under /tmp otherwise (it cannot tell who else may
        // write there); the key and the socket's folder are this test's own.
        run(Command::new(find("munged"))
            .arg("--force")
            .arg(format!("--key-file={}", key.display()))
            .arg(format!("--socket={}", socket.display()))
            .arg(format!("--log-file={}", munge.join("munged.log").display()))
            .arg(format!("--pid-file={}", munge.join("munged.pid").display()))
            .arg(format!(
                "--seed-file={}",
                munge.join("munged.seed").display()
            )));
        let host = run(Command::new("hostname").arg("-s")).trim().to_owned();
        let user = run(Command::new("id").arg("-un")).trim().to_owned();
        let d = dir.display();
        let conf = format!(
            "ClusterName=flowsimtest\n\
             SlurmctldHost={host}\n\
             SlurmctldPort={ctld}\n\
             SlurmdPort={slurmd}\n\
             SlurmUser={user}\n\
             SlurmdUser={user}\n\
             AuthType=auth/munge\n\
             CredType=cred/munge\n\
             AuthInfo=socket={sock}\n\
             StateSaveLocation={d}/state\n\
             SlurmdSpoolDir={d}/spool\n\
             SlurmctldPidFile={d}/slurmctld.pid\n\
             SlurmdPidFile={d}/slurmd.pid\n\
             SlurmctldLogFile={d}/slurmctld.log\n\
             SlurmdLogFile={d}/slurmd.log\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             JobCompType=jobcomp/none\n\
             SchedulerType=sched/builtin\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             ReturnToService=2\n\
             MpiDefault=none\n\
             NodeName={host} CPUs={cpus} State=UNKNOWN\n\
             PartitionName=flowsim Nodes={host} Default=YES MaxTime=INFINITE State=UP\n",
            ctld = free_port(),
            slurmd = free_port(),
            sock = socket.display(),
            cpus = std::thread::available_parallelism().map_or(1, |n| n.get()),
        );
        std::fs::write(&cluster.conf, conf).expect("slurm.conf");
        run(Command::new(find("slurmctld"))
            .arg("-f")
            .arg(&cluster.conf)
            .arg("-i"));
        run(Command::new(find("slurmd")).arg("-f").arg(&cluster.conf));
        // The node registers within a few seconds.
        let deadline = Instant::now() + Duration::from_secs(60);
        loop {
            let o = cluster.cmd("sinfo").args(["-h", "-o", "%T"]).output();
            let state = o.map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned());
            if matches!(state.as_deref(), Ok("idle")) {
                break;
            }
            assert!(
                Instant::now() < deadline,
                "the Slurm node did not come up (sinfo: {state:?}); see {}",
                dir.join("slurmd.log").display()
            );
            std::thread::sleep(Duration::from_millis(300));
        }
        cluster
    }

    fn cmd(&self, bin: &str) -> Command {
        let mut c = Command::new(find(bin));
        c.env("SLURM_CONF", &self.conf);
        c
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = self
            .cmd("scontrol")
            .arg("shutdown")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status();
        // scontrol shutdown stops slurmctld and slurmd; munged by its pid.
        let pid_files = [
            self.dir.join("munge/munged.pid"),
            self.dir.join("slurmctld.pid"),
            self.dir.join("slurmd.pid"),
        ];
        std::thread::sleep(Duration::from_millis(500));
        for p in pid_files {
            if let Some(pid) = std::fs::read_to_string(&p)
                .ok()
                .and_then(|s| s.trim().parse::<i32>().ok())
            {
                let _ = Command::new("kill")
                    .arg(pid.to_string())
                    .stderr(Stdio::null())
                    .status();
            }
        }
    }
}

#[test]
fn a_slurm_array_of_eval_shards_merges_into_the_unsharded_run() {
    for bin in DAEMONS {
        find(bin);
    }
    let tmp = tempfile::tempdir().expect("tempdir");
    let cluster = Cluster::start(&tmp.path().join("slurm"));
    let flowsim = env!("CARGO_BIN_EXE_flowsim");
    let only = "--split id --scenario parma_street_01 --driver expert --jobs 1";
    let out = tmp.path().join("sweep");
    // docs/sweeps.md's array job, cut to one scenario: each task is one shard (`flowsim eval` reads
    // SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT) into a folder of its own.
    let script = tmp.path().join("eval.sbatch");
    std::fs::write(
        &script,
        format!(
            "#!/bin/bash\n#SBATCH --array=0-1\n#SBATCH --cpus-per-task=1\n\
             exec {flowsim} eval {only} --out {}/shard-$SLURM_ARRAY_TASK_ID\n",
            out.display()
        ),
    )
    .expect("script");
    let o = cluster
        .cmd("sbatch")
        .arg("--wait")
        .arg(format!("--output={}/task-%a.log", tmp.path().display()))
        .arg(format!("--chdir={}", root().display()))
        .arg(&script)
        .output()
        .expect("sbatch");
    let logs: String = (0..2)
        .map(|i| {
            std::fs::read_to_string(tmp.path().join(format!("task-{i}.log"))).unwrap_or_default()
        })
        .collect();
    assert!(
        o.status.success(),
        "sbatch --wait: {}\n{logs}",
        String::from_utf8_lossy(&o.stderr)
    );
    let whole = tmp.path().join("whole");
    let o = Command::new(flowsim)
        .args(["eval"])
        .args(only.split(' '))
        .arg("--out")
        .arg(&whole)
        .current_dir(root())
        .output()
        .expect("eval");
    common::assert_success(&o);
    let report = |dirs: &[PathBuf]| {
        let o = Command::new(flowsim)
            .arg("report")
            .args(dirs)
            .arg("--json")
            .output()
            .expect("report");
        common::assert_success(&o);
        let mut v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("report json");
        v.as_object_mut().expect("object").remove("dirs");
        v
    };
    let shards = [out.join("shard-0"), out.join("shard-1")];
    let merged = report(&shards);
    // Each task ran half of the episodes: neither shard alone is the whole.
    for s in &shards {
        let n = std::fs::read_to_string(s.join("episodes.jsonl"))
            .expect("shard jsonl")
            .lines()
            .count();
        assert!((1..10).contains(&n), "{}: {n} episodes", s.display());
    }
    assert_eq!(merged["episodes"], 10);
    assert_eq!(merged, report(&[whole]));
    drop(cluster);
}

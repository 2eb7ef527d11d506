//! Worker processes. libsumo runs one simulation per process, so collection and evaluation run J
//! copies of the binary. A worker reports one JSON document per line on its stdout; the
//! coordinator closing a worker's stdin asks it to finish what it holds and stop (the worker
//! watches for that with [`stop_on_stdin_close`]).
use std::ffi::OsString;
use std::io::BufRead;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, channel};

#[derive(Debug, thiserror::Error)]
#[error("worker {worker}: {cause}")]
pub struct PoolError {
    pub worker: usize,
    pub cause: String,
}

/// What the coordinator hears from its workers.
#[derive(Debug)]
pub enum Event<R> {
    Report {
        worker: usize,
        report: R,
    },
    /// A line that is not a report.
    BadReport {
        worker: usize,
        line: String,
    },
    /// A worker is gone: its exit status and the last line it wrote on stderr.
    Exited {
        worker: usize,
        status: ExitStatus,
        last_stderr: String,
    },
}

enum Msg<R> {
    Report(usize, R),
    Bad(usize, String),
    Closed(usize, String),
}

/// J running workers.
#[derive(Debug)]
pub struct Pool<R> {
    children: Vec<Child>,
    rx: Receiver<Msg<R>>,
    tx: std::sync::mpsc::Sender<Msg<R>>,
    exe: std::path::PathBuf,
    running: usize,
    /// Set once the coordinator asked its workers to stop: no worker is started after it.
    stopping: bool,
}

/// What the coordinator does after a worker died by a signal (SUMO crashing inside libsumo).
#[derive(Debug)]
pub enum AfterCrash {
    /// The crash is recorded: a fresh worker with these arguments takes the dead one's place.
    Respawn(Vec<OsString>),
    /// The crash is recorded and the dead worker had nothing left to do.
    Retire,
    /// The worker held no episode: a failure like any other.
    Fail,
}

impl<R: serde::de::DeserializeOwned + Send + 'static> Pool<R> {
    /// Starts `jobs` copies of `exe`, worker w with `args(w)`.
    pub fn spawn(
        exe: &Path,
        jobs: usize,
        args: impl Fn(usize) -> Vec<OsString>,
    ) -> Result<Self, PoolError> {
        let (tx, rx) = channel();
        let mut children = Vec::new();
        for w in 0..jobs {
            children.push(Self::start(exe, w, args(w), &tx)?);
        }
        Ok(Self {
            running: children.len(),
            children,
            rx,
            tx,
            exe: exe.to_owned(),
            stopping: false,
        })
    }

    fn start(
        exe: &Path,
        w: usize,
        args: Vec<OsString>,
        tx: &std::sync::mpsc::Sender<Msg<R>>,
    ) -> Result<Child, PoolError> {
        let mut cmd = Command::new(exe);
        die_with_parent(&mut cmd);
        let mut child = cmd
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| PoolError {
                worker: w,
                cause: format!("cannot start {}: {e}", exe.display()),
            })?;
        let stdout = child.stdout.take().expect("piped");
        let stderr = child.stderr.take().expect("piped");
        let tx = tx.clone();
        std::thread::spawn(move || {
            for line in std::io::BufReader::new(stdout)
                .lines()
                .map_while(Result::ok)
            {
                let _ = tx.send(match serde_json::from_str(&line) {
                    Ok(r) => Msg::Report(w, r),
                    Err(_) => Msg::Bad(w, line),
                });
            }
            let mut err = String::new();
            let _ = std::io::Read::read_to_string(&mut std::io::BufReader::new(stderr), &mut err);
            let _ = tx.send(Msg::Closed(w, err));
        });
        Ok(child)
    }

    /// Starts a fresh worker in slot `w`, whose last one has exited (a crashed worker's
    /// successor), with `args`; none once the pool is stopping.
    pub fn respawn(&mut self, w: usize, args: Vec<OsString>) -> Result<(), PoolError> {
        if self.stopping {
            return Ok(());
        }
        let child = Self::start(&self.exe, w, args, &self.tx)?;
        self.children[w] = child;
        self.running += 1;
        Ok(())
    }

    /// The next event; `None` once every worker has exited.
    pub fn next_event(&mut self) -> Option<Event<R>> {
        if self.running == 0 {
            return None;
        }
        match self.rx.recv().ok()? {
            Msg::Report(worker, report) => Some(Event::Report { worker, report }),
            Msg::Bad(worker, line) => Some(Event::BadReport { worker, line }),
            Msg::Closed(worker, stderr) => {
                self.running -= 1;
                let status = self.children[worker].wait().ok()?;
                let last_stderr = stderr
                    .lines()
                    .rev()
                    .find(|l| !l.trim().is_empty())
                    .unwrap_or("no message")
                    .to_owned();
                Some(Event::Exited {
                    worker,
                    status,
                    last_stderr,
                })
            }
        }
    }

    /// Runs the pool to its end, surviving workers that die by a signal: `on_report` hears
    /// each report (with its worker) and returns whether the workers should stop; `on_crash`
    /// hears a worker's death by `signal` and says what follows. A bad report, a worker that
    /// exits with any other failure, or an error from either callback stops them all; the first
    /// such failure is the result, once every worker is gone.
    pub fn drive_surviving<E: From<PoolError>>(
        &mut self,
        mut on_report: impl FnMut(usize, R) -> Result<bool, E>,
        mut on_crash: impl FnMut(usize, i32) -> Result<AfterCrash, E>,
    ) -> Result<(), E> {
        use std::os::unix::process::ExitStatusExt;
        let mut failure: Option<E> = None;
        while let Some(event) = self.next_event() {
            let failed = match event {
                Event::Report { worker, report } => match on_report(worker, report) {
                    Ok(stop) => {
                        if stop {
                            self.stop();
                        }
                        None
                    }
                    Err(e) => Some(e),
                },
                Event::BadReport { worker, line } => Some(E::from(PoolError {
                    worker,
                    cause: format!("bad report {line:?}"),
                })),
                Event::Exited {
                    worker,
                    status,
                    last_stderr,
                } => {
                    let fail = || {
                        E::from(PoolError {
                            worker,
                            cause: format!("{status}: {last_stderr}"),
                        })
                    };
                    match status.signal() {
                        _ if status.success() => None,
                        Some(signal) if failure.is_none() => match on_crash(worker, signal) {
                            Ok(AfterCrash::Respawn(args)) => {
                                self.respawn(worker, args).err().map(E::from)
                            }
                            Ok(AfterCrash::Retire) => None,
                            Ok(AfterCrash::Fail) => Some(fail()),
                            Err(e) => Some(e),
                        },
                        _ => Some(fail()),
                    }
                }
            };
            if let Some(f) = failed {
                self.stop();
                failure.get_or_insert(f);
            }
        }
        failure.map_or(Ok(()), Err)
    }

    /// Asks every worker to stop (closes their stdin).
    pub fn stop(&mut self) {
        self.stopping = true;
        for c in &mut self.children {
            drop(c.stdin.take());
        }
    }
}

impl<R> Drop for Pool<R> {
    fn drop(&mut self) {
        for c in &mut self.children {
            drop(c.stdin.take());
            let _ = c.wait();
        }
    }
}

/// Makes the process `cmd` starts die by SIGKILL when the thread that starts it ends, so that
/// a coordinator killed with SIGKILL leaves no worker running, and writing, behind it (closing
/// stdin only asks a worker to stop after its episode).
// The crate denies unsafe code; pre_exec is the one way to set the child's death signal before it
// runs, and the closure does nothing but two syscalls.
#[allow(unsafe_code)]
pub fn die_with_parent(cmd: &mut Command) {
    use std::os::unix::process::CommandExt;
    let parent = std::process::id() as libc::pid_t;
    // SAFETY: prctl, getppid and raise are async-signal-safe, and the closure allocates nothing.
    unsafe {
        cmd.pre_exec(move || {
            if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            // The parent may have died before the prctl: then no signal would come.
            if libc::getppid() != parent {
                libc::raise(libc::SIGKILL);
            }
            Ok(())
        });
    }
}

/// Worker w's arguments: `SUBCOMMAND --worker w --jobs J --out OUT` and `extra`.
pub fn worker_args(
    subcommand: &str,
    w: usize,
    jobs: usize,
    out: &Path,
    extra: &[String],
) -> Vec<OsString> {
    let mut a: Vec<OsString> = [
        subcommand,
        "--worker",
        &w.to_string(),
        "--jobs",
        &jobs.to_string(),
    ]
    .iter()
    .map(Into::into)
    .collect();
    a.extend(extra.iter().map(Into::into));
    a.push("--out".into());
    a.push(out.as_os_str().to_owned());
    a
}

/// The worker's side: a flag that is set once the coordinator closes this process's stdin.
pub fn stop_on_stdin_close() -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    std::thread::spawn(move || {
        let mut sink = String::new();
        let _ = std::io::stdin().read_line(&mut sink);
        flag.store(true, Ordering::SeqCst);
    });
    stop
}

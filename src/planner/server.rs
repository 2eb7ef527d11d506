//! `eval --planner-server`: one process holds the model and plans for every SUMO worker, in
//! batches. libsumo allows one simulation per process, so without a server J workers hold J
//! copies of the model and each plans one raster at a time (on a GPU: J small launches that
//! queue behind each other). With it, each worker renders its raster, sends it over a Unix socket
//! and waits for the plan.
//!
//! The model's only input is the raster (the ego's speed is drawn into it), so a request carries
//! the raster, the solver and the NFE, and nothing else.
//!
//! The server closes a batch when every connected worker has a request waiting, or `wait` after
//! its first request arrived (a worker loading a scenario must not stall the others), and plans
//! each (solver, NFE) group in one call. A row of a batch plans the same bits as it would alone
//! ([`FlowModel::plan_batch`](crate::model::FlowModel::plan_batch), tested), so the server
//! changes no episode, only how long a sweep takes.
//!
//! Wire format, little-endian: a frame is a 4-byte tag, a u32 payload length and the payload.
//! `FSPH` (hello): the worker's model weights' SHA-256, hex; the server answers `FSPA` with
//! status 0, or 1 and why (other weights: the worker and the server would plan differently).
//! `FSPQ` (ask): solver (u8), NFE (u32), the raster; the answer `FSPA` is status 0 and
//! (a m/s^2, kappa 1/m) as f64 pairs, or status 1 and the cause.
use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::os::unix::net::{UnixListener, UnixStream};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, channel, sync_channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::model::{LoadedModel, Solver, TimeShifts};

#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    #[error("planner server {socket}: {cause}", socket = socket.display())]
    Io { socket: PathBuf, cause: String },
    #[error("planner server: {0}")]
    Refused(String),
    #[error("planner server: {0}")]
    Start(String),
}

const HELLO: [u8; 4] = *b"FSPH";
const ASK: [u8; 4] = *b"FSPQ";
const ANSWER: [u8; 4] = *b"FSPA";
/// A frame larger than this is not a planner frame (the paper preset's raster is 2.4 MB).
const MAX_FRAME_BYTES: usize = 64 << 20;

fn write_frame(w: &mut impl Write, tag: [u8; 4], payload: &[u8]) -> std::io::Result<()> {
    let mut head = [0u8; 8];
    head[..4].copy_from_slice(&tag);
    head[4..].copy_from_slice(&(payload.len() as u32).to_le_bytes());
    w.write_all(&head)?;
    w.write_all(payload)?;
    w.flush()
}

/// The next frame's payload; `Ok(None)` at a clean end of stream.
fn read_frame(r: &mut impl Read, tag: [u8; 4]) -> std::io::Result<Option<Vec<u8>>> {
    let mut head = [0u8; 8];
    match r.read_exact(&mut head) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => return Ok(None),
        Err(e) => return Err(e),
    }
    let bad = |m: String| std::io::Error::new(std::io::ErrorKind::InvalidData, m);
    if head[..4] != tag {
        return Err(bad(format!(
            "expected a {:?} frame, got tag {:?}",
            String::from_utf8_lossy(&tag),
            String::from_utf8_lossy(&head[..4])
        )));
    }
    let len = u32::from_le_bytes([head[4], head[5], head[6], head[7]]) as usize;
    if len > MAX_FRAME_BYTES {
        return Err(bad(format!("a frame of {len} bytes")));
    }
    let mut payload = vec![0u8; len];
    r.read_exact(&mut payload)?;
    Ok(Some(payload))
}

fn answer_ok(plan: &[(f64, f64)]) -> Vec<u8> {
    let mut out = Vec::with_capacity(1 + 16 * plan.len());
    out.push(0);
    for (a, k) in plan {
        out.extend(a.to_le_bytes());
        out.extend(k.to_le_bytes());
    }
    out
}

fn answer_err(cause: &str) -> Vec<u8> {
    let mut out = vec![1];
    out.extend(cause.as_bytes());
    out
}

/// The answer's plan, or the server's cause.
fn parse_answer(payload: &[u8]) -> Result<Vec<(f64, f64)>, String> {
    match payload.split_first() {
        Some((0, rest)) if rest.len().is_multiple_of(16) => Ok(rest
            .chunks_exact(16)
            .map(|c| {
                let f = |b: &[u8]| f64::from_le_bytes(b.try_into().expect("8 bytes"));
                (f(&c[..8]), f(&c[8..]))
            })
            .collect()),
        Some((1, cause)) => Err(String::from_utf8_lossy(cause).into_owned()),
        _ => Err(format!("a malformed answer of {} bytes", payload.len())),
    }
}

/// One request: what the worker asks for.
#[derive(Debug)]
struct Ask {
    solver: Solver,
    nfe: usize,
    raster: Vec<u8>,
}

fn parse_ask(payload: &[u8]) -> Result<Ask, String> {
    if payload.len() < 5 {
        return Err(format!("a request of {} bytes", payload.len()));
    }
    let solver = match payload[0] {
        0 => Solver::Euler,
        1 => Solver::Heun,
        2 => Solver::Rk4,
        s => return Err(format!("solver code {s}")),
    };
    let nfe = u32::from_le_bytes(payload[1..5].try_into().expect("4 bytes")) as usize;
    Ok(Ask {
        solver,
        nfe,
        raster: payload[5..].to_vec(),
    })
}

fn solver_code(s: Solver) -> u8 {
    match s {
        Solver::Euler => 0,
        Solver::Heun => 1,
        Solver::Rk4 => 2,
    }
}

enum Msg {
    Joined(u64, UnixStream),
    Ask(u64, Ask),
    Left(u64),
    Shutdown,
}

/// What the server did, for the sweep's log.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct ServerStats {
    pub workers: u64,
    pub plans: u64,
    pub batches: u64,
    pub largest_batch: usize,
    /// Wall-clock seconds inside the model.
    pub plan_secs: f64,
}

impl ServerStats {
    pub fn mean_batch(&self) -> f64 {
        if self.batches == 0 {
            0.0
        } else {
            self.plans as f64 / self.batches as f64
        }
    }
}

/// A running server: its socket, its threads. [`finish`](Self::finish) stops it.
#[derive(Debug)]
pub struct PlannerServer {
    socket: PathBuf,
    /// Holds the socket's folder: a Unix socket path must be short, so it lives under the
    /// system's temporary folder, not under the evaluation's output.
    _dir: tempfile::TempDir,
    tx: Sender<Msg>,
    batcher: Option<JoinHandle<ServerStats>>,
    acceptor: Option<JoinHandle<()>>,
    stopping: std::sync::Arc<std::sync::atomic::AtomicBool>,
}

impl std::fmt::Debug for Msg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Msg::Joined(id, _) => write!(f, "Joined({id})"),
            Msg::Ask(id, a) => write!(f, "Ask({id}, {:?}, {})", a.solver, a.nfe),
            Msg::Left(id) => write!(f, "Left({id})"),
            Msg::Shutdown => write!(f, "Shutdown"),
        }
    }
}

impl PlannerServer {
    /// Loads the model in `model_dir` on `device` and listens. A batch closes when every
    /// connected worker waits, or `wait` after its first request.
    pub fn start(
        model_dir: &Path,
        device: tch::Device,
        bf16: bool,
        inference: crate::model::InferencePath,
        wait: Duration,
    ) -> Result<Self, ServerError> {
        let dir = tempfile::Builder::new()
            .prefix("flowsim-planner-")
            .tempdir()
            .map_err(|e| ServerError::Start(format!("a folder for the socket: {e}")))?;
        let socket = dir.path().join("planner.sock");
        let listener = UnixListener::bind(&socket).map_err(|e| ServerError::Io {
            socket: socket.clone(),
            cause: e.to_string(),
        })?;
        let (tx, rx) = channel::<Msg>();
        // The model loads on the batcher's thread, which owns it; the load's outcome (and the
        // weights' hash that workers must match) comes back before anyone connects.
        let (loaded_tx, loaded_rx) = sync_channel::<Result<String, String>>(1);
        let model_dir = model_dir.to_owned();
        let batcher = std::thread::Builder::new()
            .name("planner-batcher".to_owned())
            .spawn(move || {
                crate::model::prepare_inference(device);
                let model = match LoadedModel::load(&model_dir, device) {
                    Ok(mut m) => {
                        if bf16 {
                            m.to_bf16();
                        }
                        let _ = loaded_tx.send(Ok(m.weights_sha256.clone()));
                        m
                    }
                    Err(e) => {
                        let _ = loaded_tx.send(Err(format!("{}: {e}", model_dir.display())));
                        return ServerStats::default();
                    }
                };
                serve(&model, device, inference, wait, &rx)
            })
            .map_err(|e| ServerError::Start(e.to_string()))?;
        let sha = match loaded_rx.recv() {
            Ok(Ok(sha)) => sha,
            Ok(Err(e)) => return Err(ServerError::Start(e)),
            Err(_) => return Err(ServerError::Start("the model thread died".to_owned())),
        };
        let stopping = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let acceptor = {
            let tx = tx.clone();
            let stopping = stopping.clone();
            std::thread::Builder::new()
                .name("planner-acceptor".to_owned())
                .spawn(move || accept(listener, tx, sha, &stopping))
                .map_err(|e| ServerError::Start(e.to_string()))?
        };
        Ok(Self {
            socket,
            _dir: dir,
            tx,
            batcher: Some(batcher),
            acceptor: Some(acceptor),
            stopping,
        })
    }

    pub fn socket(&self) -> &Path {
        &self.socket
    }

    /// Stops listening and planning; what the server did.
    pub fn finish(mut self) -> ServerStats {
        self.shut_down()
    }

    fn shut_down(&mut self) -> ServerStats {
        self.stopping
            .store(true, std::sync::atomic::Ordering::SeqCst);
        // accept() blocks: one connection wakes it to see the flag.
        let _ = UnixStream::connect(&self.socket);
        if let Some(a) = self.acceptor.take() {
            let _ = a.join();
        }
        let _ = self.tx.send(Msg::Shutdown);
        self.batcher
            .take()
            .and_then(|b| b.join().ok())
            .unwrap_or_default()
    }
}

impl Drop for PlannerServer {
    fn drop(&mut self) {
        if self.batcher.is_some() {
            self.shut_down();
        }
    }
}

fn accept(
    listener: UnixListener,
    tx: Sender<Msg>,
    sha: String,
    stopping: &std::sync::atomic::AtomicBool,
) {
    let mut next_id = 0u64;
    for stream in listener.incoming() {
        if stopping.load(std::sync::atomic::Ordering::SeqCst) {
            break;
        }
        let Ok(stream) = stream else { continue };
        let id = next_id;
        next_id += 1;
        let tx = tx.clone();
        let sha = sha.clone();
        let _ = std::thread::Builder::new()
            .name(format!("planner-conn-{id}"))
            .spawn(move || connection(id, stream, &sha, &tx));
    }
}

/// One worker's connection: the hello, then its requests into the batcher's queue.
fn connection(id: u64, mut stream: UnixStream, sha: &str, tx: &Sender<Msg>) {
    let Ok(Some(hello)) = read_frame(&mut stream, HELLO) else {
        return;
    };
    if hello != sha.as_bytes() {
        let cause = format!(
            "the server plans with weights {sha}, this worker loaded {}: both must load the same model folder",
            String::from_utf8_lossy(&hello)
        );
        let _ = write_frame(&mut stream, ANSWER, &answer_err(&cause));
        return;
    }
    let Ok(writer) = stream.try_clone() else {
        return;
    };
    // Joined goes first: once its hello is answered, a worker counts in every batch's "all
    // waiting" check.
    if tx.send(Msg::Joined(id, writer)).is_err() {
        return;
    }
    if write_frame(&mut stream, ANSWER, &[0]).is_err() {
        let _ = tx.send(Msg::Left(id));
        return;
    }
    while let Ok(Some(payload)) = read_frame(&mut stream, ASK) {
        let ask = match parse_ask(&payload) {
            Ok(a) => a,
            Err(cause) => {
                let _ = write_frame(&mut stream, ANSWER, &answer_err(&cause));
                break;
            }
        };
        if tx.send(Msg::Ask(id, ask)).is_err() {
            break;
        }
    }
    let _ = tx.send(Msg::Left(id));
}

/// The batcher: collects requests into batches and answers them, until shut down.
fn serve(
    model: &LoadedModel,
    device: tch::Device,
    inference: crate::model::InferencePath,
    wait: Duration,
    rx: &Receiver<Msg>,
) -> ServerStats {
    let mut stats = ServerStats::default();
    let mut writers: BTreeMap<u64, UnixStream> = BTreeMap::new();
    let mut pending: Vec<(u64, Ask)> = Vec::new();
    let mut deadline: Option<Instant> = None;
    let mut shifts = TimeShifts::new(inference);
    loop {
        let due = deadline.is_some_and(|d| Instant::now() >= d);
        if !pending.is_empty() && (pending.len() >= writers.len() || due) {
            plan_pending(
                model,
                device,
                &mut pending,
                &mut writers,
                &mut shifts,
                &mut stats,
            );
            deadline = None;
            continue;
        }
        let msg = match deadline {
            None => rx.recv().ok(),
            Some(d) => match rx.recv_timeout(d.saturating_duration_since(Instant::now())) {
                Ok(m) => Some(m),
                Err(RecvTimeoutError::Timeout) => continue,
                Err(RecvTimeoutError::Disconnected) => None,
            },
        };
        match msg {
            None | Some(Msg::Shutdown) => {
                // A worker still waiting hears the end instead of waiting for ever: shutting a
                // socket down reaches its reading half too.
                for w in writers.values() {
                    let _ = w.shutdown(std::net::Shutdown::Both);
                }
                break;
            }
            Some(Msg::Joined(id, w)) => {
                stats.workers += 1;
                writers.insert(id, w);
            }
            Some(Msg::Left(id)) => {
                writers.remove(&id);
                pending.retain(|(i, _)| *i != id);
            }
            Some(Msg::Ask(id, ask)) => {
                if pending.is_empty() {
                    deadline = Some(Instant::now() + wait);
                }
                pending.push((id, ask));
            }
        }
    }
    stats
}

/// Plans every pending request, one call per (solver, NFE), and answers each worker.
fn plan_pending(
    model: &LoadedModel,
    device: tch::Device,
    pending: &mut Vec<(u64, Ask)>,
    writers: &mut BTreeMap<u64, UnixStream>,
    shifts: &mut TimeShifts,
    stats: &mut ServerStats,
) {
    let cfg = &model.model.config;
    let len = (cfg.channels * cfg.raster_px * cfg.raster_px) as usize;
    // Each (solver, NFE)'s rows: the worker's connection and its raster.
    type Rows = Vec<(u64, Vec<u8>)>;
    let mut groups: BTreeMap<(Solver, usize), Rows> = BTreeMap::new();
    let mut answers: Vec<(u64, Vec<u8>)> = Vec::new();
    let mut asks = std::mem::take(pending);
    asks.sort_by_key(|(id, _)| *id);
    for (id, ask) in asks {
        let refused = if ask.raster.len() != len {
            Some(format!(
                "a raster of {} bytes: the model takes {len} ({} channels of {n}x{n})",
                ask.raster.len(),
                cfg.channels,
                n = cfg.raster_px
            ))
        } else {
            ask.solver.steps_for(ask.nfe).err().map(|e| e.to_string())
        };
        match refused {
            Some(cause) => answers.push((id, answer_err(&cause))),
            None => groups
                .entry((ask.solver, ask.nfe))
                .or_default()
                .push((id, ask.raster)),
        }
    }
    for ((solver, nfe), rows) in groups {
        let rasters: Vec<&[u8]> = rows.iter().map(|(_, r)| r.as_slice()).collect();
        let t0 = Instant::now();
        // libtorch reports some failures (a GPU out of memory) by panicking: that batch's
        // workers hear it as their error, and the server plans on.
        let planned = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            model
                .model
                .plan_batch(&rasters, solver, nfe, device, shifts)
        }))
        .unwrap_or_else(|p| {
            let what = p
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| p.downcast_ref::<&str>().copied())
                .unwrap_or("a panic");
            Err(crate::model::ModelError::Torch(crate::fsutil::one_line(
                what,
            )))
        });
        stats.plan_secs += t0.elapsed().as_secs_f64();
        stats.batches += 1;
        stats.plans += rows.len() as u64;
        stats.largest_batch = stats.largest_batch.max(rows.len());
        match planned {
            Ok(plans) => {
                for ((id, _), plan) in rows.iter().zip(plans) {
                    let payload = match plan {
                        Ok(p) => answer_ok(&p),
                        Err(e) => answer_err(&e.to_string()),
                    };
                    answers.push((*id, payload));
                }
            }
            Err(e) => {
                let cause = e.to_string();
                answers.extend(rows.iter().map(|(id, _)| (*id, answer_err(&cause))));
            }
        }
    }
    for (id, payload) in answers {
        let gone = writers
            .get_mut(&id)
            .is_none_or(|w| write_frame(w, ANSWER, &payload).is_err());
        if gone {
            writers.remove(&id);
        }
    }
}

/// A worker's end of the server.
#[derive(Debug)]
pub struct PlannerClient {
    socket: PathBuf,
    stream: UnixStream,
}

impl PlannerClient {
    /// Connects and checks that the server plans with the weights whose SHA-256 is
    /// `weights_sha256`.
    pub fn connect(socket: &Path, weights_sha256: &str) -> Result<Self, ServerError> {
        let io = |e: std::io::Error| ServerError::Io {
            socket: socket.to_owned(),
            cause: e.to_string(),
        };
        let mut stream = UnixStream::connect(socket).map_err(io)?;
        write_frame(&mut stream, HELLO, weights_sha256.as_bytes()).map_err(io)?;
        let answer = read_frame(&mut stream, ANSWER)
            .map_err(io)?
            .ok_or_else(|| io(std::io::ErrorKind::UnexpectedEof.into()))?;
        match answer.split_first() {
            Some((0, _)) => Ok(Self {
                socket: socket.to_owned(),
                stream,
            }),
            Some((_, cause)) => Err(ServerError::Refused(
                String::from_utf8_lossy(cause).into_owned(),
            )),
            None => Err(ServerError::Refused("an empty answer".to_owned())),
        }
    }

    /// The plan for one raster: (a m/s^2, kappa 1/m) per step.
    pub fn plan(
        &mut self,
        raster: &[u8],
        solver: Solver,
        nfe: usize,
    ) -> Result<Vec<(f64, f64)>, ServerError> {
        let io = |e: std::io::Error| ServerError::Io {
            socket: self.socket.clone(),
            cause: e.to_string(),
        };
        let mut payload = Vec::with_capacity(5 + raster.len());
        payload.push(solver_code(solver));
        payload.extend((nfe as u32).to_le_bytes());
        payload.extend_from_slice(raster);
        write_frame(&mut self.stream, ASK, &payload).map_err(io)?;
        let answer = read_frame(&mut self.stream, ANSWER)
            .map_err(io)?
            .ok_or_else(|| io(std::io::ErrorKind::UnexpectedEof.into()))?;
        parse_answer(&answer).map_err(ServerError::Refused)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::InferencePath;

    fn shipped() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(super::super::flow::DEFAULT_MODEL_DIR)
    }

    /// Two workers asking at once share a batch, and each gets the bits it would plan alone;
    /// other weights, a raster of the wrong size and an NFE the solver cannot divide are refused
    /// with their cause, and the connection serves on.
    #[test]
    fn the_server_plans_what_the_model_plans_alone_and_refuses_what_it_cannot_plan() {
        let _rng = crate::model::torch_rng_lock();
        tch::set_num_threads(1);
        let local = LoadedModel::load(&shipped(), tch::Device::Cpu).expect("model");
        let n = (4 * local.model.config.raster_px * local.model.config.raster_px) as usize;
        let mut rng = crate::rng::SplitMix64::new(9);
        let rasters: Vec<Vec<u8>> = (0..2)
            .map(|_| {
                (0..n)
                    .map(|_| if rng.unit() < 0.05 { 255 } else { 0 })
                    .collect()
            })
            .collect();
        let alone: Vec<_> = rasters
            .iter()
            .map(|r| {
                local
                    .model
                    .plan_cached(
                        r,
                        Solver::Euler,
                        2,
                        tch::Device::Cpu,
                        &mut TimeShifts::new(InferencePath::Native),
                    )
                    .expect("plan")
            })
            .collect();
        // A long wait: both requests land in one batch however the threads are scheduled.
        let server = PlannerServer::start(
            &shipped(),
            tch::Device::Cpu,
            false,
            InferencePath::Native,
            Duration::from_secs(2),
        )
        .expect("server");
        let mut clients: Vec<PlannerClient> = (0..2)
            .map(|_| PlannerClient::connect(server.socket(), &local.weights_sha256).expect("hello"))
            .collect();
        let served: Vec<Vec<(f64, f64)>> = std::thread::scope(|sc| {
            let handles: Vec<_> = clients
                .iter_mut()
                .zip(&rasters)
                .map(|(c, r)| sc.spawn(move || c.plan(r, Solver::Euler, 2).expect("served")))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("thread"))
                .collect()
        });
        assert_eq!(served, alone);
        let e = clients[0]
            .plan(&rasters[0][..100], Solver::Euler, 2)
            .expect_err("short raster");
        assert!(e.to_string().contains("100 bytes"), "{e}");
        let e = clients[0]
            .plan(&rasters[0], Solver::Heun, 3)
            .expect_err("odd NFE");
        assert!(e.to_string().contains("--nfe 3"), "{e}");
        assert_eq!(
            clients[1]
                .plan(&rasters[1], Solver::Euler, 2)
                .expect("still serving"),
            alone[1]
        );
        let e = PlannerClient::connect(server.socket(), &"0".repeat(64)).expect_err("weights");
        assert!(e.to_string().contains("weights"), "{e}");
        let mut last = clients.pop().expect("two clients");
        drop(clients);
        let stats = server.finish();
        assert_eq!((stats.workers, stats.plans, stats.largest_batch), (2, 3, 2));
        // A worker whose server is gone hears it as a transport error, at once.
        let e = last
            .plan(&rasters[1], Solver::Euler, 2)
            .expect_err("server gone");
        assert!(matches!(e, ServerError::Io { .. }), "{e}");
    }

    #[test]
    fn frames_round_trip_and_a_wrong_tag_is_refused() {
        let mut buf = Vec::new();
        write_frame(&mut buf, ASK, b"abc").expect("write");
        let got = read_frame(&mut buf.as_slice(), ASK).expect("read");
        assert_eq!(got.as_deref(), Some(&b"abc"[..]));
        assert!(read_frame(&mut buf.as_slice(), HELLO).is_err());
        assert_eq!(read_frame(&mut &[][..], ASK).expect("eof"), None);
        let plan = vec![(1.5, -0.25), (f64::MIN_POSITIVE, 0.0)];
        assert_eq!(parse_answer(&answer_ok(&plan)), Ok(plan));
        assert_eq!(parse_answer(&answer_err("why")), Err("why".to_owned()));
        let ask = parse_ask(&[1, 4, 0, 0, 0, 9, 9]).expect("ask");
        assert_eq!(
            (ask.solver, ask.nfe, ask.raster),
            (Solver::Heun, 4, vec![9, 9])
        );
        assert!(parse_ask(&[7, 0, 0, 0, 0]).is_err());
    }
}

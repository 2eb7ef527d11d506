//! Parquet shards (arrow-rs): one row per frame, the agents and lights as lists of structs, and
//! in the footer the attempts the shard covers and its episodes' routes. A shard is written to a
//! temporary file and renamed into place, so a shard either exists whole or not at all.
use std::path::Path;
use std::sync::Arc;

use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, Float64Type, UInt32Type, UInt64Type};
use arrow_array::{
    Array, ArrayRef, Float32Array, Float64Array, ListArray, RecordBatch, StringArray, StructArray,
    UInt32Array, UInt64Array,
};
use arrow_buffer::OffsetBuffer;
use arrow_schema::{DataType, Field, Fields, Schema, SchemaRef};
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::basic::Compression;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use serde::{Deserialize, Serialize};

use super::{Episode, EpisodeInfo, Frame, SCHEMA_VERSION};
use crate::geom::v2;
use crate::sim::OutcomeKind;
use crate::traffic::{Agent, AgentClass, LightState};
use crate::vehicle::{Control, EgoState};

#[derive(Debug, thiserror::Error)]
pub enum ShardError {
    #[error("{path}: {cause}")]
    Io { path: String, cause: String },
    #[error("{path}: not a flowsim shard: {cause}")]
    Format { path: String, cause: String },
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> ShardError + '_ {
    move |e| ShardError::Io {
        path: path.display().to_string(),
        cause: e.to_string(),
    }
}

fn format_err(path: &Path, cause: impl ToString) -> ShardError {
    ShardError::Format {
        path: path.display().to_string(),
        cause: cause.to_string(),
    }
}

/// What became of one collection attempt.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Attempt {
    pub attempt: u64,
    pub scenario: String,
    pub outcome: OutcomeKind,
    /// Frames recorded in this shard for it (0 unless it succeeded).
    pub frames: u64,
    /// A supervised collection's expert takeovers in this attempt (absent otherwise, and in
    /// shards written before they were counted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub takeovers: Option<crate::planner::supervise::TakeoverTally>,
}

/// An episode without its frames: what the footer and the manifest carry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeMeta {
    #[serde(flatten)]
    pub info: EpisodeInfo,
    pub frames: u64,
}

impl EpisodeMeta {
    pub fn of(e: &Episode) -> Self {
        EpisodeMeta {
            info: e.info.clone(),
            frames: e.frames.len() as u64,
        }
    }
}

/// A shard's footer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardFooter {
    pub schema_version: u32,
    pub attempts: Vec<Attempt>,
    pub episodes: Vec<EpisodeMeta>,
}

const FOOTER_KEY: &str = "flowsim.shard";

fn agent_fields() -> Fields {
    Fields::from(vec![
        Field::new("id", DataType::Utf8, false),
        Field::new("class", DataType::Utf8, false),
        Field::new("x_m", DataType::Float64, false),
        Field::new("y_m", DataType::Float64, false),
        Field::new("heading_rad", DataType::Float64, false),
        Field::new("speed_mps", DataType::Float64, false),
        Field::new("length_m", DataType::Float64, false),
        Field::new("width_m", DataType::Float64, false),
    ])
}

fn light_fields() -> Fields {
    Fields::from(vec![
        Field::new("tl_id", DataType::Utf8, false),
        Field::new("state", DataType::Utf8, false),
    ])
}

fn list_type(fields: Fields) -> DataType {
    DataType::List(Arc::new(Field::new(
        "item",
        DataType::Struct(fields),
        false,
    )))
}

/// The frame table's columns. Positions and headings are in the scenario net's frame (metres,
/// radians counter-clockwise from +x); the ego's position is its box centre.
pub fn schema() -> SchemaRef {
    let f = |n: &str, t: DataType| Field::new(n, t, false);
    Arc::new(Schema::new(vec![
        f("scenario", DataType::Utf8),
        f("episode", DataType::UInt64),
        f("step", DataType::UInt32),
        f("time_secs", DataType::Float64),
        f("ego_x_m", DataType::Float64),
        f("ego_y_m", DataType::Float64),
        f("ego_heading_rad", DataType::Float64),
        f("ego_speed_mps", DataType::Float64),
        f("progress_m", DataType::Float64),
        f("accel_mps2", DataType::Float32),
        f("kappa_per_m", DataType::Float32),
        f("achieved_accel_mps2", DataType::Float32),
        f("executed_accel_mps2", DataType::Float32),
        f("executed_kappa_per_m", DataType::Float32),
        f("agents", list_type(agent_fields())),
        f("lights", list_type(light_fields())),
    ]))
}

/// One list of structs per frame, `lengths` items each.
fn list_of(
    fields: Fields,
    lengths: impl Iterator<Item = usize>,
    items: StructArray,
) -> Result<ListArray, arrow_schema::ArrowError> {
    ListArray::try_new(
        Arc::new(Field::new("item", DataType::Struct(fields), false)),
        OffsetBuffer::from_lengths(lengths),
        Arc::new(items),
        None,
    )
}

/// A list-of-agents column (id, class, pose, speed, size), one list per row: the shards' and the
/// evaluation traces' layout.
pub(crate) fn agents_column(rows: &[&[Agent]]) -> Result<ListArray, arrow_schema::ArrowError> {
    let agents: Vec<&Agent> = rows.iter().flat_map(|r| r.iter()).collect();
    let a_f64 = |g: &dyn Fn(&Agent) -> f64| {
        Arc::new(Float64Array::from(
            agents.iter().map(|a| g(a)).collect::<Vec<_>>(),
        )) as ArrayRef
    };
    let agent_struct = StructArray::try_new(
        agent_fields(),
        vec![
            Arc::new(StringArray::from_iter_values(
                agents.iter().map(|a| a.id.as_str()),
            )),
            Arc::new(StringArray::from_iter_values(
                agents.iter().map(|a| a.class.as_str()),
            )),
            a_f64(&|a| a.center.x),
            a_f64(&|a| a.center.y),
            a_f64(&|a| a.heading_rad),
            a_f64(&|a| a.speed_mps),
            a_f64(&|a| a.length_m),
            a_f64(&|a| a.width_m),
        ],
        None,
    )?;
    list_of(agent_fields(), rows.iter().map(|r| r.len()), agent_struct)
}

fn batch(episodes: &[Episode]) -> Result<RecordBatch, arrow_schema::ArrowError> {
    let frames: Vec<(&EpisodeInfo, &Frame)> = episodes
        .iter()
        .flat_map(|e| e.frames.iter().map(move |f| (&e.info, f)))
        .collect();
    let col_f64 = |g: &dyn Fn(&Frame) -> f64| {
        Arc::new(Float64Array::from(
            frames.iter().map(|(_, f)| g(f)).collect::<Vec<_>>(),
        )) as ArrayRef
    };
    let col_f32 = |g: &dyn Fn(&Frame) -> f64| {
        Arc::new(Float32Array::from(
            frames.iter().map(|(_, f)| g(f) as f32).collect::<Vec<_>>(),
        )) as ArrayRef
    };
    let agents_list = agents_column(
        &frames
            .iter()
            .map(|(_, f)| f.agents.as_slice())
            .collect::<Vec<_>>(),
    )?;
    let lights: Vec<&LightState> = frames.iter().flat_map(|(_, f)| f.lights.iter()).collect();
    let light_struct = StructArray::try_new(
        light_fields(),
        vec![
            Arc::new(StringArray::from_iter_values(
                lights.iter().map(|l| l.tl_id.as_str()),
            )),
            Arc::new(StringArray::from_iter_values(
                lights.iter().map(|l| l.state.as_str()),
            )),
        ],
        None,
    )?;
    let lights_list = list_of(
        light_fields(),
        frames.iter().map(|(_, f)| f.lights.len()),
        light_struct,
    )?;
    RecordBatch::try_new(
        schema(),
        vec![
            Arc::new(StringArray::from_iter_values(
                frames.iter().map(|(e, _)| e.scenario.as_str()),
            )),
            Arc::new(UInt64Array::from(
                frames.iter().map(|(e, _)| e.attempt).collect::<Vec<_>>(),
            )),
            Arc::new(UInt32Array::from(
                frames.iter().map(|(_, f)| f.step).collect::<Vec<_>>(),
            )),
            col_f64(&|f| f.time_secs),
            col_f64(&|f| f.ego.x_m),
            col_f64(&|f| f.ego.y_m),
            col_f64(&|f| f.ego.heading_rad),
            col_f64(&|f| f.ego.speed_mps),
            col_f64(&|f| f.progress_m),
            col_f32(&|f| f.action.accel_mps2),
            col_f32(&|f| f.action.kappa_per_m),
            col_f32(&|f| f.achieved_accel_mps2),
            col_f32(&|f| f.executed.accel_mps2),
            col_f32(&|f| f.executed.kappa_per_m),
            Arc::new(agents_list),
            Arc::new(lights_list),
        ],
    )
}

/// Writes `episodes` (and the record of `attempts`) to `path`, atomically.
pub fn write(path: &Path, episodes: &[Episode], attempts: &[Attempt]) -> Result<(), ShardError> {
    let footer = ShardFooter {
        schema_version: SCHEMA_VERSION,
        attempts: attempts.to_vec(),
        episodes: episodes.iter().map(EpisodeMeta::of).collect(),
    };
    let batch = batch(episodes).map_err(|e| format_err(path, e))?;
    let props = WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_max_row_group_row_count(Some(65_536))
        .build();
    let mut bytes = Vec::new();
    {
        let mut w = ArrowWriter::try_new(&mut bytes, schema(), Some(props))
            .map_err(|e| format_err(path, e))?;
        w.write(&batch).map_err(|e| format_err(path, e))?;
        w.append_key_value_metadata(KeyValue::new(
            FOOTER_KEY.to_owned(),
            serde_json::to_string(&footer).expect("footer serializes"),
        ));
        w.close().map_err(|e| format_err(path, e))?;
    }
    crate::fsutil::write_atomic(path, &bytes).map_err(|e| ShardError::Io {
        path: path.display().to_string(),
        cause: e.to_string(),
    })
}

fn open(path: &Path) -> Result<ParquetRecordBatchReaderBuilder<std::fs::File>, ShardError> {
    let file = std::fs::File::open(path).map_err(io(path))?;
    ParquetRecordBatchReaderBuilder::try_new(file).map_err(|e| format_err(path, e))
}

/// The footer alone (cheap: no column is read).
pub fn footer(path: &Path) -> Result<ShardFooter, ShardError> {
    let b = open(path)?;
    let kv = b
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .and_then(|kv| kv.iter().find(|k| k.key == FOOTER_KEY))
        .and_then(|k| k.value.clone());
    let kv = kv.ok_or_else(|| format_err(path, format!("no {FOOTER_KEY} footer")))?;
    let f: ShardFooter = serde_json::from_str(&kv).map_err(|e| format_err(path, e))?;
    if f.schema_version != SCHEMA_VERSION {
        return Err(format_err(
            path,
            format!(
                "schema version {} (this flowsim reads {SCHEMA_VERSION})",
                f.schema_version
            ),
        ));
    }
    Ok(f)
}

/// The per-frame scalars curation and the statistics need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameScalars {
    pub episode: u64,
    pub speed_mps: f64,
    /// The commanded (target) acceleration and curvature.
    pub accel_mps2: f64,
    pub kappa_per_m: f64,
    pub achieved_accel_mps2: f64,
}

/// Every frame's [`FrameScalars`], in file order.
pub fn read_controls(path: &Path) -> Result<Vec<FrameScalars>, ShardError> {
    let b = open(path)?;
    let names = [
        "episode",
        "ego_speed_mps",
        "accel_mps2",
        "kappa_per_m",
        "achieved_accel_mps2",
    ];
    let idx: Vec<usize> = names
        .iter()
        .map(|n| b.schema().index_of(n).map_err(|e| format_err(path, e)))
        .collect::<Result<_, _>>()?;
    let mask = parquet::arrow::ProjectionMask::roots(b.parquet_schema(), idx);
    let reader = b
        .with_projection(mask)
        .build()
        .map_err(|e| format_err(path, e))?;
    let mut out = Vec::new();
    for batch in reader {
        let batch = batch.map_err(|e| format_err(path, e))?;
        let ep = batch.column(0).as_primitive::<UInt64Type>();
        let v = batch.column(1).as_primitive::<Float64Type>();
        let a = batch.column(2).as_primitive::<Float32Type>();
        let k = batch.column(3).as_primitive::<Float32Type>();
        let done = batch.column(4).as_primitive::<Float32Type>();
        for i in 0..batch.num_rows() {
            out.push(FrameScalars {
                episode: ep.value(i),
                speed_mps: v.value(i),
                accel_mps2: a.value(i) as f64,
                kappa_per_m: k.value(i) as f64,
                achieved_accel_mps2: done.value(i) as f64,
            });
        }
    }
    Ok(out)
}

/// Every episode of a shard, whole.
pub fn read_episodes(path: &Path) -> Result<Vec<Episode>, ShardError> {
    let meta = footer(path)?;
    let reader = open(path)?.build().map_err(|e| format_err(path, e))?;
    let mut frames: std::collections::BTreeMap<u64, Vec<Frame>> = std::collections::BTreeMap::new();
    for batch in reader {
        let batch = batch.map_err(|e| format_err(path, e))?;
        let c = |n: &str| {
            batch
                .column_by_name(n)
                .ok_or_else(|| format_err(path, format!("no column {n}")))
        };
        let f64s = |n: &str| c(n).map(|a| a.as_primitive::<Float64Type>().clone());
        let (ep, step) = (
            c("episode")?.as_primitive::<UInt64Type>().clone(),
            c("step")?.as_primitive::<UInt32Type>().clone(),
        );
        let (t, x, y, h, v, s) = (
            f64s("time_secs")?,
            f64s("ego_x_m")?,
            f64s("ego_y_m")?,
            f64s("ego_heading_rad")?,
            f64s("ego_speed_mps")?,
            f64s("progress_m")?,
        );
        let (acc, kap, done) = (
            c("accel_mps2")?.as_primitive::<Float32Type>().clone(),
            c("kappa_per_m")?.as_primitive::<Float32Type>().clone(),
            c("achieved_accel_mps2")?
                .as_primitive::<Float32Type>()
                .clone(),
        );
        let (ex_acc, ex_kap) = (
            c("executed_accel_mps2")?
                .as_primitive::<Float32Type>()
                .clone(),
            c("executed_kappa_per_m")?
                .as_primitive::<Float32Type>()
                .clone(),
        );
        let agents = c("agents")?.as_list::<i32>().clone();
        let lights = c("lights")?.as_list::<i32>().clone();
        for i in 0..batch.num_rows() {
            let ag = agents.value(i);
            let ag = ag.as_struct();
            let col = |k: usize| ag.column(k).as_primitive::<Float64Type>().clone();
            let (ids, classes) = (
                ag.column(0).as_string::<i32>(),
                ag.column(1).as_string::<i32>(),
            );
            let (ax, ay, ah, av, al, aw) = (col(2), col(3), col(4), col(5), col(6), col(7));
            let mut agent_rows = Vec::with_capacity(ag.len());
            for j in 0..ag.len() {
                let class = classes.value(j).parse::<AgentClass>().map_err(|_| {
                    format_err(path, format!("unknown agent class {}", classes.value(j)))
                })?;
                agent_rows.push(Agent {
                    id: ids.value(j).to_owned(),
                    class,
                    center: v2(ax.value(j), ay.value(j)),
                    heading_rad: ah.value(j),
                    speed_mps: av.value(j),
                    length_m: al.value(j),
                    width_m: aw.value(j),
                    // The dataset's nets are flat; a shard keeps no elevation.
                    z_m: 0.0,
                });
            }
            let li = lights.value(i);
            let li = li.as_struct();
            let (tl, st) = (
                li.column(0).as_string::<i32>(),
                li.column(1).as_string::<i32>(),
            );
            let light_rows = (0..li.len())
                .map(|j| LightState {
                    tl_id: tl.value(j).to_owned(),
                    state: st.value(j).to_owned(),
                })
                .collect();
            frames.entry(ep.value(i)).or_default().push(Frame {
                step: step.value(i),
                time_secs: t.value(i),
                ego: EgoState {
                    x_m: x.value(i),
                    y_m: y.value(i),
                    heading_rad: h.value(i),
                    speed_mps: v.value(i),
                },
                progress_m: s.value(i),
                agents: agent_rows,
                lights: light_rows,
                action: Control {
                    accel_mps2: acc.value(i) as f64,
                    kappa_per_m: kap.value(i) as f64,
                },
                executed: Control {
                    accel_mps2: ex_acc.value(i) as f64,
                    kappa_per_m: ex_kap.value(i) as f64,
                },
                achieved_accel_mps2: done.value(i) as f64,
            });
        }
    }
    let mut out = Vec::new();
    for m in meta.episodes {
        let frames = frames.remove(&m.info.attempt).unwrap_or_default();
        if frames.len() as u64 != m.frames {
            return Err(format_err(
                path,
                format!(
                    "episode {} has {} frames, its footer says {}",
                    m.info.attempt,
                    frames.len(),
                    m.frames
                ),
            ));
        }
        out.push(Episode {
            info: m.info,
            frames,
        });
    }
    Ok(out)
}

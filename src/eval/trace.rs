//! Per-step traces of an evaluated episode, as Parquet: with them anyone can recompute every
//! metric. One row per step: `step`, `time_secs`, the ego's pose and speed after the step, the
//! executed control, the whole predicted sequence (`plan_accel_mps2`, `plan_kappa_per_m`, 64
//! each), `off_drivable` and `off_drivable_m` (how far the ego's farthest corner was beyond the
//! nearest lane's edge, 0 on the drivable area), `progress_m`, and the agents within [`NEARBY_M`] of the ego.
use std::path::Path;
use std::sync::Arc;

use arrow_array::{
    ArrayRef, BooleanArray, Float32Array, Float64Array, ListArray, RecordBatch, UInt64Array,
};
use arrow_buffer::OffsetBuffer;
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::basic::Compression;
use parquet::file::properties::WriterProperties;

use crate::sim::{Observer, StepRecord};
use crate::traffic::Agent;

/// Agents nearer than this to the ego are traced, m.
pub const NEARBY_M: f64 = 60.0;

#[derive(Debug, Clone)]
struct Row {
    step: u64,
    time_secs: f64,
    ego: crate::vehicle::EgoState,
    accel_mps2: f64,
    kappa_per_m: f64,
    plan_accel: Vec<f32>,
    plan_kappa: Vec<f32>,
    off_drivable: bool,
    off_drivable_m: f64,
    progress_m: f64,
    agents: Vec<Agent>,
}

/// The observer that keeps the rows of one episode.
#[derive(Debug, Default)]
pub struct TraceRecorder {
    rows: Vec<Row>,
}

impl Observer for TraceRecorder {
    fn on_start(&mut self, _ego: &crate::vehicle::EgoState, _frame: &crate::traffic::TrafficFrame) {
        self.rows.clear();
    }

    fn on_step(&mut self, r: &StepRecord<'_>) {
        let at = r.ego.position();
        self.rows.push(Row {
            step: r.step,
            time_secs: r.time_secs,
            ego: *r.ego,
            accel_mps2: r.control.accel_mps2,
            kappa_per_m: r.control.kappa_per_m,
            plan_accel: r
                .plan
                .controls
                .iter()
                .map(|c| c.accel_mps2 as f32)
                .collect(),
            plan_kappa: r
                .plan
                .controls
                .iter()
                .map(|c| c.kappa_per_m as f32)
                .collect(),
            off_drivable: r.off_drivable.is_some(),
            off_drivable_m: r.off_drivable.map_or(0.0, |o| o.beyond_lane_m.max(0.0)),
            progress_m: r.progress_m,
            agents: r
                .traffic
                .agents
                .iter()
                .filter(|a| (a.center - at).norm() < NEARBY_M)
                .cloned()
                .collect(),
        });
    }
}

fn f32_lists(
    rows: &[Row],
    g: &dyn Fn(&Row) -> &[f32],
) -> Result<ListArray, arrow_schema::ArrowError> {
    let values: Vec<f32> = rows.iter().flat_map(|r| g(r).iter().copied()).collect();
    ListArray::try_new(
        Arc::new(Field::new("item", DataType::Float32, false)),
        OffsetBuffer::from_lengths(rows.iter().map(|r| g(r).len())),
        Arc::new(Float32Array::from(values)),
        None,
    )
}

impl TraceRecorder {
    pub fn steps(&self) -> usize {
        self.rows.len()
    }

    /// Writes the trace to `path` atomically.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        let rows = &self.rows;
        let f64s = |g: &dyn Fn(&Row) -> f64| {
            Arc::new(Float64Array::from(rows.iter().map(g).collect::<Vec<_>>())) as ArrayRef
        };
        let f32s = |g: &dyn Fn(&Row) -> f64| {
            Arc::new(Float32Array::from(
                rows.iter().map(|r| g(r) as f32).collect::<Vec<_>>(),
            )) as ArrayRef
        };
        let list_f32 =
            |g: &dyn Fn(&Row) -> &[f32]| f32_lists(rows, g).map(|l| Arc::new(l) as ArrayRef);
        let e = |e: arrow_schema::ArrowError| format!("{}: {e}", path.display());
        let agents = crate::dataset::shard::agents_column(
            &rows.iter().map(|r| r.agents.as_slice()).collect::<Vec<_>>(),
        )
        .map_err(e)?;
        let columns: Vec<(&str, ArrayRef)> = vec![
            (
                "step",
                Arc::new(UInt64Array::from(
                    rows.iter().map(|r| r.step).collect::<Vec<_>>(),
                )),
            ),
            ("time_secs", f64s(&|r| r.time_secs)),
            ("ego_x_m", f64s(&|r| r.ego.x_m)),
            ("ego_y_m", f64s(&|r| r.ego.y_m)),
            ("ego_heading_rad", f64s(&|r| r.ego.heading_rad)),
            ("ego_speed_mps", f64s(&|r| r.ego.speed_mps)),
            ("accel_mps2", f32s(&|r| r.accel_mps2)),
            ("kappa_per_m", f32s(&|r| r.kappa_per_m)),
            ("plan_accel_mps2", list_f32(&|r| &r.plan_accel).map_err(e)?),
            ("plan_kappa_per_m", list_f32(&|r| &r.plan_kappa).map_err(e)?),
            (
                "off_drivable",
                Arc::new(BooleanArray::from(
                    rows.iter().map(|r| r.off_drivable).collect::<Vec<_>>(),
                )),
            ),
            ("off_drivable_m", f64s(&|r| r.off_drivable_m)),
            ("progress_m", f64s(&|r| r.progress_m)),
            ("agents", Arc::new(agents)),
        ];
        let schema = Arc::new(Schema::new(
            columns
                .iter()
                .map(|(n, a)| Field::new(*n, a.data_type().clone(), false))
                .collect::<Vec<_>>(),
        ));
        let batch = RecordBatch::try_new(
            schema.clone(),
            columns.into_iter().map(|(_, a)| a).collect(),
        )
        .map_err(e)?;
        let props = WriterProperties::builder()
            .set_compression(Compression::SNAPPY)
            .build();
        let mut bytes = Vec::new();
        {
            let mut w = ArrowWriter::try_new(&mut bytes, schema, Some(props))
                .map_err(|x| format!("{}: {x}", path.display()))?;
            w.write(&batch)
                .map_err(|x| format!("{}: {x}", path.display()))?;
            w.close().map_err(|x| format!("{}: {x}", path.display()))?;
        }
        crate::fsutil::write_atomic(path, &bytes).map_err(|x| format!("{}: {x}", path.display()))
    }
}

//! `flowsim report DIR...`: merges the records of evaluation folders (shards of one evaluation,
//! or evaluations of several configurations) into the paper's Table 3 layout: rows are the
//! metrics, columns are configuration x split, with the paper's numbers beside them; then the
//! breakdown by scenario category and by failure cause. Markdown, CSV and JSON.
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::eval::{EpisodeRecord, EvalSettings};
use crate::metrics::Summary;

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("{0}")]
    Input(String),
}

/// The paper's Table 3: (NFE, split) -> CR, DAC, RP (%), J_seq, J_exec.
pub const PAPER_TABLE3: [(&str, [f64; 5]); 4] = [
    ("paper NFE=1 ID", [9.25, 82.0, 92.37, 0.12, 2.13]),
    ("paper NFE=1 OOD", [7.0, 96.0, 93.51, 0.09, 1.65]),
    ("paper NFE=10 ID", [3.75, 93.75, 98.12, 0.07, 1.32]),
    ("paper NFE=10 OOD", [2.75, 98.0, 98.32, 0.06, 1.19]),
];

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub dirs: Vec<PathBuf>,
    pub episodes: usize,
    /// Configuration label -> split (`id`, `ood`, `all`) -> table.
    pub summary: BTreeMap<String, BTreeMap<String, Summary>>,
    /// Configuration label -> category -> table.
    pub by_category: BTreeMap<String, BTreeMap<String, Summary>>,
    /// Configuration label -> cause (`collision car`, `timeout`, ...) -> episodes.
    pub failures: BTreeMap<String, BTreeMap<String, u64>>,
    /// Configuration label -> configuration (driver, solver, NFE), for the plots.
    #[serde(skip)]
    pub configs: BTreeMap<String, crate::eval::Config>,
}

/// Reads `episodes.jsonl` of every folder. Shards of one evaluation merge; folders whose
/// settings differ in anything but the shard must evaluate different configurations.
pub fn read(dirs: &[PathBuf]) -> Result<Report, ReportError> {
    let mut records: BTreeMap<(String, String, usize), EpisodeRecord> = BTreeMap::new();
    let mut settings: Vec<(PathBuf, EvalSettings)> = Vec::new();
    for d in dirs {
        let s = crate::eval::read_settings(d)
            .map_err(|e| ReportError::Input(e.to_string()))?
            .ok_or_else(|| {
                ReportError::Input(format!(
                    "{}: no evaluation results (no eval.json)",
                    d.display()
                ))
            })?;
        let jsonl = d.join("episodes.jsonl");
        let text = std::fs::read_to_string(&jsonl).map_err(|e| {
            ReportError::Input(format!(
                "{}: {e} (has the evaluation finished?)",
                jsonl.display()
            ))
        })?;
        for (i, line) in text.lines().enumerate() {
            let r: EpisodeRecord = serde_json::from_str(line)
                .map_err(|e| ReportError::Input(format!("{}:{}: {e}", jsonl.display(), i + 1)))?;
            records.insert((r.config.label(), r.scenario.clone(), r.init), r);
        }
        for (other_dir, other) in &settings {
            let same_but_shard = EvalSettings {
                shard: s.shard,
                ..other.clone()
            } == s;
            let configs_overlap = other
                .configs()
                .ok()
                .zip(s.configs().ok())
                .is_some_and(|(a, b)| a.iter().any(|c| b.contains(c)));
            if !same_but_shard && configs_overlap {
                return Err(ReportError::Input(format!(
                    "{} and {} evaluate the same configuration with different settings",
                    other_dir.display(),
                    d.display()
                )));
            }
        }
        settings.push((d.clone(), s));
    }
    if records.is_empty() {
        return Err(ReportError::Input(
            "no episodes in the given folders".to_owned(),
        ));
    }
    let recs: Vec<EpisodeRecord> = records.into_values().collect();
    let mut by_cat: BTreeMap<String, BTreeMap<String, Vec<crate::metrics::EpisodeMetrics>>> =
        BTreeMap::new();
    let mut failures: BTreeMap<String, BTreeMap<String, u64>> = BTreeMap::new();
    let mut configs = BTreeMap::new();
    for r in &recs {
        configs.insert(r.config.label(), r.config.clone());
        by_cat
            .entry(r.config.label())
            .or_default()
            .entry(r.category.as_str().to_owned())
            .or_default()
            .push(r.metrics.clone());
        if r.metrics.outcome != crate::sim::OutcomeKind::Success {
            let cause = match (r.metrics.outcome, r.metrics.at_fault) {
                (crate::sim::OutcomeKind::Collision, Some(false)) => {
                    "collision, not at fault".to_owned()
                }
                (crate::sim::OutcomeKind::Collision, _) => "collision, at fault".to_owned(),
                (k, _) => k.to_string(),
            };
            *failures
                .entry(r.config.label())
                .or_default()
                .entry(cause)
                .or_default() += 1;
        }
    }
    Ok(Report {
        dirs: dirs.to_vec(),
        episodes: recs.len(),
        summary: crate::eval::summarize(&recs),
        by_category: by_cat
            .into_iter()
            .map(|(k, v)| {
                (
                    k,
                    v.into_iter().map(|(c, m)| (c, Summary::of(&m))).collect(),
                )
            })
            .collect(),
        failures,
        configs,
    })
}

/// The outcome shares of `outcomes_<configuration>.png`, bottom to top, with their colours.
type OutcomeLayer = (&'static str, fn(&Summary) -> f64, [u8; 3]);
const OUTCOME_LAYERS: [OutcomeLayer; 5] = [
    ("success", |s| s.success, [44, 160, 44]),
    ("collision", |s| s.collision_rate, [214, 39, 40]),
    ("out of route", |s| s.out_of_route, [255, 127, 14]),
    ("timeout", |s| s.timeout, [148, 103, 189]),
    ("error", |s| s.error, [127, 127, 127]),
];

fn pct(v: f64) -> String {
    format!("{:.2}", 100.0 * v)
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".to_owned(), |v| format!("{v:.2}"))
}

/// The metric rows of one table: (name, value per column).
fn rows(cols: &[(String, &Summary)]) -> Vec<(&'static str, Vec<String>)> {
    let m = |f: &dyn Fn(&Summary) -> String| cols.iter().map(|(_, s)| f(s)).collect::<Vec<_>>();
    vec![
        ("CR (%)", m(&|s| pct(s.collision_rate))),
        ("DAC (%)", m(&|s| pct(s.dac))),
        ("RP (%)", m(&|s| pct(s.route_progress))),
        ("J_seq", m(&|s| opt(s.j_seq))),
        ("J_exec", m(&|s| opt(s.j_exec))),
        ("success (%)", m(&|s| pct(s.success))),
        ("at-fault CR (%)", m(&|s| pct(s.at_fault_collision_rate))),
        ("out of route (%)", m(&|s| pct(s.out_of_route))),
        ("timeout (%)", m(&|s| pct(s.timeout))),
        ("error (%)", m(&|s| pct(s.error))),
        ("J_exec per episode", m(&|s| opt(s.j_exec_per_episode))),
        ("comfortable (%)", m(&|s| pct(s.comfortable))),
        (
            "plan consistency, mean abs da",
            m(&|s| opt(s.consistency_accel_mps2)),
        ),
        ("episodes", m(&|s| s.episodes.to_string())),
    ]
}

impl Report {
    /// Columns: every configuration x split (id, ood), then the paper's.
    fn table3_columns(&self) -> Vec<(String, &Summary)> {
        let mut cols = Vec::new();
        for (label, by) in &self.summary {
            for split in ["id", "ood"] {
                if let Some(s) = by.get(split) {
                    cols.push((format!("{label} {}", split.to_uppercase()), s));
                }
            }
        }
        cols
    }

    pub fn markdown(&self) -> String {
        let cols = self.table3_columns();
        let mut out = String::from("## Closed loop (Table 3 layout)\n\n| metric |");
        for (c, _) in &cols {
            out.push_str(&format!(" {c} |"));
        }
        for (p, _) in PAPER_TABLE3 {
            out.push_str(&format!(" {p} |"));
        }
        out.push_str("\n|---|");
        out.push_str(&"---|".repeat(cols.len() + PAPER_TABLE3.len()));
        out.push('\n');
        for (i, (name, vals)) in rows(&cols).into_iter().enumerate() {
            out.push_str(&format!("| {name} |"));
            for v in vals {
                out.push_str(&format!(" {v} |"));
            }
            for (_, p) in PAPER_TABLE3 {
                let v = p.get(i).map_or(String::new(), |v| format!("{v}"));
                out.push_str(&format!(" {v} |"));
            }
            out.push('\n');
        }
        out.push_str("\n## By category\n\n| configuration | category | episodes | success (%) | CR (%) | DAC (%) | RP (%) |\n|---|---|---|---|---|---|---|\n");
        for (label, by) in &self.by_category {
            for (cat, s) in by {
                out.push_str(&format!(
                    "| {label} | {cat} | {} | {} | {} | {} | {} |\n",
                    s.episodes,
                    pct(s.success),
                    pct(s.collision_rate),
                    pct(s.dac),
                    pct(s.route_progress)
                ));
            }
        }
        out.push_str(
            "\n## Failures by cause\n\n| configuration | cause | episodes |\n|---|---|---|\n",
        );
        for (label, by) in &self.failures {
            for (cause, n) in by {
                out.push_str(&format!("| {label} | {cause} | {n} |\n"));
            }
        }
        out
    }

    pub fn csv(&self) -> String {
        let cols = self.table3_columns();
        let mut out = String::from("metric");
        for (c, _) in &cols {
            out.push_str(&format!(",{c}"));
        }
        out.push('\n');
        for (name, vals) in rows(&cols) {
            out.push_str(name);
            for v in vals {
                out.push_str(&format!(",{v}"));
            }
            out.push('\n');
        }
        out
    }

    /// Writes `report.md`, `report.csv`, `report.json` and the plots ([`Report::write_plots`])
    /// into `dir`.
    pub fn write(&self, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
        crate::fsutil::write_atomic(&dir.join("report.md"), self.markdown().as_bytes())?;
        crate::fsutil::write_atomic(&dir.join("report.csv"), self.csv().as_bytes())?;
        let json = serde_json::to_string_pretty(self).expect("report serializes");
        crate::fsutil::write_atomic(&dir.join("report.json"), json.as_bytes())?;
        self.write_plots(dir)
    }

    /// `cr_dac_vs_latency.png` where configurations differ only in the planner's latency: CR
    /// and DAC against the latency, per split: the price of each millisecond.
    fn write_latency_plot(&self, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
        use crate::plot::line_png;
        // (configuration without latency, split, metric) -> [(latency ms, value)].
        type Curve = Vec<(f64, f64)>;
        let mut curves: BTreeMap<(String, String, &str), Curve> = BTreeMap::new();
        for (label, by) in &self.summary {
            let Some(c) = self.configs.get(label) else {
                continue;
            };
            let Some(ms) = c.latency_ms() else {
                continue;
            };
            let base = crate::eval::Config {
                latency_us: None,
                ..c.clone()
            }
            .label();
            for split in ["id", "ood"] {
                if let Some(s) = by.get(split) {
                    for (metric, v) in [("CR", s.collision_rate), ("DAC", s.dac)] {
                        curves
                            .entry((base.clone(), split.to_uppercase(), metric))
                            .or_default()
                            .push((ms, 100.0 * v));
                    }
                }
            }
        }
        curves.retain(|_, points| points.len() >= 2);
        if curves.is_empty() {
            return Ok(Vec::new());
        }
        let labels: Vec<String> = curves
            .keys()
            .map(|(b, sp, m)| format!("{m} {sp} {b}"))
            .collect();
        let points: Vec<Vec<(f64, f64)>> = curves
            .values()
            .map(|p| {
                let mut p = p.clone();
                p.sort_by(|a, b| a.0.total_cmp(&b.0));
                p
            })
            .collect();
        let lines = crate::plot::palette_lines(&labels, &points);
        let p = dir.join("cr_dac_vs_latency.png");
        line_png(
            &p,
            "CR and DAC against the planner's latency",
            "latency [ms] (simulated time)",
            "share of episodes [%]",
            &lines,
            false,
        )?;
        Ok(vec![p])
    }

    /// The PNGs: `outcomes_<configuration>.png`, the outcome shares per scenario category of
    /// each configuration; and where models were evaluated, `<metric>_vs_nfe.png` for CR, DAC,
    /// RP, J_seq and J_exec, one line per solver and split (the expert has no NFE, so it is
    /// left out of them). Returns the paths written.
    pub fn write_plots(&self, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
        use crate::plot::{Stack, line_png, stacked_bars_png};
        let mut written = Vec::new();
        for (label, by) in &self.by_category {
            let groups: Vec<String> = by.keys().cloned().collect();
            let values: Vec<Vec<f64>> = OUTCOME_LAYERS
                .iter()
                .map(|(_, f, _)| by.values().map(|s| 100.0 * f(s)).collect())
                .collect();
            let layers: Vec<Stack<'_>> = OUTCOME_LAYERS
                .iter()
                .zip(&values)
                .map(|((label, _, color), values)| Stack {
                    label,
                    values,
                    color: *color,
                })
                .collect();
            let p = dir.join(format!("outcomes_{label}.png"));
            stacked_bars_png(
                &p,
                &format!("{label}: outcomes by category"),
                "share of episodes [%]",
                &groups,
                &layers,
            )?;
            written.push(p);
        }
        written.extend(self.write_latency_plot(dir)?);
        // (solver, split) -> [(nfe, summary)], in NFE order; a latency sweep has its own plot.
        let mut curves: BTreeMap<(String, String), Vec<(usize, &Summary)>> = BTreeMap::new();
        for (label, by) in &self.summary {
            let Some(c) = self.configs.get(label) else {
                continue;
            };
            let (Some(solver), Some(nfe), None | Some(0)) = (c.solver, c.nfe, c.latency_us) else {
                continue;
            };
            for split in ["id", "ood"] {
                if let Some(s) = by.get(split) {
                    curves
                        .entry((solver.as_str().to_owned(), split.to_uppercase()))
                        .or_default()
                        .push((nfe, s));
                }
            }
        }
        if curves.is_empty() {
            return Ok(written);
        }
        type Metric = (&'static str, &'static str, fn(&Summary) -> Option<f64>);
        let metrics: [Metric; 5] = [
            ("cr", "CR [%]", |s| Some(100.0 * s.collision_rate)),
            ("dac", "DAC [%]", |s| Some(100.0 * s.dac)),
            ("rp", "RP [%]", |s| Some(100.0 * s.route_progress)),
            ("jseq", "J_seq [m/s^3]", |s| s.j_seq),
            ("jexec", "J_exec [m/s^3]", |s| s.j_exec),
        ];
        for (file, name, f) in metrics {
            let labels: Vec<String> = curves.keys().map(|(s, sp)| format!("{s} {sp}")).collect();
            let points: Vec<Vec<(f64, f64)>> = curves
                .values()
                .map(|c| {
                    let mut c: Vec<(f64, f64)> = c
                        .iter()
                        .filter_map(|(n, s)| f(s).map(|v| (*n as f64, v)))
                        .collect();
                    c.sort_by(|a, b| a.0.total_cmp(&b.0));
                    c
                })
                .collect();
            let lines = crate::plot::palette_lines(&labels, &points);
            let p = dir.join(format!("{file}_vs_nfe.png"));
            line_png(
                &p,
                &format!("{name} against NFE"),
                "NFE",
                name,
                &lines,
                false,
            )?;
            written.push(p);
        }
        Ok(written)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::{Config, EvalDriver};
    use crate::metrics::EpisodeMetrics;
    use crate::model::Solver;
    use crate::sim::OutcomeKind;

    fn episode(outcome: OutcomeKind) -> EpisodeMetrics {
        EpisodeMetrics {
            outcome,
            cause: None,
            collision: outcome == OutcomeKind::Collision,
            at_fault: None,
            dac_ok: true,
            route_progress: 0.5,
            j_seq: Default::default(),
            j_exec: Default::default(),
            consistency_accel: Default::default(),
            consistency_kappa: Default::default(),
            comfort: Default::default(),
            steps: 10,
        }
    }

    #[test]
    fn plots_show_each_configurations_outcomes_and_each_metric_against_nfe() {
        let mut r = Report {
            dirs: vec![],
            episodes: 0,
            summary: BTreeMap::new(),
            by_category: BTreeMap::new(),
            failures: BTreeMap::new(),
            configs: BTreeMap::new(),
        };
        let configs = [
            (None, None, EvalDriver::Expert),
            (Some(Solver::Euler), Some(1), EvalDriver::Model),
            (Some(Solver::Euler), Some(10), EvalDriver::Model),
            (Some(Solver::Heun), Some(10), EvalDriver::Model),
        ];
        for (solver, nfe, driver) in configs {
            let c = Config {
                driver,
                solver,
                nfe,
                latency_us: None,
            };
            let eps = [
                episode(OutcomeKind::Success),
                episode(OutcomeKind::Collision),
                episode(OutcomeKind::Timeout),
            ];
            let s = Summary::of(&eps);
            r.episodes += eps.len();
            r.summary.insert(
                c.label(),
                [("id".to_owned(), s.clone()), ("ood".to_owned(), s.clone())].into(),
            );
            r.by_category.insert(
                c.label(),
                [("street".to_owned(), s.clone()), ("highway".to_owned(), s)].into(),
            );
            r.configs.insert(c.label(), c);
        }
        let dir = tempfile::tempdir().expect("tempdir");
        let written = r.write_plots(dir.path()).expect("plots");
        let names: Vec<String> = written
            .iter()
            .map(|p| p.file_name().expect("name").to_string_lossy().into_owned())
            .collect();
        assert_eq!(
            names,
            [
                "outcomes_expert.png",
                "outcomes_model-euler-nfe1.png",
                "outcomes_model-euler-nfe10.png",
                "outcomes_model-heun-nfe10.png",
                "cr_vs_nfe.png",
                "dac_vs_nfe.png",
                "rp_vs_nfe.png",
                "jseq_vs_nfe.png",
                "jexec_vs_nfe.png",
            ]
        );
        for p in &written {
            assert_eq!(&std::fs::read(p).expect("png")[1..4], b"PNG");
        }
    }
}

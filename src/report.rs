//! `flowsim report DIR...`: merges the records of evaluation folders (shards of one evaluation,
//! or evaluations of several configurations) into the paper's Table 3 layout: rows are the
//! metrics, columns are configuration x split, with the paper's numbers beside them; then the
//! breakdown by scenario category and by failure cause. Markdown, CSV and JSON.
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::eval::{EpisodeRecord, EvalSettings};
use crate::metrics::Summary;
use crate::metrics::interval::{PairedDifference, paired_difference};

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

/// One folder to read, optionally under a name (`NAME=DIR`): a named folder's configurations are
/// labelled `NAME-<configuration>`, so that two models evaluated under the same configuration
/// can be compared side by side and paired.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Input {
    pub name: Option<String>,
    pub dir: PathBuf,
}

impl std::str::FromStr for Input {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.split_once('=') {
            Some((name, dir)) if !name.contains('/') => {
                if name.is_empty()
                    || !name
                        .chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.')
                {
                    return Err(format!(
                        "{s}: a folder's name (before =) is letters, digits, _ and . only"
                    ));
                }
                Ok(Input {
                    name: Some(name.to_owned()),
                    dir: PathBuf::from(dir),
                })
            }
            _ => Ok(Input {
                name: None,
                dir: PathBuf::from(s),
            }),
        }
    }
}

impl Input {
    fn label(&self, config: &crate::eval::Config) -> String {
        match &self.name {
            Some(n) => format!("{n}-{}", config.label()),
            None => config.label(),
        }
    }
}

/// A candidate's rates minus the reference's on the episodes both hold, per split.
#[derive(Debug, Clone, Serialize)]
pub struct Paired {
    pub reference: String,
    pub candidate: String,
    pub split: String,
    pub episodes: u64,
    /// Rate name ([`crate::metrics::RATES`]) -> difference with its 95% interval.
    pub differences: BTreeMap<String, PairedDifference>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub dirs: Vec<PathBuf>,
    pub episodes: usize,
    /// The stratified sample the records were restricted to (`--sample`), if any.
    pub sample: Option<usize>,
    /// Configuration label -> split (`id`, `ood`, `all`) -> table.
    pub summary: BTreeMap<String, BTreeMap<String, Summary>>,
    /// Configuration label -> category -> table.
    pub by_category: BTreeMap<String, BTreeMap<String, Summary>>,
    /// Configuration label -> cause (`collision car`, `timeout`, ...) -> episodes.
    pub failures: BTreeMap<String, BTreeMap<String, u64>>,
    /// Every other configuration against the first of the first folder, on shared episodes.
    pub paired: Vec<Paired>,
    /// Configuration label -> configuration (driver, solver, NFE), for the plots.
    #[serde(skip)]
    pub configs: BTreeMap<String, crate::eval::Config>,
}

/// Reads `episodes.jsonl` of every folder. Shards of one evaluation merge; folders whose
/// settings differ in anything but the shard must evaluate different configurations.
pub fn read(dirs: &[PathBuf]) -> Result<Report, ReportError> {
    let inputs: Vec<Input> = dirs
        .iter()
        .map(|d| Input {
            name: None,
            dir: d.clone(),
        })
        .collect();
    read_inputs(&inputs, None)
}

/// [`read`] over named or plain folders; with `sample` = (project root, K), only the episodes
/// of the stratified sample of K of each folder's selection count ([`crate::eval::sample`]), so
/// a full evaluation and a screening run compare on the same initial conditions.
pub fn read_inputs(
    inputs: &[Input],
    sample: Option<(&Path, usize)>,
) -> Result<Report, ReportError> {
    let input_err = |e: crate::eval::EvalError| ReportError::Input(e.to_string());
    let mut records: BTreeMap<(String, String, usize), EpisodeRecord> = BTreeMap::new();
    // Labels in the order first met: the first is the paired comparison's reference.
    let mut order: Vec<String> = Vec::new();
    let mut settings: Vec<(&Input, EvalSettings)> = Vec::new();
    for input in inputs {
        let d = &input.dir;
        let s = crate::eval::read_settings(d)
            .map_err(input_err)?
            .ok_or_else(|| {
                ReportError::Input(format!(
                    "{}: no evaluation results (no eval.json)",
                    d.display()
                ))
            })?;
        let keep = match sample {
            Some((root, k)) => {
                let sampled = EvalSettings {
                    sample: Some(k),
                    ..s.clone()
                };
                let scenarios = sampled.scenarios(root).map_err(input_err)?;
                sampled.sampled(&scenarios).map_err(input_err)?
            }
            None => None,
        };
        let jsonl = d.join("episodes.jsonl");
        let text = std::fs::read_to_string(&jsonl).map_err(|e| {
            ReportError::Input(format!(
                "{}: {e} (has the evaluation finished?)",
                jsonl.display()
            ))
        })?;
        let mut configs_here = std::collections::BTreeSet::new();
        for (i, line) in text.lines().enumerate() {
            let r: EpisodeRecord = serde_json::from_str(line)
                .map_err(|e| ReportError::Input(format!("{}:{}: {e}", jsonl.display(), i + 1)))?;
            if keep
                .as_ref()
                .is_some_and(|set| !set.contains(&(r.scenario.clone(), r.init)))
            {
                continue;
            }
            configs_here.insert(r.config.clone());
            records.insert((input.label(&r.config), r.scenario.clone(), r.init), r);
        }
        for c in &configs_here {
            let label = input.label(c);
            if !order.contains(&label) {
                order.push(label);
            }
        }
        for (other_input, other) in &settings {
            if other_input.name != input.name {
                continue;
            }
            // Shards and samples of one evaluation are parts of one whole.
            let same_but_part = crate::eval::same_settings(
                &EvalSettings {
                    shard: s.shard,
                    sample: s.sample,
                    ..other.clone()
                },
                &s,
            );
            let configs_overlap = other
                .configs()
                .ok()
                .zip(s.configs().ok())
                .is_some_and(|(a, b)| a.iter().any(|c| b.contains(c)));
            if !same_but_part && configs_overlap {
                return Err(ReportError::Input(format!(
                    "{} and {} evaluate the same configuration with different settings (name them to compare: A={} B={})",
                    other_input.dir.display(),
                    d.display(),
                    other_input.dir.display(),
                    d.display()
                )));
            }
        }
        settings.push((input, s));
    }
    if records.is_empty() {
        return Err(ReportError::Input(
            "no episodes in the given folders".to_owned(),
        ));
    }
    let mut by_cat: BTreeMap<String, BTreeMap<String, Vec<crate::metrics::EpisodeMetrics>>> =
        BTreeMap::new();
    let mut failures: BTreeMap<String, BTreeMap<String, u64>> = BTreeMap::new();
    let mut configs = BTreeMap::new();
    for ((label, _, _), r) in &records {
        configs.insert(label.clone(), r.config.clone());
        by_cat
            .entry(label.clone())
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
                .entry(label.clone())
                .or_default()
                .entry(cause)
                .or_default() += 1;
        }
    }
    Ok(Report {
        dirs: inputs.iter().map(|i| i.dir.clone()).collect(),
        episodes: records.len(),
        sample: sample.map(|(_, k)| k),
        summary: crate::eval::summarize_labelled(
            records.iter().map(|((label, _, _), r)| (label.clone(), r)),
        ),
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
        paired: paired(&records, &order),
        configs,
    })
}

/// Every configuration after the first in `order` against the first, per split, on the
/// (scenario, init) pairs both hold.
fn paired(
    records: &BTreeMap<(String, String, usize), EpisodeRecord>,
    order: &[String],
) -> Vec<Paired> {
    let Some((reference, candidates)) = order.split_first() else {
        return Vec::new();
    };
    let of = |label: &str| -> BTreeMap<(&str, usize), &EpisodeRecord> {
        records
            .iter()
            .filter(|((l, _, _), _)| l == label)
            .map(|((_, s, i), r)| ((s.as_str(), *i), r))
            .collect()
    };
    let base = of(reference);
    let mut out = Vec::new();
    for c in candidates {
        let cand = of(c);
        let shared: Vec<(&EpisodeRecord, &EpisodeRecord)> = base
            .iter()
            .filter_map(|(k, a)| cand.get(k).map(|b| (*a, *b)))
            // Rates are of the episodes that ran: a pair is compared where both did.
            .filter(|(a, b)| a.metrics.ran() && b.metrics.ran())
            .collect();
        let splits = crate::scenario::Split::ALL.map(|s| s.as_str());
        for split in splits.into_iter().chain(["all"]) {
            let pairs: Vec<_> = shared
                .iter()
                .filter(|(a, _)| split == "all" || a.split.as_str() == split)
                .collect();
            if pairs.is_empty() {
                continue;
            }
            out.push(Paired {
                reference: reference.clone(),
                candidate: c.clone(),
                split: split.to_owned(),
                episodes: pairs.len() as u64,
                differences: crate::metrics::RATES
                    .iter()
                    .map(|(name, f)| {
                        (
                            (*name).to_owned(),
                            paired_difference(
                                pairs.iter().map(|(a, b)| (f(&a.metrics), f(&b.metrics))),
                            ),
                        )
                    })
                    .collect(),
            });
        }
    }
    out
}

/// The outcome shares of `outcomes_<configuration>.png`, bottom to top, with their colours.
type OutcomeLayer = (&'static str, fn(&Summary) -> f64, [u8; 3]);
/// Each outcome's share of all episodes: the drive's outcomes are shares of the episodes that
/// ran, scaled by the share that ran, so the stack sums to 100%.
const OUTCOME_LAYERS: [OutcomeLayer; 6] = [
    ("success", |s| s.success * ran_share(s), [44, 160, 44]),
    (
        "collision",
        |s| s.collision_rate * ran_share(s),
        [214, 39, 40],
    ),
    (
        "out of route",
        |s| s.out_of_route * ran_share(s),
        [255, 127, 14],
    ),
    ("timeout", |s| s.timeout * ran_share(s), [148, 103, 189]),
    ("error", |s| s.error, [127, 127, 127]),
    ("crash", |s| s.crash, [23, 23, 23]),
];

fn ran_share(s: &Summary) -> f64 {
    1.0 - s.error - s.crash
}

fn pct(v: f64) -> String {
    format!("{:.2}", 100.0 * v)
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".to_owned(), |v| format!("{v:.2}"))
}

/// A rate's cell: the share in percent, with its Wilson 95% interval where `ci`.
fn rate_cell(s: &Summary, name: &str, ci: bool) -> String {
    match s.intervals.get(name) {
        Some(r) if ci => format!(
            "{} [{:.1}, {:.1}]",
            pct(r.share),
            100.0 * r.lo,
            100.0 * r.hi
        ),
        Some(r) => pct(r.share),
        None => "-".to_owned(),
    }
}

/// A cell as the report prints it: rates in percent (with their 95% interval where `ci`),
/// means to the report's digits, "-" where absent.
fn cell_text(s: &Summary, cell: crate::metrics::Cell, ci: bool) -> String {
    use crate::metrics::Cell;
    match cell {
        Cell::Rate { name, .. } => rate_cell(s, name, ci),
        Cell::Share(v) => pct(v),
        Cell::Mean(v) => opt(v),
        Cell::Count(n) => n.to_string(),
    }
}

/// A paired difference's cell: points, signed, with its 95% interval.
fn diff_cell(d: &PairedDifference) -> String {
    format!(
        "{:+.1} [{:+.1}, {:+.1}]",
        100.0 * d.diff,
        100.0 * d.lo,
        100.0 * d.hi
    )
}

/// The metric rows of one table: (name, value per column); rates with their 95% intervals
/// where `ci` (the Markdown; the CSV gives them rows of their own).
fn rows(cols: &[(String, &Summary)], ci: bool) -> Vec<(String, Vec<String>)> {
    let m = |f: &dyn Fn(&Summary) -> String| cols.iter().map(|(_, s)| f(s)).collect::<Vec<_>>();
    let table: Vec<Vec<crate::metrics::Column>> = cols.iter().map(|(_, s)| s.columns()).collect();
    let mut out: Vec<(String, Vec<String>)> = Summary::headers()
        .into_iter()
        .enumerate()
        .map(|(i, (name, _))| {
            let cells = cols
                .iter()
                .zip(&table)
                .map(|((_, s), row)| cell_text(s, row[i].cell, ci))
                .collect();
            (name.to_owned(), cells)
        })
        .collect();
    if !ci {
        for (name, _) in crate::metrics::RATES {
            type End = fn(&crate::metrics::interval::Rate) -> f64;
            for (end, at) in [("low", (|r| r.lo) as End), ("high", |r| r.hi)] {
                out.push((
                    format!("{name} (%) 95% {end}"),
                    m(&|s| s.intervals.get(name).map_or("-".to_owned(), |r| pct(at(r)))),
                ));
            }
        }
    }
    out
}

impl Report {
    /// Columns: every configuration x split (id, ood, extra), then the paper's.
    fn table3_columns(&self) -> Vec<(String, &Summary)> {
        let mut cols = Vec::new();
        for (label, by) in &self.summary {
            for split in crate::scenario::Split::ALL.map(|s| s.as_str()) {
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
        for (i, (name, vals)) in rows(&cols, true).into_iter().enumerate() {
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
        out.push_str("\nRates in percent with their Wilson 95% intervals in brackets.\n");
        if let Some(k) = self.sample {
            out.push_str(&format!(
                "Restricted to the stratified sample of {k} initial conditions of each folder's selection (`--sample {k}`).\n"
            ));
        }
        out.push_str("\n## By category\n\n| configuration | category | episodes | success (%) | CR (%) | at-fault CR (%) | DAC (%) | RP (%) | off-drivable steps (%) | worst overshoot (m) |\n|---|---|---|---|---|---|---|---|---|---|\n");
        for (label, by) in &self.by_category {
            for (cat, s) in by {
                out.push_str(&format!(
                    "| {label} | {cat} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                    s.episodes,
                    rate_cell(s, "success", true),
                    rate_cell(s, "CR", true),
                    rate_cell(s, "at-fault CR", true),
                    rate_cell(s, "DAC", true),
                    pct(s.route_progress),
                    s.off_drivable_steps.map_or("-".to_owned(), pct),
                    opt(s.overshoot_max_mean_m)
                ));
            }
        }
        if !self.paired.is_empty() {
            out.push_str("\n## Paired differences\n\nEach candidate minus the reference (the first configuration of the first folder), on the initial conditions both hold, in percentage points with Newcombe's 95% interval for paired rates.\n\n| reference | candidate | split | episodes |");
            for (name, _) in crate::metrics::RATES {
                out.push_str(&format!(" {name} |"));
            }
            out.push_str("\n|---|---|---|---|");
            out.push_str(&"---|".repeat(crate::metrics::RATES.len()));
            out.push('\n');
            for p in &self.paired {
                out.push_str(&format!(
                    "| {} | {} | {} | {} |",
                    p.reference, p.candidate, p.split, p.episodes
                ));
                for (name, _) in crate::metrics::RATES {
                    let cell = p.differences.get(name).map_or("-".to_owned(), diff_cell);
                    out.push_str(&format!(" {cell} |"));
                }
                out.push('\n');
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
        for (name, vals) in rows(&cols, false) {
            out.push_str(&name);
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

    /// The screening curve, where folders are named by the training samples their checkpoint
    /// had seen (`report 928000=DIR 1072000=DIR ...`): `curve_{success,cr,dac}.png`, each rate
    /// over all the folder's episodes against samples seen with its Wilson 95% interval, and
    /// `curve.csv` with every point. Nothing where no folder is so named.
    fn write_curve(&self, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
        // (samples seen, the summary over all episodes), in samples order.
        let mut points: Vec<(f64, &Summary)> = self
            .summary
            .iter()
            .filter_map(|(label, by)| {
                let samples = label.split_once('-')?.0.parse::<f64>().ok()?;
                Some((samples, by.get("all")?))
            })
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        if points.is_empty() {
            return Ok(Vec::new());
        }
        let mut csv = String::from("samples_seen,episodes");
        for (name, _) in crate::metrics::RATES {
            csv.push_str(&format!(",{name} (%),{name} low,{name} high"));
        }
        csv.push('\n');
        for (samples, s) in &points {
            csv.push_str(&format!("{samples},{}", s.episodes));
            for (name, _) in crate::metrics::RATES {
                match s.intervals.get(name) {
                    Some(r) => {
                        csv.push_str(&format!(",{},{},{}", pct(r.share), pct(r.lo), pct(r.hi)))
                    }
                    None => csv.push_str(",-,-,-"),
                }
            }
            csv.push('\n');
        }
        let mut written = vec![dir.join("curve.csv")];
        crate::fsutil::write_atomic(&written[0], csv.as_bytes())?;
        for (name, file) in [("success", "success"), ("CR", "cr"), ("DAC", "dac")] {
            let at = |end: fn(&crate::metrics::interval::Rate) -> f64| -> Vec<(f64, f64)> {
                points
                    .iter()
                    .filter_map(|(x, s)| s.intervals.get(name).map(|r| (*x, 100.0 * end(r))))
                    .collect()
            };
            let series = [at(|r| r.share), at(|r| r.lo), at(|r| r.hi)];
            let labels = [
                name.to_owned(),
                format!("{name} 95% low"),
                format!("{name} 95% high"),
            ];
            let lines = crate::plot::palette_lines(&labels, &series);
            let p = dir.join(format!("curve_{file}.png"));
            crate::plot::line_png(
                &p,
                &format!("{name} against training samples seen"),
                "training samples seen",
                &format!("{name} [%] (Wilson 95% interval)"),
                &lines,
                false,
            )?;
            written.push(p);
        }
        Ok(written)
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
            // The label without its latency, its folder's name kept.
            let base = label.replacen(
                &c.label(),
                &crate::eval::Config {
                    latency_us: None,
                    ..c.clone()
                }
                .label(),
                1,
            );
            for split in crate::scenario::Split::ALL.map(|s| s.as_str()) {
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
        written.extend(self.write_curve(dir)?);
        // (solver, split) -> [(nfe, summary)], in NFE order; a latency sweep has its own plot.
        let mut curves: BTreeMap<(String, String), Vec<(usize, &Summary)>> = BTreeMap::new();
        for (label, by) in &self.summary {
            let Some(c) = self.configs.get(label) else {
                continue;
            };
            let (Some(solver), Some(nfe), None | Some(0)) = (c.solver, c.nfe, c.latency_us) else {
                continue;
            };
            for split in crate::scenario::Split::ALL.map(|s| s.as_str()) {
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
    use crate::eval::{Config, DriverKind};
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
            ..EpisodeMetrics::not_run(outcome, None)
        }
    }

    fn empty_report() -> Report {
        Report {
            dirs: vec![],
            episodes: 0,
            sample: None,
            paired: Vec::new(),
            summary: BTreeMap::new(),
            by_category: BTreeMap::new(),
            failures: BTreeMap::new(),
            configs: BTreeMap::new(),
        }
    }

    #[test]
    fn plots_show_each_configurations_outcomes_and_each_metric_against_nfe() {
        let mut r = empty_report();
        let configs = [
            (None, None, DriverKind::Expert),
            (Some(Solver::Euler), Some(1), DriverKind::Model),
            (Some(Solver::Euler), Some(10), DriverKind::Model),
            (Some(Solver::Heun), Some(10), DriverKind::Model),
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
                [crate::scenario::Split::Id, crate::scenario::Split::Ood]
                    .map(|sp| (sp.as_str().to_owned(), s.clone()))
                    .into(),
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

    #[test]
    fn folders_named_by_samples_seen_make_a_screening_curve_with_intervals() {
        let mut r = empty_report();
        // Two checkpoints, and a reference whose name is not a number: left off the curve.
        for (name, successes) in [("shipped", 1), ("2000", 2), ("1000", 1)] {
            let eps: Vec<EpisodeMetrics> = (0..4)
                .map(|k| {
                    episode(if k < successes {
                        OutcomeKind::Success
                    } else {
                        OutcomeKind::Collision
                    })
                })
                .collect();
            r.summary.insert(
                format!("{name}-model-euler-nfe10"),
                [("all".to_owned(), Summary::of(&eps))].into(),
            );
        }
        let dir = tempfile::tempdir().expect("tempdir");
        let written = r.write_curve(dir.path()).expect("curve");
        assert_eq!(written.len(), 4, "{written:?}");
        let csv = std::fs::read_to_string(dir.path().join("curve.csv")).expect("csv");
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(rows.len(), 3, "{csv}");
        assert!(rows[0].starts_with("samples_seen,episodes,success (%),success low,success high"));
        // In samples order; 1 of 4 and 2 of 4 successes.
        assert!(rows[1].starts_with("1000,4,25.00,"), "{}", rows[1]);
        assert!(rows[2].starts_with("2000,4,50.00,"), "{}", rows[2]);
        for p in &written[1..] {
            assert_eq!(&std::fs::read(p).expect("png")[1..4], b"PNG");
        }
    }
}

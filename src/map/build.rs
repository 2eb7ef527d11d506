//! OSM extract -> per-scenario crop -> netconvert -> `sumo_nets/NAME.net.xml`.
use std::path::{Path, PathBuf};

use crate::osm::{BBox, OsmData};
use crate::runtime::Runtime;

use super::MapError;

/// Typemaps under `$SUMO_HOME/data/typemap`, applied in order.
pub const TYPEMAPS: &[&str] = &["osmNetconvert.typ.xml", "osmNetconvertPedestrians.typ.xml"];

/// netconvert's options for every scenario net (besides input, output and typemaps). They turn on
/// roundabout and ramp guessing, join junction clusters, keep OSM's signals, sidewalks, crossings
/// and turn lanes, and project to UTM. U-turns at dead ends are left out: traffic leaves the
/// scenario there. Traffic lights near each other are not joined (`--tls.join`): on real
/// junction complexes netconvert's joined programs run every approach in turn, cycles of 184 to
/// 476 s where a link stays red for up to 445 s (the Kingsway, Borough and Seattle fixtures),
/// so the ego waited out whole episodes at a red light; unjoined, every cycle is 90 s.
pub const NETCONVERT_OPTIONS: &[&str] = &[
    "--geometry.remove",
    "--ramps.guess",
    "--roundabouts.guess",
    "--junctions.join",
    "--tls.guess-signals",
    "--tls.discard-simple",
    "--tls.default-type",
    "static",
    "--output.street-names",
    "--osm.sidewalks",
    "--osm.crossings",
    "--osm.turn-lanes",
    "--crossings.guess",
    "--no-turnarounds",
    "--proj.utm",
    "--no-warnings",
];

/// How a scenario changes netconvert's options: the driving side, and options added to or
/// removed from [`NETCONVERT_OPTIONS`]. In a scenario file, the `[netconvert]` table.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetOptions {
    /// Left-hand traffic (netconvert's `--lefthand`).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub lefthand: bool,
    /// Options appended as given, e.g. `["--junctions.corner-detail", "5"]`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub add: Vec<String>,
    /// Options of [`NETCONVERT_OPTIONS`] left out by name (with their value), e.g.
    /// `["--osm.crossings"]`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub remove: Vec<String>,
}

impl NetOptions {
    pub fn is_default(&self) -> bool {
        *self == NetOptions::default()
    }

    /// The options netconvert runs with (besides input, output and typemaps).
    pub fn args(&self, levels: bool) -> Result<Vec<String>, String> {
        for r in &self.remove {
            if !NETCONVERT_OPTIONS.contains(&r.as_str()) || !r.starts_with("--") {
                return Err(format!(
                    "netconvert option {r:?} cannot be removed: it is not one of flowsim's ({})",
                    NETCONVERT_OPTIONS
                        .iter()
                        .filter(|o| o.starts_with("--"))
                        .copied()
                        .collect::<Vec<_>>()
                        .join(" ")
                ));
            }
        }
        let mut out = Vec::new();
        let mut skipping = false;
        for o in NETCONVERT_OPTIONS {
            if o.starts_with("--") {
                skipping = self.remove.iter().any(|r| r == o);
            }
            if !skipping {
                out.push((*o).to_owned());
            }
        }
        if self.lefthand {
            out.push("--lefthand".to_owned());
        }
        if levels {
            out.push("--osm.layer-elevation".to_owned());
            out.push(super::LEVEL_HEIGHT_M.to_string());
        }
        out.extend(self.add.iter().cloned());
        Ok(out)
    }
}

/// What one build wrote.
#[derive(Debug, Clone)]
pub struct BuildOutcome {
    pub net_path: PathBuf,
    pub bytes: usize,
    /// What the build did differently from what was asked (a retry without a step that crashed
    /// netconvert).
    pub warnings: Vec<String>,
}

/// Import steps netconvert's OSM reader can crash in on real data (a SIGSEGV in the crossing
/// import on some roundabouts); a build that crashes is retried once without them.
const OPTIONAL_STEPS: &[&str] = &["--osm.crossings", "--crossings.guess"];

/// netconvert prints this on every build: its PROJ library looks for a database that
/// `--proj.utm` does not need. It is no cause, so errors leave it out.
const PROJ_DB_NOISE: &str = "Cannot find proj.db";

fn stderr_text(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr)
        .lines()
        .filter(|l| !l.contains(PROJ_DB_NOISE))
        .collect::<Vec<_>>()
        .join("\n")
        .trim()
        .to_owned()
}

/// The passes a crop of the extract goes through before netconvert reads it, in the order they
/// run (as osm2streets lists its transforms). Each only retags, which `build_net` checks after
/// it: no node, way or road appears or goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CropPass {
    /// Bridges and tunnels without `layer` get 1 and -1 ([`OsmData::imply_layers`]).
    ImplyLayers,
    /// Crossings tagged only by kind or markings, and mid-block signals, become the crossings
    /// netconvert reads ([`OsmData::imply_crossings`]).
    ImplyCrossings,
    /// A two-way `lanes=1` road gets a lane each way ([`OsmData::split_shared_lanes`]).
    SplitSharedLanes,
}

impl CropPass {
    pub const ORDER: [CropPass; 3] = [
        CropPass::ImplyLayers,
        CropPass::ImplyCrossings,
        CropPass::SplitSharedLanes,
    ];

    /// Runs the pass; returns what it warns about.
    pub fn apply(self, crop: &mut OsmData) -> Vec<String> {
        match self {
            CropPass::ImplyLayers => {
                crop.imply_layers();
                Vec::new()
            }
            CropPass::ImplyCrossings => {
                crop.imply_crossings();
                Vec::new()
            }
            CropPass::SplitSharedLanes => crop.split_shared_lanes(),
        }
    }
}

/// Crops `osm` to `bbox`, runs netconvert on the crop with `options` and writes `out`
/// atomically. netconvert's header (timestamp and temp paths) is replaced by a fixed one, so a
/// rebuild gives the same bytes.
pub fn build_net(
    rt: &Runtime,
    scenario: &str,
    osm: &OsmData,
    osm_path: &Path,
    bbox: &BBox,
    options: &NetOptions,
    out: &Path,
) -> Result<BuildOutcome, MapError> {
    let mut crop = osm.crop_roads(bbox, osm_path)?;
    let mut warnings = Vec::new();
    for pass in CropPass::ORDER {
        let before = (crop.nodes.len(), crop.ways.len(), crop.road_count());
        warnings.extend(pass.apply(&mut crop));
        let after = (crop.nodes.len(), crop.ways.len(), crop.road_count());
        if after != before {
            return Err(MapError::CropPass {
                scenario: scenario.to_owned(),
                pass: format!("{pass:?}"),
                cause: format!(
                    "changed (nodes, ways, roads) from {before:?} to {after:?}: a pass only retags"
                ),
            });
        }
    }
    // Bridges and tunnels get their height, so that flowsim can tell their traffic from the
    // road's (a flat net, such as every Parma tile, is built exactly as before).
    let levels = crop.has_levels();
    let args = options.args(levels).map_err(|cause| MapError::Netconvert {
        scenario: scenario.to_owned(),
        status: "not run".to_owned(),
        stderr: cause,
    })?;
    let work = tempfile::Builder::new()
        .prefix("flowsim-netconvert-")
        .tempdir()
        .map_err(|source| MapError::Io {
            path: std::env::temp_dir(),
            source,
        })?;
    let crop_path = work.path().join("crop.osm.xml");
    let net_tmp = work.path().join("net.xml");
    std::fs::write(&crop_path, crop.to_xml()).map_err(|source| MapError::Io {
        path: crop_path.clone(),
        source,
    })?;
    let typemaps: Vec<String> = TYPEMAPS
        .iter()
        .map(|t| {
            rt.sumo_home
                .join("data")
                .join("typemap")
                .join(t)
                .display()
                .to_string()
        })
        .collect();
    let run = |args: &[String]| {
        rt.sumo_command("netconvert")
            .current_dir(work.path())
            .args([
                "--osm-files",
                "crop.osm.xml",
                "--output-file",
                "net.xml",
                "--type-files",
            ])
            .arg(typemaps.join(","))
            .args(args)
            .output()
            .map_err(|source| MapError::Io {
                path: rt.sumo_tool("netconvert"),
                source,
            })
    };
    let mut output = run(&args)?;
    let crashed = |o: &std::process::Output| o.status.code().is_none();
    if crashed(&output) && OPTIONAL_STEPS.iter().any(|s| args.iter().any(|a| a == s)) {
        let fewer: Vec<String> = args
            .iter()
            .filter(|a| !OPTIONAL_STEPS.contains(&a.as_str()))
            .cloned()
            .collect();
        warnings.push(format!(
            "netconvert crashed ({}) with {}; built again without them: the net has no pedestrian crossings from OSM",
            output.status,
            OPTIONAL_STEPS.join(" and ")
        ));
        output = run(&fewer)?;
    }
    if !output.status.success() {
        let status = if crashed(&output) {
            format!("crashed: {}", output.status)
        } else {
            output.status.to_string()
        };
        return Err(MapError::Netconvert {
            scenario: scenario.to_owned(),
            status,
            stderr: stderr_text(&output),
        });
    }
    let mut text = std::fs::read_to_string(&net_tmp).map_err(|source| MapError::Io {
        path: net_tmp.clone(),
        source,
    })?;
    let patch = stop_controlled_junctions(&crop, &text).map_err(|cause| MapError::NotSumoNet {
        path: net_tmp.clone(),
        cause,
    })?;
    if !patch.is_empty() {
        text = apply_node_types(rt, scenario, work.path(), &patch)?;
    }
    let source = osm_path.file_name().map_or_else(
        || "the extract".to_owned(),
        |f| format!("osm/{}", f.to_string_lossy()),
    );
    let text = normalize_header(&text, scenario, &source, bbox);
    crate::fsutil::write_atomic(out, text.as_bytes()).map_err(|source| MapError::Io {
        path: out.to_owned(),
        source,
    })?;
    Ok(BuildOutcome {
        net_path: out.to_owned(),
        bytes: text.len(),
        warnings,
    })
}

/// A junction whose type netconvert's OSM import leaves as priority but OSM's stop signs make a
/// stop junction: (net junction id, x, y, SUMO node type).
type NodeTypePatch = Vec<(String, f64, f64, &'static str)>;

/// netconvert's OSM reader ignores `highway=stop`. A stop sign belongs to the nearest junction
/// node along its way (within 25 m); a junction whose every arm has one becomes `allway_stop`,
/// one with some becomes `priority_stop`.
fn stop_controlled_junctions(crop: &OsmData, net_text: &str) -> Result<NodeTypePatch, String> {
    use std::collections::BTreeMap;
    const SIGN_REACH_M: f64 = 25.0;
    let mut ways_at: BTreeMap<i64, usize> = BTreeMap::new();
    for w in crop
        .ways
        .values()
        .filter(|w| w.tags.contains_key("highway"))
    {
        for (k, n) in w.node_ids.iter().enumerate() {
            // An arm is a way leaving the node: an end node has one, an inner node two.
            *ways_at.entry(*n).or_default() += if k == 0 || k + 1 == w.node_ids.len() {
                1
            } else {
                2
            };
        }
    }
    let dist_m = |a: i64, b: i64| -> f64 {
        let (Some(p), Some(q)) = (crop.nodes.get(&a), crop.nodes.get(&b)) else {
            return f64::INFINITY;
        };
        let dy = (p.lat_deg - q.lat_deg) * crate::osm::M_PER_DEG_LAT;
        let dx = (p.lon_deg - q.lon_deg) * crate::osm::M_PER_DEG_LAT * p.lat_deg.to_radians().cos();
        dx.hypot(dy)
    };
    let mut stopped: BTreeMap<i64, usize> = BTreeMap::new();
    for w in crop
        .ways
        .values()
        .filter(|w| w.tags.contains_key("highway"))
    {
        for (k, n) in w.node_ids.iter().enumerate() {
            if crop
                .nodes
                .get(n)
                .and_then(|node| node.tags.get("highway"))
                .map(String::as_str)
                != Some("stop")
            {
                continue;
            }
            let junction = w
                .node_ids
                .iter()
                .enumerate()
                .filter(|(i, j)| *i != k && ways_at.get(j).copied().unwrap_or(0) >= 3)
                .map(|(_, j)| (dist_m(*n, *j), *j))
                .filter(|(d, _)| *d <= SIGN_REACH_M)
                .min_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((_, j)) = junction {
                *stopped.entry(j).or_default() += 1;
            }
        }
    }
    if stopped.is_empty() {
        return Ok(Vec::new());
    }
    let raw = super::net::RawNet::parse(net_text)?;
    let mut patch = Vec::new();
    for (osm_id, signs) in stopped {
        let id = osm_id.to_string();
        // --junctions.join renames merged nodes "cluster_<id>_<id>...".
        let found = raw.junctions.iter().find(|j| {
            j.id == id || (j.id.starts_with("cluster") && j.id.split(['_', '#']).any(|t| t == id))
        });
        if let Some(j) = found {
            let kind = if signs >= ways_at.get(&osm_id).copied().unwrap_or(usize::MAX) {
                "allway_stop"
            } else {
                "priority_stop"
            };
            patch.push((j.id.clone(), j.x, j.y, kind));
        }
    }
    patch.sort_by(|a, b| a.0.cmp(&b.0));
    patch.dedup_by(|a, b| a.0 == b.0);
    Ok(patch)
}

/// Rewrites the types of `patch`'s junctions with a second netconvert pass over the net.
fn apply_node_types(
    rt: &Runtime,
    scenario: &str,
    work: &Path,
    patch: &NodeTypePatch,
) -> Result<String, MapError> {
    let mut nodes = String::from("<nodes>\n");
    for (id, x, y, kind) in patch {
        nodes.push_str(&format!(
            "  <node id=\"{}\" x=\"{x}\" y=\"{y}\" type=\"{kind}\"/>\n",
            crate::osm::xml_escape(id)
        ));
    }
    nodes.push_str("</nodes>\n");
    let nod = work.join("stops.nod.xml");
    std::fs::write(&nod, nodes).map_err(|source| MapError::Io {
        path: nod.clone(),
        source,
    })?;
    let output = rt
        .sumo_command("netconvert")
        .current_dir(work)
        .args([
            "--sumo-net-file",
            "net.xml",
            "--node-files",
            "stops.nod.xml",
            "--output-file",
            "net2.xml",
            "--no-warnings",
        ])
        .output()
        .map_err(|source| MapError::Io {
            path: rt.sumo_tool("netconvert"),
            source,
        })?;
    if !output.status.success() {
        return Err(MapError::Netconvert {
            scenario: scenario.to_owned(),
            status: output.status.to_string(),
            stderr: stderr_text(&output),
        });
    }
    let out = work.join("net2.xml");
    std::fs::read_to_string(&out).map_err(|source| MapError::Io { path: out, source })
}

/// Replaces netconvert's leading comment (it holds a timestamp and the temp paths) with a fixed
/// description of how the net was made.
fn normalize_header(text: &str, scenario: &str, source: &str, bbox: &BBox) -> String {
    // netconvert's comment follows the XML declaration directly.
    let prolog_end = text.find("?>").map_or(0, |p| p + 2);
    let body = match text[prolog_end..]
        .trim_start()
        .strip_prefix("<!--")
        .and_then(|rest| rest.find("-->").map(|e| (rest, e)))
    {
        Some((rest, e)) => format!("{}{}", &text[..prolog_end], &rest[e + 3..]),
        None => text.to_owned(),
    };
    let header = format!(
        "<!-- flowsim map build: scenario {scenario}, {source} cropped to bbox {bbox}, netconvert options {} with typemaps {} -->\n",
        // XML comments may not hold "--": name the options without their dashes.
        NETCONVERT_OPTIONS
            .iter()
            .map(|o| o.trim_start_matches('-'))
            .collect::<Vec<_>>()
            .join(" "),
        TYPEMAPS.join(",")
    );
    match body.find("?>") {
        Some(p) => format!(
            "{}\n{}{}",
            &body[..p + 2],
            header,
            body[p + 2..].trim_start_matches(['\n', '\r'])
        ),
        None => format!("{header}{body}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_crop_passes_retag_in_order_and_add_or_drop_nothing() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6">
  <node id="1" lat="44.80" lon="10.32"/>
  <node id="2" lat="44.80" lon="10.33"><tag k="crossing" v="zebra"/></node>
  <node id="3" lat="44.80" lon="10.34"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="residential"/><tag k="lanes" v="1"/><tag k="bridge" v="yes"/></way>
</osm>"#;
        let mut crop = OsmData::parse_xml(xml).expect("parses");
        let counts = |c: &OsmData| (c.nodes.len(), c.ways.len(), c.road_count());
        let before = counts(&crop);
        let mut warnings = Vec::new();
        for pass in CropPass::ORDER {
            warnings.extend(pass.apply(&mut crop));
            assert_eq!(counts(&crop), before, "{pass:?}");
        }
        let way = &crop.ways[&10];
        assert_eq!(way.tags["layer"], "1");
        assert_eq!(way.tags["lanes"], "2");
        assert_eq!(crop.nodes[&2].tags["highway"], "crossing");
        assert_eq!(warnings.len(), 1, "{warnings:?}");
    }

    #[test]
    fn a_scenario_adds_and_removes_netconvert_options_and_an_unknown_removal_is_named() {
        let o = NetOptions {
            lefthand: true,
            add: vec!["--junctions.corner-detail".into(), "5".into()],
            remove: vec!["--osm.crossings".into(), "--tls.default-type".into()],
        };
        let args = o.args(true).expect("args");
        assert!(!args.iter().any(|a| a == "--osm.crossings"));
        // A removed option takes its value with it.
        assert!(
            !args
                .iter()
                .any(|a| a == "--tls.default-type" || a == "static")
        );
        assert!(args.iter().any(|a| a == "--osm.sidewalks"));
        assert!(args.ends_with(&["--junctions.corner-detail".to_owned(), "5".to_owned()]));
        assert!(args.contains(&"--lefthand".to_owned()));
        assert!(args.contains(&"--osm.layer-elevation".to_owned()));
        let bad = NetOptions {
            remove: vec!["--bogus".into()],
            ..Default::default()
        };
        let err = bad.args(false).expect_err("refused");
        assert!(
            err.contains("\"--bogus\"") && err.contains("--osm.crossings"),
            "{err}"
        );
        assert_eq!(
            NetOptions::default().args(false).expect("args"),
            NETCONVERT_OPTIONS
        );
    }
}

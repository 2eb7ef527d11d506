//! OpenStreetMap data: read XML or PBF, crop to a bounding box, write XML, and the generator of
//! the shipped Parma extract (`synth`).
//!
//! Output is deterministic: nodes and ways are kept in id order and tags in key order.
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub mod driving;
pub mod pbf;
pub mod speed;

/// Metres per degree of latitude near 45 N (the local flat-earth scale of small extracts).
pub const M_PER_DEG_LAT: f64 = 111_132.954;

#[derive(Debug, thiserror::Error)]
pub enum OsmError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not OSM XML: {cause}")]
    NotOsm { path: PathBuf, cause: String },
    #[error("{path}: {cause}")]
    Pbf { path: PathBuf, cause: String },
    #[error("{path}: holds no roads (no way tagged highway=*)")]
    NoRoads { path: PathBuf },
    #[error("{path}: bbox {bbox} (W,S,E,N) lies outside the extract's data, which spans {extent}")]
    BboxOutside {
        path: PathBuf,
        bbox: BBox,
        extent: String,
    },
    #[error("bad bbox {0:?}: expected W,S,E,N in degrees with W<E and S<N")]
    BadBbox(String),
}

/// A longitude/latitude box in degrees.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BBox {
    pub west_deg: f64,
    pub south_deg: f64,
    pub east_deg: f64,
    pub north_deg: f64,
}

impl BBox {
    pub fn contains(&self, lon_deg: f64, lat_deg: f64) -> bool {
        (self.west_deg..=self.east_deg).contains(&lon_deg)
            && (self.south_deg..=self.north_deg).contains(&lat_deg)
    }

    pub fn to_array(self) -> [f64; 4] {
        [self.west_deg, self.south_deg, self.east_deg, self.north_deg]
    }

    pub fn from_array(a: [f64; 4]) -> Result<Self, OsmError> {
        let [w, s, e, n] = a;
        if !(w < e
            && s < n
            && (-180.0..=180.0).contains(&w)
            && (-180.0..=180.0).contains(&e)
            && (-90.0..=90.0).contains(&s)
            && (-90.0..=90.0).contains(&n))
        {
            return Err(OsmError::BadBbox(format!("{w},{s},{e},{n}")));
        }
        Ok(Self {
            west_deg: w,
            south_deg: s,
            east_deg: e,
            north_deg: n,
        })
    }
}

impl std::str::FromStr for BBox {
    type Err = OsmError;
    fn from_str(s: &str) -> Result<Self, OsmError> {
        let parts: Vec<f64> = s
            .split(',')
            .map(|p| p.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| OsmError::BadBbox(s.to_owned()))?;
        let arr: [f64; 4] = parts
            .try_into()
            .map_err(|_| OsmError::BadBbox(s.to_owned()))?;
        Self::from_array(arr)
    }
}

impl std::fmt::Display for BBox {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{:.7},{:.7},{:.7},{:.7}",
            self.west_deg, self.south_deg, self.east_deg, self.north_deg
        )
    }
}

pub type Tags = BTreeMap<String, String>;

#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub lat_deg: f64,
    pub lon_deg: f64,
    pub tags: Tags,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Way {
    pub node_ids: Vec<i64>,
    pub tags: Tags,
}

/// Nodes and ways (relations are not used by the road pipeline and are dropped).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OsmData {
    pub nodes: BTreeMap<i64, Node>,
    pub ways: BTreeMap<i64, Way>,
    /// What reading it found wrong but could work around (ways that name missing nodes).
    pub warnings: Vec<String>,
}

impl OsmData {
    pub fn road_count(&self) -> usize {
        self.ways
            .values()
            .filter(|w| w.tags.contains_key("highway"))
            .count()
    }

    /// The box around every node.
    pub fn extent(&self) -> Option<BBox> {
        let mut it = self.nodes.values();
        let first = it.next()?;
        let mut b = BBox {
            west_deg: first.lon_deg,
            south_deg: first.lat_deg,
            east_deg: first.lon_deg,
            north_deg: first.lat_deg,
        };
        for n in it {
            b.west_deg = b.west_deg.min(n.lon_deg);
            b.east_deg = b.east_deg.max(n.lon_deg);
            b.south_deg = b.south_deg.min(n.lat_deg);
            b.north_deg = b.north_deg.max(n.lat_deg);
        }
        Some(b)
    }

    /// Keeps the ways with at least one node inside `bbox`, complete (with all their nodes, also
    /// those outside), and the tagged nodes inside. netconvert then sees whole roads, and a
    /// scenario's boundary roads keep their full shape.
    pub fn crop(&self, bbox: &BBox) -> OsmData {
        let inside = |id: &i64| {
            self.nodes
                .get(id)
                .is_some_and(|n| bbox.contains(n.lon_deg, n.lat_deg))
        };
        let ways: BTreeMap<i64, Way> = self
            .ways
            .iter()
            .filter(|(_, w)| w.node_ids.iter().any(inside))
            .map(|(id, w)| (*id, w.clone()))
            .collect();
        let mut keep: BTreeSet<i64> = ways
            .values()
            .flat_map(|w| w.node_ids.iter().copied())
            .collect();
        keep.extend(
            self.nodes
                .iter()
                .filter(|(id, n)| !n.tags.is_empty() && inside(id))
                .map(|(id, _)| *id),
        );
        let nodes = keep
            .into_iter()
            .filter_map(|id| self.nodes.get(&id).map(|n| (id, n.clone())))
            .collect();
        OsmData {
            nodes,
            ways,
            warnings: self.warnings.clone(),
        }
    }

    /// Gives a bridge without a `layer` tag layer 1 and a tunnel without one layer -1, the
    /// usual reading of OSM (netconvert reads only `layer`). Returns how many ways it tagged.
    pub fn imply_layers(&mut self) -> usize {
        let mut n = 0;
        for w in self.ways.values_mut() {
            if w.tags.contains_key("layer") || !w.tags.contains_key("highway") {
                continue;
            }
            let yes = |k: &str| w.tags.get(k).is_some_and(|v| v != "no");
            let layer = if yes("bridge") {
                "1"
            } else if yes("tunnel") {
                "-1"
            } else {
                continue;
            };
            w.tags.insert("layer".to_owned(), layer.to_owned());
            n += 1;
        }
        n
    }

    /// A two-way road tagged `lanes=1` is one lane shared by both directions in OSM; netconvert
    /// gives each direction half a lane (1.6 m, narrower than a car). SUMO has no shared lanes,
    /// so such a road gets one lane each way at its type's width (`lanes=2`, the carriageway
    /// `width` dropped). Returns a warning per road changed.
    pub fn split_shared_lanes(&mut self) -> Vec<String> {
        let mut warnings = Vec::new();
        for (id, w) in &mut self.ways {
            let t = &w.tags;
            let Some(highway) = t.get("highway") else {
                continue;
            };
            let oneway = t.get("oneway").is_some_and(|v| v != "no")
                || t.get("junction")
                    .is_some_and(|v| v == "roundabout" || v == "circular")
                || highway == "motorway"
                || highway == "motorway_link";
            if oneway || t.get("lanes").map(String::as_str) != Some("1") {
                continue;
            }
            let width = t.get("width").cloned();
            w.tags.insert("lanes".to_owned(), "2".to_owned());
            w.tags.remove("width");
            warnings.push(format!(
                "way {id}: a two-way road with lanes=1{} (one shared lane in OSM) gets one lane each way at its type's width",
                width.map_or_else(String::new, |v| format!(" and width={v}"))
            ));
        }
        warnings
    }

    /// Current OSM tagging that netconvert's reader misses, in the form it reads:
    /// - a node on a road with `crossing=*` or `crossing:markings=*` but no `highway` tag (a
    ///   crossing mapped only by its kind or markings) gets `highway=crossing`;
    /// - a `highway=traffic_signals` node on a road with no junction within 25 m (a mid-block
    ///   signal, which netconvert drops as a geometry node) is a signalled pedestrian crossing:
    ///   `highway=crossing` with `crossing=traffic_signals`. Signals near a junction stay: they
    ///   are its approach signals, which `--tls.guess-signals` joins into its light.
    ///
    /// Returns how many nodes it retagged.
    pub fn imply_crossings(&mut self) -> usize {
        const APPROACH_M: f64 = 25.0;
        let mut ways_at: BTreeMap<i64, usize> = BTreeMap::new();
        for w in self
            .ways
            .values()
            .filter(|w| w.tags.contains_key("highway"))
        {
            let mut ids = w.node_ids.clone();
            ids.dedup();
            for n in ids {
                *ways_at.entry(n).or_default() += 1;
            }
        }
        let junctions: Vec<(f64, f64)> = ways_at
            .iter()
            .filter(|(_, k)| **k >= 2)
            .filter_map(|(id, _)| self.nodes.get(id).map(|n| (n.lat_deg, n.lon_deg)))
            .collect();
        let near_junction = |n: &Node| {
            let m_per_deg_lon = M_PER_DEG_LAT * n.lat_deg.to_radians().cos();
            junctions.iter().any(|(lat, lon)| {
                let dy = (lat - n.lat_deg) * M_PER_DEG_LAT;
                let dx = (lon - n.lon_deg) * m_per_deg_lon;
                dx.hypot(dy) <= APPROACH_M
            })
        };
        let mut changed = 0;
        for (id, n) in self.nodes.iter_mut() {
            if !ways_at.contains_key(id) {
                continue;
            }
            let yes = |k: &str| n.tags.get(k).is_some_and(|v| v != "no");
            match n.tags.get("highway").map(String::as_str) {
                None if yes("crossing") || yes("crossing:markings") => {
                    n.tags.insert("highway".to_owned(), "crossing".to_owned());
                    changed += 1;
                }
                Some("traffic_signals") if ways_at[id] == 1 && !near_junction(n) => {
                    n.tags.insert("highway".to_owned(), "crossing".to_owned());
                    n.tags
                        .insert("crossing".to_owned(), "traffic_signals".to_owned());
                    changed += 1;
                }
                _ => {}
            }
        }
        changed
    }

    /// Whether some road lies on another level than the ground (`layer` other than 0).
    pub fn has_levels(&self) -> bool {
        self.ways.values().any(|w| {
            w.tags.contains_key("highway")
                && w.tags
                    .get("layer")
                    .and_then(|l| l.trim().parse::<f64>().ok())
                    .is_some_and(|l| l != 0.0)
        })
    }

    /// Cuts every way at `bbox` grown by `margin_m`: a way that leaves the box ends at a new node
    /// on its edge, one that leaves and comes back becomes several ways (the first keeps the id,
    /// the others get new ones above the largest), and what lies outside is dropped with the
    /// tagged nodes there. Real extracts carry whole roads, kilometres past a small box; the clip
    /// makes the net match the box. Deterministic: new ids follow way and node order.
    pub fn clip(&self, bbox: &BBox, margin_m: f64) -> OsmData {
        let mid_lat = (bbox.south_deg + bbox.north_deg) / 2.0;
        let dlat = margin_m / M_PER_DEG_LAT;
        let dlon = margin_m / (M_PER_DEG_LAT * mid_lat.to_radians().cos().max(0.01));
        let (w, s, e, n) = (
            bbox.west_deg - dlon,
            bbox.south_deg - dlat,
            bbox.east_deg + dlon,
            bbox.north_deg + dlat,
        );
        let inside = |p: &Node| (w..=e).contains(&p.lon_deg) && (s..=n).contains(&p.lat_deg);
        let mut next_node = self.nodes.keys().next_back().copied().unwrap_or(0).max(0) + 1;
        let mut next_way = self.ways.keys().next_back().copied().unwrap_or(0).max(0) + 1;
        let mut nodes: BTreeMap<i64, Node> = BTreeMap::new();
        // A cut shared by two ways (the same segment) gets one node.
        let mut cuts: BTreeMap<(i64, i64, i64), i64> = BTreeMap::new();
        let mut ways = BTreeMap::new();
        for (id, way) in &self.ways {
            let mut pieces: Vec<Vec<i64>> = Vec::new();
            let mut piece: Vec<i64> = Vec::new();
            let pts: Vec<(i64, &Node)> = way
                .node_ids
                .iter()
                .filter_map(|k| self.nodes.get(k).map(|p| (*k, p)))
                .collect();
            if pts.len() == 1 && inside(pts[0].1) {
                piece.push(pts[0].0);
            }
            for pair in pts.windows(2) {
                let ((ka, a), (kb, b)) = (pair[0], pair[1]);
                let Some((t0, t1)) =
                    clip_segment((a.lon_deg, a.lat_deg), (b.lon_deg, b.lat_deg), (w, s, e, n))
                else {
                    pieces.push(std::mem::take(&mut piece));
                    continue;
                };
                let mut cut_at = |t: f64| -> i64 {
                    let key = (ka.min(kb), ka.max(kb), (t * 1e9).round() as i64);
                    *cuts.entry(key).or_insert_with(|| {
                        let k = next_node;
                        next_node += 1;
                        nodes.insert(
                            k,
                            Node {
                                lat_deg: a.lat_deg + (b.lat_deg - a.lat_deg) * t,
                                lon_deg: a.lon_deg + (b.lon_deg - a.lon_deg) * t,
                                tags: Tags::new(),
                            },
                        );
                        k
                    })
                };
                if t0 > 0.0 {
                    pieces.push(std::mem::take(&mut piece));
                    piece.push(cut_at(t0));
                } else if piece.is_empty() {
                    piece.push(ka);
                }
                if t1 < 1.0 {
                    piece.push(cut_at(t1));
                    pieces.push(std::mem::take(&mut piece));
                } else {
                    piece.push(kb);
                }
            }
            pieces.push(piece);
            let mut first = true;
            for p in pieces.into_iter().filter(|p| p.len() >= 2) {
                let wid = if first {
                    *id
                } else {
                    next_way += 1;
                    next_way - 1
                };
                first = false;
                for k in &p {
                    if let Some(node) = self.nodes.get(k) {
                        nodes.insert(*k, node.clone());
                    }
                }
                ways.insert(
                    wid,
                    Way {
                        node_ids: p,
                        tags: way.tags.clone(),
                    },
                );
            }
        }
        for (k, node) in &self.nodes {
            if !node.tags.is_empty() && inside(node) {
                nodes.insert(*k, node.clone());
            }
        }
        OsmData {
            nodes,
            ways,
            warnings: self.warnings.clone(),
        }
    }

    /// Like [`crop`](Self::crop), but refuses a box that catches no road.
    pub fn crop_roads(&self, bbox: &BBox, path: &Path) -> Result<OsmData, OsmError> {
        let cropped = self.crop(bbox);
        if cropped.road_count() == 0 {
            let extent = self
                .extent()
                .map_or_else(|| "empty".to_owned(), |e| e.to_string());
            return Err(OsmError::BboxOutside {
                path: path.to_owned(),
                bbox: *bbox,
                extent,
            });
        }
        Ok(cropped)
    }

    pub fn to_xml(&self) -> String {
        let mut out = String::with_capacity(64 * (self.nodes.len() + self.ways.len()) + 256);
        out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<osm version=\"0.6\" generator=\"flowsim\">\n");
        if let Some(b) = self.extent() {
            let _ = writeln!(
                out,
                " <bounds minlat=\"{:.7}\" minlon=\"{:.7}\" maxlat=\"{:.7}\" maxlon=\"{:.7}\"/>",
                b.south_deg, b.west_deg, b.north_deg, b.east_deg
            );
        }
        for (id, n) in &self.nodes {
            let _ = write!(
                out,
                " <node id=\"{id}\" version=\"1\" lat=\"{:.7}\" lon=\"{:.7}\"",
                n.lat_deg, n.lon_deg
            );
            if n.tags.is_empty() {
                out.push_str("/>\n");
            } else {
                out.push_str(">\n");
                write_tags(&mut out, &n.tags);
                out.push_str(" </node>\n");
            }
        }
        for (id, w) in &self.ways {
            let _ = writeln!(out, " <way id=\"{id}\" version=\"1\">");
            for nd in &w.node_ids {
                let _ = writeln!(out, "  <nd ref=\"{nd}\"/>");
            }
            write_tags(&mut out, &w.tags);
            out.push_str(" </way>\n");
        }
        out.push_str("</osm>\n");
        out
    }

    pub fn read_xml(path: &Path) -> Result<OsmData, OsmError> {
        let text = std::fs::read_to_string(path).map_err(|source| OsmError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::parse_xml(&text).map_err(|cause| OsmError::NotOsm {
            path: path.to_owned(),
            cause,
        })
    }

    /// Reads OSM XML or, by extension `.pbf`, OSM PBF; refuses data with no roads.
    pub fn read_roads(path: &Path) -> Result<OsmData, OsmError> {
        let data = if path.extension().is_some_and(|e| e == "pbf") {
            pbf::read(path, None)?
        } else {
            Self::read_xml(path)?
        };
        if data.road_count() == 0 {
            return Err(OsmError::NoRoads {
                path: path.to_owned(),
            });
        }
        Ok(data)
    }

    pub fn parse_xml(text: &str) -> Result<OsmData, String> {
        use quick_xml::events::Event;
        let mut reader = quick_xml::Reader::from_str(text);
        let mut data = OsmData::default();
        let mut saw_root = false;
        let mut closed = false;
        enum Cur {
            None,
            Node(i64),
            Way(i64),
            Other,
        }
        let mut cur = Cur::None;
        loop {
            let ev = reader
                .read_event()
                .map_err(|e| format!("at byte {}: {e}", reader.buffer_position()))?;
            let (e, empty) = match ev {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    match e.name().into_inner() {
                        "node" | "way" | "relation" => cur = Cur::None,
                        "osm" => closed = true,
                        _ => {}
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attr = |name: &str| -> Result<Option<String>, String> {
                for a in e.attributes() {
                    let a = a.map_err(|err| err.to_string())?;
                    if a.key.into_inner() == name {
                        return Ok(Some(
                            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                .map_err(|err| err.to_string())?
                                .into_owned(),
                        ));
                    }
                }
                Ok(None)
            };
            let need = |name: &str, tag: &str| -> Result<String, String> {
                attr(name)?.ok_or_else(|| format!("<{tag}> without {name}"))
            };
            let num = |v: String, what: &str| -> Result<f64, String> {
                v.parse::<f64>().map_err(|_| format!("bad {what} {v:?}"))
            };
            let int = |v: String, what: &str| -> Result<i64, String> {
                v.parse::<i64>().map_err(|_| format!("bad {what} {v:?}"))
            };
            match e.name().into_inner() {
                "osm" => saw_root = true,
                "node" => {
                    let id = int(need("id", "node")?, "node id")?;
                    let lat_deg = num(need("lat", "node")?, "lat")?;
                    let lon_deg = num(need("lon", "node")?, "lon")?;
                    data.nodes.insert(
                        id,
                        Node {
                            lat_deg,
                            lon_deg,
                            tags: Tags::new(),
                        },
                    );
                    cur = if empty { Cur::None } else { Cur::Node(id) };
                }
                "way" => {
                    let id = int(need("id", "way")?, "way id")?;
                    data.ways.insert(
                        id,
                        Way {
                            node_ids: Vec::new(),
                            tags: Tags::new(),
                        },
                    );
                    cur = if empty { Cur::None } else { Cur::Way(id) };
                }
                "relation" => cur = if empty { Cur::None } else { Cur::Other },
                "nd" => {
                    if let Cur::Way(id) = cur {
                        let r = int(need("ref", "nd")?, "nd ref")?;
                        if let Some(w) = data.ways.get_mut(&id) {
                            w.node_ids.push(r);
                        }
                    }
                }
                "tag" => {
                    let (k, v) = (need("k", "tag")?, need("v", "tag")?);
                    match cur {
                        Cur::Node(id) => {
                            if let Some(n) = data.nodes.get_mut(&id) {
                                n.tags.insert(k, v);
                            }
                        }
                        Cur::Way(id) => {
                            if let Some(w) = data.ways.get_mut(&id) {
                                w.tags.insert(k, v);
                            }
                        }
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        if !saw_root {
            return Err("no <osm> root element".to_owned());
        }
        if !closed {
            return Err(format!(
                "cut off: the file ends at byte {} without </osm>",
                text.len()
            ));
        }
        // Ways that reference missing nodes would break netconvert: keep only known nodes.
        let mut broken = Vec::new();
        for (id, w) in data.ways.iter_mut() {
            let before = w.node_ids.len();
            let first = w
                .node_ids
                .iter()
                .copied()
                .find(|n| !data.nodes.contains_key(n));
            w.node_ids.retain(|n| data.nodes.contains_key(n));
            if let Some(first) = first {
                broken.push((*id, before - w.node_ids.len(), first));
            }
        }
        for (id, missing, first) in broken.iter().take(5) {
            data.warnings.push(format!(
                "way {id} references {missing} node(s) the file lacks (first: {first}): it is joined across them{}",
                if data.ways[id].node_ids.len() < 2 {
                    " and, with fewer than 2 left, dropped"
                } else {
                    ""
                }
            ));
        }
        if broken.len() > 5 {
            data.warnings.push(format!(
                "{} more ways reference nodes the file lacks",
                broken.len() - 5
            ));
        }
        data.ways.retain(|_, w| w.node_ids.len() >= 2);
        Ok(data)
    }
}

fn write_tags(out: &mut String, tags: &Tags) {
    for (k, v) in tags {
        let _ = writeln!(
            out,
            "  <tag k=\"{}\" v=\"{}\"/>",
            xml_escape(k),
            xml_escape(v)
        );
    }
}

/// The part of segment a-b inside the box (w, s, e, n), as parameters 0 <= t0 <= t1 <= 1
/// along it (Liang-Barsky); `None` when it misses the box.
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    (w, s, e, n): (f64, f64, f64, f64),
) -> Option<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - w), (dx, e - a.0), (-dy, a.1 - s), (dy, n - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(lon_deg: f64, lat_deg: f64) -> Node {
        Node {
            lat_deg,
            lon_deg,
            tags: Tags::new(),
        }
    }

    #[test]
    fn clipping_cuts_ways_at_the_box_and_splits_one_that_leaves_and_returns() {
        let mut data = OsmData::default();
        // Way 1 runs west-east through the box; way 2 leaves it northwards and comes back.
        for (k, lon, lat) in [
            (1, -1.0, 0.5),
            (2, 0.5, 0.5),
            (3, 2.0, 0.5),
            (4, 0.2, 0.2),
            (5, 0.2, 3.0),
            (6, 0.8, 3.0),
            (7, 0.8, 0.2),
        ] {
            data.nodes.insert(k, node(lon, lat));
        }
        data.nodes
            .get_mut(&5)
            .expect("5")
            .tags
            .insert("highway".into(), "traffic_signals".into());
        let tags: Tags = [("highway".to_owned(), "primary".to_owned())].into();
        data.ways.insert(
            1,
            Way {
                node_ids: vec![1, 2, 3],
                tags: tags.clone(),
            },
        );
        data.ways.insert(
            2,
            Way {
                node_ids: vec![4, 5, 6, 7],
                tags,
            },
        );
        let bbox = BBox {
            west_deg: 0.0,
            south_deg: 0.0,
            east_deg: 1.0,
            north_deg: 1.0,
        };
        let clipped = data.clip(&bbox, 0.0);
        let lons = |way: &Way| -> Vec<(f64, f64)> {
            way.node_ids
                .iter()
                .map(|k| {
                    let n = &clipped.nodes[k];
                    (
                        (n.lon_deg * 1e6).round() / 1e6,
                        (n.lat_deg * 1e6).round() / 1e6,
                    )
                })
                .collect()
        };
        assert_eq!(
            lons(&clipped.ways[&1]),
            vec![(0.0, 0.5), (0.5, 0.5), (1.0, 0.5)]
        );
        assert_eq!(clipped.ways.len(), 3, "way 2 is two pieces");
        assert_eq!(lons(&clipped.ways[&2]), vec![(0.2, 0.2), (0.2, 1.0)]);
        let other = clipped
            .ways
            .keys()
            .copied()
            .find(|k| *k > 2)
            .expect("a new way");
        assert_eq!(lons(&clipped.ways[&other]), vec![(0.8, 1.0), (0.8, 0.2)]);
        assert!(
            !clipped.nodes.contains_key(&5),
            "the signal outside is gone"
        );
    }
}

//! OpenStreetMap data: read XML or PBF, crop to a bounding box, write XML, and the generator of
//! the shipped Parma extract (`synth`).
//!
//! Output is deterministic: nodes and ways are kept in id order and tags in key order.
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub mod pbf;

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
        OsmData { nodes, ways }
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
                    if matches!(e.name().into_inner(), "node" | "way" | "relation") {
                        cur = Cur::None;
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
        // Ways that reference missing nodes would break netconvert: keep only known nodes.
        for w in data.ways.values_mut() {
            w.node_ids.retain(|id| data.nodes.contains_key(id));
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

pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

//! OSM PBF input through osmpbf: keeps what lies in a bbox, with complete ways.
use std::collections::HashSet;
use std::path::Path;

use osmpbf::{Element, ElementReader};

use super::{BBox, Node, OsmData, OsmError, Tags, Way};

fn tags<'a>(it: impl Iterator<Item = (&'a str, &'a str)>) -> Tags {
    it.map(|(k, v)| (k.to_owned(), v.to_owned())).collect()
}

fn reader(path: &Path) -> Result<ElementReader<std::io::BufReader<std::fs::File>>, OsmError> {
    ElementReader::from_path(path).map_err(|e| OsmError::Pbf {
        path: path.to_owned(),
        cause: e.to_string(),
    })
}

/// Reads a PBF. With a bbox, two passes keep memory to the box: the first finds the nodes inside
/// and the ways that touch them, the second fetches the remaining nodes of those ways.
pub fn read(path: &Path, bbox: Option<&BBox>) -> Result<OsmData, OsmError> {
    let mut data = OsmData::default();
    let mut needed: HashSet<i64> = HashSet::new();
    let pbf_err = |e: osmpbf::Error| OsmError::Pbf {
        path: path.to_owned(),
        cause: e.to_string(),
    };
    let inside = |lon: f64, lat: f64| bbox.is_none_or(|b| b.contains(lon, lat));
    reader(path)?
        .for_each(|el| match el {
            Element::Node(n) if inside(n.lon(), n.lat()) => {
                data.nodes.insert(
                    n.id(),
                    Node {
                        lat_deg: n.lat(),
                        lon_deg: n.lon(),
                        tags: tags(n.tags()),
                    },
                );
            }
            Element::DenseNode(n) if inside(n.lon(), n.lat()) => {
                data.nodes.insert(
                    n.id(),
                    Node {
                        lat_deg: n.lat(),
                        lon_deg: n.lon(),
                        tags: tags(n.tags()),
                    },
                );
            }
            Element::Way(w) => {
                let refs: Vec<i64> = w.refs().collect();
                if refs.iter().any(|r| data.nodes.contains_key(r)) {
                    needed.extend(refs.iter().copied());
                    data.ways.insert(
                        w.id(),
                        Way {
                            node_ids: refs,
                            tags: tags(w.tags()),
                        },
                    );
                }
            }
            _ => {}
        })
        .map_err(pbf_err)?;
    needed.retain(|id| !data.nodes.contains_key(id));
    if !needed.is_empty() {
        reader(path)?
            .for_each(|el| {
                let (id, lat, lon, t) = match el {
                    Element::Node(n) => (n.id(), n.lat(), n.lon(), tags(n.tags())),
                    Element::DenseNode(n) => (n.id(), n.lat(), n.lon(), tags(n.tags())),
                    _ => return,
                };
                if needed.contains(&id) {
                    data.nodes.insert(
                        id,
                        Node {
                            lat_deg: lat,
                            lon_deg: lon,
                            tags: t,
                        },
                    );
                }
            })
            .map_err(pbf_err)?;
    }
    for w in data.ways.values_mut() {
        w.node_ids.retain(|id| data.nodes.contains_key(id));
    }
    data.ways.retain(|_, w| w.node_ids.len() >= 2);
    Ok(data)
}

//! A faithful mirror of SUMO's `.net.xml`: the elements and attributes flowsim uses, as strings
//! and numbers, before any interpretation. `Map::from_raw` builds the typed map from it.
use std::path::Path;

use quick_xml::events::{BytesStart, Event};

use super::MapError;

#[derive(Debug, Clone, Default)]
pub struct RawNet {
    /// `lefthand="true"` on `<net>`: built for left-hand traffic.
    pub lefthand: bool,
    pub location: RawLocation,
    pub edges: Vec<RawEdge>,
    pub junctions: Vec<RawJunction>,
    pub connections: Vec<RawConnection>,
    pub tl_logics: Vec<RawTlLogic>,
    pub roundabouts: Vec<RawRoundabout>,
}

#[derive(Debug, Clone, Default)]
pub struct RawLocation {
    pub net_offset: String,
    pub conv_boundary: String,
    pub orig_boundary: String,
    pub proj_parameter: String,
}

#[derive(Debug, Clone, Default)]
pub struct RawEdge {
    pub id: String,
    pub from: String,
    pub to: String,
    /// "" for normal edges, "internal", "walkingarea", "crossing", ...
    pub function: String,
    pub priority: i32,
    pub name: String,
    pub edge_type: String,
    pub lanes: Vec<RawLane>,
}

#[derive(Debug, Clone, Default)]
pub struct RawLane {
    pub id: String,
    pub index: u32,
    pub speed_mps: f64,
    pub length_m: f64,
    pub width_m: Option<f64>,
    pub allow: String,
    pub disallow: String,
    pub shape: String,
}

#[derive(Debug, Clone, Default)]
pub struct RawJunction {
    pub id: String,
    pub junction_type: String,
    pub x: f64,
    pub y: f64,
    pub inc_lanes: String,
    pub int_lanes: String,
    pub shape: String,
}

#[derive(Debug, Clone, Default)]
pub struct RawConnection {
    pub from: String,
    pub to: String,
    pub from_lane: u32,
    pub to_lane: u32,
    pub via: String,
    pub dir: String,
    pub state: String,
    pub tl: String,
    pub link_index: Option<u32>,
}

#[derive(Debug, Clone, Default)]
pub struct RawTlLogic {
    pub id: String,
    pub logic_type: String,
    pub program_id: String,
    pub offset_secs: f64,
    pub phases: Vec<RawPhase>,
}

#[derive(Debug, Clone, Default)]
pub struct RawPhase {
    pub duration_secs: f64,
    pub state: String,
}

#[derive(Debug, Clone, Default)]
pub struct RawRoundabout {
    pub nodes: String,
    pub edges: String,
}

struct Attrs<'a> {
    e: &'a BytesStart<'a>,
    element: &'static str,
}

impl Attrs<'_> {
    fn opt(&self, name: &str) -> Result<Option<String>, String> {
        for a in self.e.attributes() {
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
    }
    fn get(&self, name: &str) -> Result<String, String> {
        Ok(self.opt(name)?.unwrap_or_default())
    }
    fn need(&self, name: &str) -> Result<String, String> {
        self.opt(name)?
            .ok_or_else(|| format!("<{}> without {name}", self.element))
    }
    fn num<T: std::str::FromStr>(&self, name: &str) -> Result<Option<T>, String> {
        match self.opt(name)? {
            None => Ok(None),
            Some(v) => v
                .parse::<T>()
                .map(Some)
                .map_err(|_| format!("<{}> has bad {name}={v:?}", self.element)),
        }
    }
    fn need_num<T: std::str::FromStr>(&self, name: &str) -> Result<T, String> {
        self.num(name)?
            .ok_or_else(|| format!("<{}> without {name}", self.element))
    }
}

impl RawNet {
    pub fn read(path: &Path) -> Result<RawNet, MapError> {
        let text = std::fs::read_to_string(path).map_err(|source| MapError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::parse(&text).map_err(|cause| MapError::NotSumoNet {
            path: path.to_owned(),
            cause,
        })
    }

    pub fn parse(text: &str) -> Result<RawNet, String> {
        let mut reader = quick_xml::Reader::from_str(text);
        let mut net = RawNet::default();
        let mut saw_root = false;
        // The elements open at this point: a truncated file ends with some still open, which
        // quick-xml does not count as an error.
        let mut open: Vec<String> = Vec::new();
        loop {
            let ev = reader
                .read_event()
                .map_err(|e| format!("at byte {}: {e}", reader.buffer_position()))?;
            let e = match ev {
                Event::Start(e) => {
                    open.push(e.name().into_inner().to_owned());
                    e
                }
                Event::Empty(e) => e,
                Event::End(_) => {
                    open.pop();
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = e.name();
            let name = name.into_inner();
            let element: &'static str = match name {
                "net" => "net",
                "location" => "location",
                "edge" => "edge",
                "lane" => "lane",
                "junction" => "junction",
                "connection" => "connection",
                "tlLogic" => "tlLogic",
                "phase" => "phase",
                "roundabout" => "roundabout",
                _ => continue,
            };
            let a = Attrs { e: &e, element };
            match element {
                "net" => {
                    saw_root = true;
                    net.lefthand = a.get("lefthand")? == "true";
                }
                "location" => {
                    net.location = RawLocation {
                        net_offset: a.get("netOffset")?,
                        conv_boundary: a.get("convBoundary")?,
                        orig_boundary: a.get("origBoundary")?,
                        proj_parameter: a.get("projParameter")?,
                    }
                }
                "edge" => net.edges.push(RawEdge {
                    id: a.need("id")?,
                    from: a.get("from")?,
                    to: a.get("to")?,
                    function: a.get("function")?,
                    priority: a.num("priority")?.unwrap_or(0),
                    name: a.get("name")?,
                    edge_type: a.get("type")?,
                    lanes: Vec::new(),
                }),
                "lane" => {
                    let lane = RawLane {
                        id: a.need("id")?,
                        index: a.need_num("index")?,
                        speed_mps: a.need_num("speed")?,
                        length_m: a.need_num("length")?,
                        width_m: a.num("width")?,
                        allow: a.get("allow")?,
                        disallow: a.get("disallow")?,
                        shape: a.need("shape")?,
                    };
                    net.edges
                        .last_mut()
                        .ok_or("<lane> outside <edge>")?
                        .lanes
                        .push(lane);
                }
                "junction" => net.junctions.push(RawJunction {
                    id: a.need("id")?,
                    junction_type: a.get("type")?,
                    x: a.need_num("x")?,
                    y: a.need_num("y")?,
                    inc_lanes: a.get("incLanes")?,
                    int_lanes: a.get("intLanes")?,
                    shape: a.get("shape")?,
                }),
                "connection" => net.connections.push(RawConnection {
                    from: a.need("from")?,
                    to: a.need("to")?,
                    from_lane: a.need_num("fromLane")?,
                    to_lane: a.need_num("toLane")?,
                    via: a.get("via")?,
                    dir: a.get("dir")?,
                    state: a.get("state")?,
                    tl: a.get("tl")?,
                    link_index: a.num("linkIndex")?,
                }),
                "tlLogic" => net.tl_logics.push(RawTlLogic {
                    id: a.need("id")?,
                    logic_type: a.get("type")?,
                    program_id: a.get("programID")?,
                    offset_secs: a.num("offset")?.unwrap_or(0.0),
                    phases: Vec::new(),
                }),
                "phase" => {
                    let phase = RawPhase {
                        duration_secs: a.need_num("duration")?,
                        state: a.need("state")?,
                    };
                    net.tl_logics
                        .last_mut()
                        .ok_or("<phase> outside <tlLogic>")?
                        .phases
                        .push(phase);
                }
                "roundabout" => net.roundabouts.push(RawRoundabout {
                    nodes: a.get("nodes")?,
                    edges: a.get("edges")?,
                }),
                _ => {}
            }
        }
        if !saw_root {
            return Err("no <net> root element".to_owned());
        }
        if let Some(inner) = open.last() {
            return Err(format!(
                "the file ends inside <{inner}>, without </{}> (cut short?)",
                open[0]
            ));
        }
        if net.edges.is_empty() || net.junctions.is_empty() {
            return Err(format!(
                "a net needs edges and junctions; this one has {} edges and {} junctions",
                net.edges.len(),
                net.junctions.len()
            ));
        }
        Ok(net)
    }
}

use super::*;

#[derive(Debug, Subcommand)]
pub enum OsmCommand {
    /// Regenerate the Parma extract (deterministic: the same bytes every time).
    Synth {
        /// Where to write the OSM XML [default: osm/parma.osm in the project root].
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Keep what lies in a bbox of a real OSM PBF (complete ways with all their nodes) and write
    /// it as OSM XML that `map build` accepts.
    Import {
        /// The OSM PBF file to read, e.g. a regional extract.
        #[arg(long)]
        pbf: PathBuf,
        /// West,South,East,North in degrees.
        #[arg(long, allow_hyphen_values = true)]
        bbox: BBox,
        /// Where to write the OSM XML.
        #[arg(long)]
        out: PathBuf,
    },
}

pub(super) fn osm(cmd: OsmCommand) -> Result<()> {
    match cmd {
        OsmCommand::Synth { out } => {
            let out = in_project(out.as_deref(), "osm/parma.osm");
            let (data, catalog) = crate::scenario::synth::generate();
            let xml = data.to_xml();
            crate::fsutil::write_atomic(&out, xml.as_bytes())
                .with_context(|| format!("writing {}", out.display()))?;
            eprintln!(
                "wrote {} ({} nodes, {} ways, {} bytes) for {} scenario layouts",
                out.display(),
                data.nodes.len(),
                data.ways.len(),
                xml.len(),
                catalog.len()
            );
        }
        OsmCommand::Import { pbf, bbox, out } => {
            let data = crate::osm::pbf::read(&pbf, Some(&bbox))?;
            if data.road_count() == 0 {
                bail!(
                    "{}: no road (way tagged highway=*) in bbox {bbox}",
                    pbf.display()
                );
            }
            crate::fsutil::write_atomic(&out, data.to_xml().as_bytes())
                .with_context(|| format!("writing {}", out.display()))?;
            eprintln!(
                "wrote {} ({} nodes, {} ways, {} roads)",
                out.display(),
                data.nodes.len(),
                data.ways.len(),
                data.road_count()
            );
        }
    }
    Ok(())
}

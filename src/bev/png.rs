//! PNG output of a raster: one greyscale image per channel and a colour composite like the
//! paper's channel figure.
use std::path::{Path, PathBuf};

use super::{
    Bev, CH_DRIVABLE, CH_OBSTACLES, CH_REGULATIONS, CH_ROUTE, EGO_VALUE, LIGHT_GREEN_VALUE,
    LIGHT_RED_VALUE, LIGHT_YELLOW_VALUE,
};

pub const CHANNEL_NAMES: [&str; 4] = ["obstacles", "drivable", "route", "regulations"];

/// RGB composite: drivable area grey by speed limit, route blue, regulation lines in their
/// colours, the ego white and other agents orange by speed.
pub fn composite(bev: &Bev) -> Vec<u8> {
    let n = bev.spec.size_px * bev.spec.size_px;
    let (obs, drv, route, reg) = (
        bev.channel(CH_OBSTACLES),
        bev.channel(CH_DRIVABLE),
        bev.channel(CH_ROUTE),
        bev.channel(CH_REGULATIONS),
    );
    let mut rgb = vec![0u8; 3 * n];
    for i in 0..n {
        let g = (u16::from(drv[i]) * 2 / 5) as u8;
        let mut px = [g, g, g];
        if route[i] > 0 {
            px = [px[0] / 2, px[1] / 2 + 40, 120 + route[i] / 2];
        }
        match reg[i] {
            0 => {}
            LIGHT_RED_VALUE => px = [255, 40, 40],
            LIGHT_YELLOW_VALUE => px = [255, 210, 0],
            LIGHT_GREEN_VALUE => px = [40, 230, 60],
            v => px = [v.saturating_add(100), v.saturating_add(60), 0],
        }
        match obs[i] {
            0 => {}
            EGO_VALUE => px = [255, 255, 255],
            v => px = [255, 90 + v / 3, 0],
        }
        rgb[3 * i..3 * i + 3].copy_from_slice(&px);
    }
    rgb
}

/// Writes `path` (the composite) and `<stem>_<channel>.png` beside it; returns every path.
pub fn write_all(bev: &Bev, path: &Path) -> std::io::Result<Vec<PathBuf>> {
    let size = bev.spec.size_px;
    let err = |e: png::EncodingError| std::io::Error::other(e.to_string());
    let mut written = vec![path.to_owned()];
    crate::fsutil::write_atomic(
        path,
        &crate::fsutil::encode_png(size, size, png::ColorType::Rgb, &composite(bev))
            .map_err(err)?,
    )?;
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("bev");
    for (c, name) in CHANNEL_NAMES.iter().enumerate() {
        let p = path.with_file_name(format!("{stem}_{name}.png"));
        crate::fsutil::write_atomic(
            &p,
            &crate::fsutil::encode_png(size, size, png::ColorType::Grayscale, bev.channel(c))
                .map_err(err)?,
        )?;
        written.push(p);
    }
    Ok(written)
}

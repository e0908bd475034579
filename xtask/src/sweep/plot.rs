//! The sweep's picture: device time per update against relative RMSE, one
//! colour per scene, the Pareto front joined by a line. Text needs a font:
//! DejaVu Sans from Debian's fonts-dejavu-core, loaded at run time.

use super::rows::Row;
use anyhow::Context as _;
use plotters::prelude::*;
use std::path::Path;

const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];

pub(super) fn register_font() -> anyhow::Result<()> {
    let bytes = FONT_PATHS
        .iter()
        .find_map(|p| std::fs::read(p).ok())
        .context("no DejaVu Sans font for the plot's text: apt-get install fonts-dejavu-core")?;
    // plotters keeps the font for the life of the program.
    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
    plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
        .map_err(|_| anyhow::anyhow!("the DejaVu Sans font did not load"))
}

pub(super) const COLOURS: [RGBColor; 3] = [
    RGBColor(200, 60, 40),
    RGBColor(40, 110, 200),
    RGBColor(40, 150, 70),
];

/// The rows' scenes in first-seen order (a scene's colour is its index).
pub(super) fn scenes(rows: &[Row]) -> Vec<&str> {
    let mut out: Vec<&str> = Vec::new();
    for r in rows {
        if !out.contains(&r.scene.as_str()) {
            out.push(&r.scene);
        }
    }
    out
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    rows: &[Row],
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("{err}");
    root.fill(&WHITE).map_err(e)?;
    let points: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| Some((r.device_ms?, r.relative_rmse?.value)))
        .collect();
    let x_max = points.iter().map(|p| p.0).fold(1.0, f64::max) * 1.1;
    let y_max = points.iter().map(|p| p.1).fold(0.05, f64::max) * 1.1;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "ddgi sweep: device time per update vs irradiance error",
            ("sans-serif", 22),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("device ms per update (GPU timestamps)")
        .y_desc("relative RMSE vs path-traced truth")
        .draw()
        .map_err(e)?;
    for (i, scene) in scenes(rows).iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let mine: Vec<(f64, f64, bool)> = rows
            .iter()
            .filter(|r| r.scene == *scene)
            .filter_map(|r| Some((r.device_ms?, r.relative_rmse?.value, r.pareto)))
            .collect();
        chart
            .draw_series(
                mine.iter()
                    .map(|&(x, y, _)| Circle::new((x, y), 4, colour.filled())),
            )
            .map_err(e)?
            .label(*scene)
            .legend(move |(x, y)| Circle::new((x, y), 4, colour.filled()));
        let mut front: Vec<(f64, f64)> = mine.iter().filter(|p| p.2).map(|p| (p.0, p.1)).collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(front, colour))
            .map_err(e)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

pub fn plot(rows: &[Row], png: &Path, svg: &Path) -> anyhow::Result<()> {
    register_font()?;
    draw(
        BitMapBackend::new(png, (960, 640)).into_drawing_area(),
        rows,
    )?;
    draw(SVGBackend::new(svg, (960, 640)).into_drawing_area(), rows)?;
    Ok(())
}

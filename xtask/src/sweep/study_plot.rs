//! The convergence study in the sweep's own rows: the bias (the relative
//! RMSE of the mean over frames, with its 95% interval) against rays per
//! probe and against probes, one line per scene, and each scene's flat
//! ambient as a dashed line: the error a constant reaches, which DDGI
//! should stay well below. The rows are the base and the configurations
//! that change only rays or only the spacing from it.

use super::plot::{register_font, scenes, COLOURS};
use super::rows::Row;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;

/// Which axis a row belongs to: rays (at the base spacing) or probes (at
/// the base rays). The base row belongs to both.
fn on_axis(row: &Row, rays_axis: bool) -> bool {
    let label = row.config.as_str();
    label == "base"
        || if rays_axis {
            label.starts_with("rays ")
        } else {
            label.starts_with("spacing ")
        }
}

/// (x, bias, lo, hi) of one scene's rows along one axis, sorted by x.
pub fn study_points(rows: &[Row], scene: &str, rays_axis: bool) -> Vec<(f64, f64, f64, f64)> {
    let mut points: Vec<_> = rows
        .iter()
        .filter(|r| r.scene == scene && on_axis(r, rays_axis))
        .filter_map(|r| {
            let b = r.bias?;
            let x = if rays_axis {
                r.rays_per_probe
            } else {
                r.probes
            };
            Some((f64::from(x), b.value, b.lo, b.hi))
        })
        .collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    rows: &[Row],
    rays_axis: bool,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("{err}");
    let scenes = scenes(rows);
    let all: Vec<_> = scenes
        .iter()
        .flat_map(|s| study_points(rows, s, rays_axis))
        .collect();
    let flat: Vec<(usize, f64)> = scenes
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            rows.iter()
                .find(|r| {
                    r.scene == *s
                        && r.config.starts_with("flat ambient")
                        && r.config.ends_with("sampled")
                })
                .and_then(|r| Some((i, r.relative_rmse?.value)))
        })
        .collect();
    let x_lo = all.iter().map(|p| p.0).fold(f64::MAX, f64::min).min(1e9);
    let x_hi = all.iter().map(|p| p.0).fold(1.0, f64::max);
    let y_hi = all
        .iter()
        .map(|p| p.3)
        .chain(flat.iter().map(|f| f.1))
        .fold(0.05, f64::max)
        * 1.1;
    let (title, x_desc) = if rays_axis {
        ("bias against rays per probe", "rays per probe (log)")
    } else {
        ("bias against probe density", "probes in the volume (log)")
    };
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((x_lo * 0.8..x_hi * 1.25).log_scale(), 0.0..y_hi)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("bias: relative RMSE of the mean over frames")
        .draw()
        .map_err(e)?;
    for (i, scene) in scenes.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let points = study_points(rows, scene, rays_axis);
        draw_scene(&mut chart, &points, colour, scene).map_err(e)?;
    }
    for (i, value) in flat {
        let colour = COLOURS[i % COLOURS.len()];
        let dashes = DashedLineSeries::new(
            [(x_lo * 0.8, value), (x_hi * 1.25, value)],
            6,
            4,
            colour.stroke_width(1),
        );
        chart.draw_series(dashes).map_err(e)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    Ok(())
}

type Chart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<plotters::coord::combinators::LogCoord<f64>, RangedCoordf64>>;

fn draw_scene<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    points: &[(f64, f64, f64, f64)],
    colour: RGBColor,
    scene: &str,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .draw_series(LineSeries::new(points.iter().map(|p| (p.0, p.1)), colour))?
        .label(scene)
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour));
    chart.draw_series(
        points
            .iter()
            .map(|&(x, y, lo, hi)| ErrorBar::new_vertical(x, lo, y, hi, colour.filled(), 6)),
    )?;
    chart.draw_series(
        points
            .iter()
            .map(|&(x, y, _, _)| Circle::new((x, y), 4, colour.filled())),
    )?;
    Ok(())
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    rows: &[Row],
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|err| anyhow::anyhow!("{err}"))?;
    let (left, right) = root.split_horizontally(640);
    panel(&left, rows, true)?;
    panel(&right, rows, false)?;
    root.present().map_err(|err| anyhow::anyhow!("{err}"))?;
    Ok(())
}

/// Writes the study's two panels; dashed: each scene's flat ambient error.
pub fn plot(rows: &[Row], png: &Path, svg: &Path) -> anyhow::Result<()> {
    register_font()?;
    draw(
        BitMapBackend::new(png, (1280, 560)).into_drawing_area(),
        rows,
    )?;
    draw(SVGBackend::new(svg, (1280, 560)).into_drawing_area(), rows)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::rows::{test_row, Ci};

    fn row(config: &str, probes: u32, rays: u32, bias: Option<f64>) -> Row {
        Row {
            probes,
            rays_per_probe: rays,
            bias: bias.map(|value| Ci {
                value,
                lo: value - 0.01,
                hi: value + 0.01,
            }),
            ..test_row(config)
        }
    }

    #[test]
    fn each_axis_holds_the_base_and_only_its_own_changes_in_order() {
        let rows = [
            row("rays 512", 216, 512, Some(0.03)),
            row("base", 216, 128, Some(0.04)),
            row("spacing 0.05 m", 1728, 128, Some(0.02)),
            row("rays 32", 216, 32, Some(0.05)),
            row("spacing 0.14 m", 64, 128, Some(0.06)),
            row("classic probes (no visibility)", 216, 128, Some(0.1)),
            row("flat ambient (best constant), emitters sampled", 0, 0, None),
        ];
        let xs =
            |rays| -> Vec<f64> { study_points(&rows, "s", rays).iter().map(|p| p.0).collect() };
        assert_eq!(xs(true), [32.0, 128.0, 512.0]);
        assert_eq!(xs(false), [64.0, 216.0, 1728.0]);
        assert_eq!(study_points(&rows, "s", false)[0].1, 0.06);
        assert!(study_points(&rows, "other", true).is_empty());
    }
}

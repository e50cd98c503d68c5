//! Line charts written as PNG or SVG (by the file extension), one or more stacked panels.
//! Log axes are drawn by plotting log10 of the data with decade labels.

pub mod control;
pub mod mount;

use crate::error::{Error, Result};
use plotters::prelude::*;
use std::path::Path;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bundled DejaVu Sans is valid; ignore the impossible error.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// One curve.
#[derive(Debug, Clone, Default)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// Dashed (reference curves) rather than solid.
    pub dashed: bool,
}

/// One chart.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    /// Title.
    pub title: String,
    /// x label with unit.
    pub x_label: String,
    /// y label with unit.
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Curves.
    pub series: Vec<Series>,
    /// Point clouds (drawn as dots, `dashed` = hollow circles).
    pub points: Vec<Series>,
}

const COLOURS: [RGBColor; 9] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(90, 90, 90),
    RGBColor(23, 190, 207),
    RGBColor(188, 189, 34),
    RGBColor(227, 119, 194),
];

/// A compact tick label: plain decimals in [0.01, 1e4), scientific otherwise; below 1e-12 in
/// magnitude, "0" (a zero tick that came out of a float sum as 5.55e-17).
fn tick(v: f64) -> String {
    let a = v.abs();
    if a < 1e-12 {
        "0".into()
    } else if (0.01..1e4).contains(&a) {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.2e}")
    }
}

/// Renders into an SVG or PNG file chosen by the extension of `$path`.
macro_rules! to_file {
    ($path:expr, $w:expr, $h:expr, $render:ident, $what:expr) => {{
        register_font();
        // Creates the folder (every `--plot` and `--out` does).
        drop(crate::error::create_file($path)?);
        let fail =
            |e: String| Error::Input(format!("{}: cannot draw the plot: {e}", $path.display()));
        if $path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
        {
            let root = SVGBackend::new($path, ($w, $h)).into_drawing_area();
            $render(&root, $what).map_err(fail)?;
            root.present().map_err(|e| fail(e.to_string()))
        } else {
            let root = BitMapBackend::new($path, ($w, $h)).into_drawing_area();
            $render(&root, $what).map_err(fail)?;
            root.present().map_err(|e| fail(e.to_string()))
        }
    }};
}

/// Draws `panels` stacked vertically into `path` (.png or .svg), `width` × `height` pixels.
pub fn draw(path: &Path, panels: &[Panel], width: u32, height: u32) -> Result<()> {
    to_file!(path, width, height, render, panels)
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    panels: &[Panel],
) -> std::result::Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (area, p) in areas.iter().zip(panels) {
        let tx = |v: f64| if p.log_x { v.log10() } else { v };
        let ty = |v: f64| if p.log_y { v.log10() } else { v };
        let mut pts: Vec<Vec<(f64, f64)>> = Vec::new();
        for s in p.series.iter().chain(&p.points) {
            pts.push(
                s.x.iter()
                    .zip(&s.y)
                    .filter(|(x, y)| {
                        x.is_finite()
                            && y.is_finite()
                            && (!p.log_x || **x > 0.0)
                            && (!p.log_y || **y > 0.0)
                    })
                    .map(|(x, y)| (tx(*x), ty(*y)))
                    .collect(),
            );
        }
        let all = pts.iter().flatten();
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for (x, y) in all {
            x0 = x0.min(*x);
            x1 = x1.max(*x);
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
        if !x0.is_finite() {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if x1 <= x0 {
            x1 = x0 + 1.0;
        }
        if y1 <= y0 {
            y1 = y0 + 1.0;
        }
        let pad = 0.05 * (y1 - y0);
        let mut chart = ChartBuilder::on(area)
            .caption(&p.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
            .map_err(|e| e.to_string())?;
        let fx = |v: &f64| tick(if p.log_x { 10f64.powf(*v) } else { *v });
        let fy = |v: &f64| tick(if p.log_y { 10f64.powf(*v) } else { *v });
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| e.to_string())?;
        let clouds = pts.split_off(p.series.len());
        for (i, (s, v)) in p.points.iter().zip(clouds).enumerate() {
            let colour = COLOURS[(i + 5) % COLOURS.len()];
            let (r, style) = if s.dashed {
                (3, ShapeStyle::from(colour).stroke_width(1))
            } else {
                (2, ShapeStyle::from(colour).filled())
            };
            let drawn = chart
                .draw_series(v.into_iter().map(move |c| Circle::new(c, r, style)))
                .map_err(|e| e.to_string())?;
            if !s.name.is_empty() {
                drawn
                    .label(&s.name)
                    .legend(move |(x, y)| Circle::new((x + 9, y), 3, style));
            }
        }
        for (i, (s, v)) in p.series.iter().zip(pts).enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            let style = ShapeStyle::from(colour).stroke_width(if s.dashed { 1 } else { 2 });
            let drawn = if s.dashed {
                chart.draw_series(DashedLineSeries::new(v, 6, 4, style))
            } else {
                chart.draw_series(LineSeries::new(v, style))
            }
            .map_err(|e| e.to_string())?;
            if !s.name.is_empty() {
                drawn
                    .label(&s.name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour));
            }
        }
        if p.series.iter().chain(&p.points).any(|s| !s.name.is_empty()) {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

/// A surface y(x, z) on a grid (`values[iz][ix]`), drawn in 3-D (y up) into `path`.
pub struct Surface<'a> {
    /// Title.
    pub title: &'a str,
    /// x label with unit.
    pub x_label: &'a str,
    /// z label with unit.
    pub z_label: &'a str,
    /// Value label with unit.
    pub y_label: &'a str,
    /// Grid abscissae.
    pub x: &'a [f64],
    /// Grid depth coordinates (drawn as log10 when `log_z`).
    pub z: &'a [f64],
    /// Log axis for z.
    pub log_z: bool,
    /// Values, one row per z.
    pub values: &'a [Vec<f64>],
}

/// Draws several surfaces side by side into one PNG or SVG.
pub fn draw_surfaces(path: &Path, surfaces: &[Surface], width: u32, height: u32) -> Result<()> {
    to_file!(path, width, height, render_surfaces, surfaces)
}

fn render_surfaces<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    surfaces: &[Surface],
) -> std::result::Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let areas = root.split_evenly((1, surfaces.len().max(1)));
    for (area, s) in areas.iter().zip(surfaces) {
        let tz = |v: f64| if s.log_z { v.log10() } else { v };
        let (x0, x1) = (s.x[0], s.x[s.x.len() - 1]);
        let (z0, z1) = (tz(s.z[0]), tz(s.z[s.z.len() - 1]));
        let all = s.values.iter().flatten().copied();
        let (y0, y1) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        let pad = 0.05 * (y1 - y0).max(1e-12);
        let mut chart = ChartBuilder::on(area)
            .caption(s.title, ("sans-serif", 18))
            .margin(10)
            .build_cartesian_3d(x0..x1, (y0 - pad)..(y1 + pad), z0..z1)
            .map_err(|e| e.to_string())?;
        chart.with_projection(|mut pb| {
            pb.yaw = 0.6;
            pb.pitch = 0.35;
            pb.scale = 0.8;
            pb.into_matrix()
        });
        let fz = |v: &f64| tick(if s.log_z { 10f64.powf(*v) } else { *v });
        let fy = |v: &f64| tick(*v);
        chart
            .configure_axes()
            .label_style(("sans-serif", 12))
            .x_formatter(&|v| tick(*v))
            .y_formatter(&fy)
            .z_formatter(&fz)
            .draw()
            .map_err(|e| e.to_string())?;
        let zs: Vec<f64> = s.z.iter().map(|v| tz(*v)).collect();
        let value = |x: f64, z: f64| -> f64 {
            let ix =
                s.x.iter()
                    .position(|v| (v - x).abs() <= 1e-12 * v.abs().max(1.0))
                    .unwrap_or(0);
            let iz = zs
                .iter()
                .position(|v| (v - z).abs() <= 1e-12 * v.abs().max(1.0))
                .unwrap_or(0);
            s.values[iz][ix]
        };
        chart
            .draw_series(
                SurfaceSeries::xoz(s.x.iter().copied(), zs.iter().copied(), value).style_func(
                    &|&v| {
                        let t = ((v - y0) / (y1 - y0).max(1e-12)).clamp(0.0, 1.0);
                        RGBColor(
                            (40.0 + 200.0 * t) as u8,
                            (90.0 + 60.0 * (1.0 - t)) as u8,
                            (220.0 - 180.0 * t) as u8,
                        )
                        .mix(0.85)
                        .filled()
                    },
                ),
            )
            .map_err(|e| e.to_string())?;
        // Axis names as a legend line under the chart title.
        area.draw_text(
            &format!(
                "x: {}   depth: {}   up: {}",
                s.x_label, s.z_label, s.y_label
            ),
            &("sans-serif", 13).into_text_style(area),
            (10, (area.dim_in_pixel().1 as i32) - 20),
        )
        .map_err(|e| e.to_string())?;
    }
    Ok(())
}

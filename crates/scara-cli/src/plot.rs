//! `--plot`: joint torques and forces against time, one curve per joint,
//! as SVG or PNG (plotters), the seed's "MBD Simulation Result" picture.
//!
//! Text is drawn with an embedded DejaVu Sans through plotters' `ab_glyph`
//! feature, so plots need no system fonts (nor fontconfig).

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use scara_core::JointType;

use crate::failure::{printable_path, Failure};
use crate::joints::effort_unit;

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1200, 750);
/// Curve colours that stay apart on white (Tableau 10).
const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// What to draw and where.
pub struct PlotRequest<'a> {
    /// `.svg` or `.png`.
    pub path: &'a Path,
    pub title: &'a str,
    pub joints: &'a [String],
    pub kinds: &'a [JointType],
    /// Times, s.
    pub t: &'a [f64],
    /// One row of dof torques per time.
    pub values: &'a [f64],
}

fn register() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is compiled in; it cannot fail to parse.
        let _ = register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

/// The y axis's title: torque (N·m), force (N), or both.
fn y_label(kinds: &[JointType]) -> &'static str {
    let revolute = kinds.contains(&JointType::Revolute);
    let prismatic = kinds.contains(&JointType::Prismatic);
    match (revolute, prismatic) {
        (true, true) => "joint torque / force (N·m / N)",
        (false, true) => "joint force (N)",
        _ => "joint torque (N·m)",
    }
}

/// The format a plot is written in, by the path's extension: `svg` or `png`.
pub fn plot_format(path: &Path) -> Result<&'static str, Failure> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("svg") => Ok("svg"),
        Some("png") => Ok("png"),
        _ => Err(Failure::Usage(format!("--plot {}: the file must end in .svg or .png", printable_path(path)))),
    }
}

pub fn plot(request: &PlotRequest<'_>) -> Result<(), Failure> {
    register();
    let path = request.path;
    let drawn = match plot_format(path)? {
        "svg" => draw(SVGBackend::new(path, SIZE).into_drawing_area(), request),
        _ => draw(BitMapBackend::new(path, SIZE).into_drawing_area(), request),
    };
    drawn.map_err(|e| Failure::Usage(format!("--plot {}: cannot write the plot: {e}", printable_path(path))))
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, r: &PlotRequest<'_>) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    // A file that cannot be written is said as the system says it, without plotters' prefixes.
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| {
        let text = e.to_string();
        let text = text.trim_start_matches("backend error: ").trim_start_matches("Drawing backend error: ");
        text.find(" (os error").map_or(text, |at| &text[..at]).to_string()
    };
    let n = r.joints.len();
    let (t0, t1) = (r.t.first().copied().unwrap_or(0.0), r.t.last().copied().unwrap_or(0.0));
    let t1 = if t1 > t0 { t1 } else { t0 + 1.0 };
    let (mut lo, mut hi) = r.values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    if !(lo.is_finite() && hi.is_finite()) {
        (lo, hi) = (-1.0, 1.0);
    }
    let pad = if hi > lo { 0.08 * (hi - lo) } else { 1.0 };
    let (lo, hi) = (lo - pad, hi + pad);
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(r.title, (FAMILY, 26))
        .margin(20)
        .x_label_area_size(56)
        .y_label_area_size(90)
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("time t (s)")
        .y_desc(y_label(r.kinds))
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 20))
        .draw()
        .map_err(err)?;
    for (i, name) in r.joints.iter().enumerate() {
        let color = COLORS[i % COLORS.len()].to_rgba();
        let points = r.t.iter().enumerate().map(|(k, &t)| (t, r.values[k * n + i]));
        let unit = effort_unit(r.kinds[i]);
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))
            .map_err(err)?
            .label(format!("{name} ({unit})"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .label_font((FAMILY, 16))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}

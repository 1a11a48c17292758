//! `--plot`: joint torques and forces against time, as SVG or PNG
//! (plotters): one curve per joint on one panel, the legend beside it, or
//! one panel per joint (`--layout joints`); titled with the robot and the motion.
//! `--plot-envelope`: each motor's torque against its speed over the run,
//! one panel per motor, within the lines of its rated torque, peak torque
//! and maximum speed.
//!
//! plotters draws bitmaps without antialiasing, so a PNG is drawn at
//! [`SUPERSAMPLE`] times its size and averaged down, which smooths curves
//! and text alike (some 0.2 s for a plot, measured; no other dependency).
//!
//! Text is drawn with an embedded DejaVu Sans through plotters' `ab_glyph`
//! feature, so plots need no system fonts (nor fontconfig).

use std::path::Path;
use std::sync::Once;

use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{register_font, FontStyle};

use scara_core::JointType;
use scara_io::MotorEnvelope;

use crate::destination::{Ready, Staged};
use crate::failure::{io_reason, printable_path, Failure};
use crate::joints::effort_unit;

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1200, 750);
/// How many times larger a PNG is drawn than it is written: 3 × 3 pixels make one.
const SUPERSAMPLE: u32 = 3;
/// Tick labels of the time axis, about.
const TIME_LABELS: usize = 10;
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

/// How the joints share the picture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Layout {
    /// Every joint's curve on one panel, the legend beside it.
    #[default]
    Together,
    /// One panel per joint, stacked, each with its own axis and unit.
    Joints,
}

/// What to draw and where.
pub struct PlotRequest<'a> {
    /// `.svg` or `.png`.
    pub path: &'a Path,
    /// The robot and the motion.
    pub title: &'a str,
    pub joints: &'a [String],
    pub kinds: &'a [JointType],
    /// Times, s.
    pub t: &'a [f64],
    /// One row of dof torques per time.
    pub values: &'a [f64],
    pub layout: Layout,
}

fn register() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is compiled in; it cannot fail to parse.
        let _ = register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

/// The y axis's title: torque (N·m), force (N), or both where both occur.
fn y_label(kinds: &[JointType]) -> &'static str {
    let revolute = kinds.contains(&JointType::Revolute);
    let prismatic = kinds.contains(&JointType::Prismatic);
    match (revolute, prismatic) {
        (true, true) => "joint torque / force (N·m / N)",
        (false, true) => "joint force (N)",
        _ => "joint torque (N·m)",
    }
}

/// The format a plot is written in, by the path's extension: `svg` or `png`;
/// `flag` (`--plot`, `--plot-envelope`) names the path in the error.
pub fn plot_format(flag: &str, path: &Path) -> Result<&'static str, Failure> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("svg") => Ok("svg"),
        Some("png") => Ok("png"),
        _ => Err(Failure::Usage(format!("{flag} {}: the file must end in .svg or .png", printable_path(path)))),
    }
}

/// What a plot shows: torques against time, or motors against their envelopes.
#[derive(Clone, Copy)]
enum Figure<'a> {
    Torques(&'a PlotRequest<'a>),
    Envelopes(&'a EnvelopeRequest<'a>),
}

impl Figure<'_> {
    fn title(&self) -> &str {
        match self {
            Figure::Torques(r) => r.title,
            Figure::Envelopes(r) => r.title,
        }
    }
}

/// Draws the plot into a file beside its target, whole or not at all, as
/// `-o` writes ([`Staged`]), to be put in place with the command's other
/// outputs: a plot that cannot be written leaves an earlier one as it was.
pub fn plot(request: &PlotRequest<'_>) -> Result<Ready, Failure> {
    write_figure("--plot", request.path, Figure::Torques(request))
}

/// Draws the motors' torque–speed points and envelopes into a file, as [`plot`] does.
pub fn plot_envelopes(request: &EnvelopeRequest<'_>) -> Result<Ready, Failure> {
    write_figure("--plot-envelope", request.path, Figure::Envelopes(request))
}

/// Writes `figure` to `path`, the file of `flag`.
fn write_figure(flag: &str, path: &Path, figure: Figure<'_>) -> Result<Ready, Failure> {
    register();
    let format = plot_format(flag, path)?;
    let failed =
        |reason: String| Failure::Usage(format!("{flag} {}: cannot write the plot: {reason}", printable_path(path)));
    let (staged, file) = Staged::open(path, Some(format)).map_err(|e| failed(io_reason(&e)))?;
    let to = staged.path();
    let drawn = match format {
        "svg" => draw(SVGBackend::new(to, SIZE).into_drawing_area(), figure, 1),
        _ => png(figure, to),
    };
    drawn.map_err(failed)?;
    staged.ready(&file).map_err(|e| failed(io_reason(&e)))
}

/// A plotters error as the system says it, without plotters' prefixes.
fn reason(e: impl std::fmt::Display) -> String {
    let text = e.to_string();
    let text = text.trim_start_matches("backend error: ").trim_start_matches("Drawing backend error: ");
    text.find(" (os error").map_or(text, |at| &text[..at]).to_string()
}

/// A bitmap backend's error as the system says it. The backend tells its
/// errors in Rust's debug text (`ImageError(IoError(Custom { kind: Other,
/// error: "File too large (os error 27)" }))`), quoting the system's
/// sentence; that sentence is told, else the whole text.
fn bitmap_reason(e: impl std::fmt::Display) -> String {
    let text = e.to_string();
    let quoted = text.split_once('"').and_then(|(_, rest)| rest.split_once('"')).map(|(sentence, _)| sentence);
    reason(quoted.unwrap_or(&text))
}

/// A PNG into the file `to`, drawn large and averaged down to [`SIZE`].
fn png(figure: Figure<'_>, to: &Path) -> Result<(), String> {
    let (w, h) = SIZE;
    let k = SUPERSAMPLE;
    let mut large = vec![0u8; (w * k * h * k * 3) as usize];
    draw(BitMapBackend::with_buffer(&mut large, (w * k, h * k)).into_drawing_area(), figure, k)?;
    let small = downsample(&large, w as usize, h as usize, k as usize);
    let mut file = BitMapBackend::new(to, SIZE);
    file.blit_bitmap((0, 0), SIZE, &small).map_err(bitmap_reason)?;
    file.present().map_err(bitmap_reason)
}

/// An RGB image of `w` × `h` pixels, each the mean of a `k` × `k` block of `large`.
fn downsample(large: &[u8], w: usize, h: usize, k: usize) -> Vec<u8> {
    let mut small = vec![0u8; w * h * 3];
    let stride = w * k * 3;
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let mut sum = 0u32;
                for dy in 0..k {
                    let row = (y * k + dy) * stride;
                    for dx in 0..k {
                        sum += u32::from(large[row + (x * k + dx) * 3 + c]);
                    }
                }
                small[(y * w + x) * 3 + c] = ((sum + (k * k) as u32 / 2) / (k * k) as u32) as u8;
            }
        }
    }
    small
}

/// Draws the plot on `root`, every length `k` times the size of the written picture's.
fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, figure: Figure<'_>, k: u32) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| reason(e);
    root.fill(&WHITE).map_err(err)?;
    let px = |n: u32| (n * k) as i32;
    let body = root.margin(px(12), 0, 0, 0).titled(figure.title(), (FAMILY, px(24))).map_err(err)?;
    match figure {
        Figure::Torques(r) if r.layout == Layout::Together => together(&body, r, k).map_err(err)?,
        Figure::Torques(r) => per_joint(&body, r, k).map_err(err)?,
        Figure::Envelopes(r) => envelopes(&body, r, k).map_err(err)?,
    }
    root.present().map_err(err)
}

/// The span of times, widened where it is a single instant.
fn time_span(t: &[f64]) -> (f64, f64) {
    let (t0, t1) = (t.first().copied().unwrap_or(0.0), t.last().copied().unwrap_or(0.0));
    (t0, if t1 > t0 { t1 } else { t0 + 1.0 })
}

/// The span of `values`, padded by 8 %; where they are all equal, a span of
/// ±10 % about them (±1 about zero), so that a constant is drawn mid-panel
/// at any scale.
fn value_span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !(lo.is_finite() && hi.is_finite()) {
        (lo, hi) = (-1.0, 1.0);
    }
    // At least a span of a million roundings of the values, so that its ticks are distinct numbers.
    let least = 1e6 * f64::EPSILON * lo.abs().max(hi.abs());
    let pad = match hi - lo {
        span if span > least => 0.08 * span,
        _ if lo == 0.0 && hi == 0.0 => 1.0,
        _ => 0.1 * lo.abs().max(hi.abs()),
    };
    (lo - pad, hi + pad)
}

/// An axis as drawn: each value less `offset`, divided by `scale`, so that
/// its tick labels are numbers of a few digits at any scale (matplotlib's
/// offset and multiplier): torques of 10⁻⁹ N·m that differ by 10⁻¹² are
/// labelled 0.0 … 2.5 "×1e-12 + 1e-9", torques of 10³⁰⁰ "×1e300".
#[derive(Clone, Copy, Debug, PartialEq)]
struct Axis {
    offset: f64,
    scale: f64,
    /// The drawn span: (lo − offset)/scale to (hi − offset)/scale.
    lo: f64,
    hi: f64,
    /// About how many ticks are labelled.
    labels: usize,
    /// Decimals of a tick label: enough for ticks a tenth of `labels` of the span apart.
    decimals: usize,
}

impl Axis {
    /// The axis of values from `lo` to `hi` (lo < hi), labelled at about `labels` ticks.
    fn new(lo: f64, hi: f64, labels: usize) -> Self {
        let span = hi - lo;
        let size = lo.abs().max(hi.abs());
        // Values that differ in their fourth digit or later are shown as
        // differences from a round number among them: the middle, to the
        // digit above the span's (through its text, so that it is the
        // number its text says).
        let offset = if span < 1e-3 * size {
            let mid = (lo + hi) / 2.0;
            let digits = (exponent(mid) - exponent(span) - 1).max(0) as usize;
            format!("{mid:.digits$e}").parse().unwrap_or(mid)
        } else {
            0.0
        };
        let reach = exponent((lo - offset).abs().max((hi - offset).abs())).clamp(-300, 300);
        let scale = if (-2..4).contains(&reach) { 1.0 } else { format!("1e{reach}").parse().unwrap_or(1.0) };
        let (lo, hi) = ((lo - offset) / scale, (hi - offset) / scale);
        // The fewest decimals that write every tick plotters labels as it is.
        let ticks = RangedCoordf64::from(lo..hi).key_points(labels);
        let step = (hi - lo) / labels.max(1) as f64;
        let decimals = (0..12)
            .find(|&d| {
                let unit = 10f64.powi(-(d as i32));
                ticks.iter().all(|t| ((t / unit).round() * unit - t).abs() <= 1e-6 * step)
            })
            .unwrap_or(12);
        Axis { offset, scale, lo, hi, labels, decimals }
    }

    /// Where the value `v` is drawn.
    fn at(&self, v: f64) -> f64 {
        (v - self.offset) / self.scale
    }

    /// The label of the tick at drawn position `x`, without "-0".
    fn label(&self, x: f64) -> String {
        let text = format!("{x:.*}", self.decimals);
        match text.strip_prefix('-') {
            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
            _ => text,
        }
    }

    /// What the axis title adds: the scale and offset of the labels, if any.
    fn note(&self) -> String {
        let mut note = String::new();
        if self.scale != 1.0 {
            note += &format!(" ×1e{}", exponent(self.scale));
        }
        if self.offset != 0.0 {
            note +=
                &format!(" {} {}", if self.offset < 0.0 { "−" } else { "+" }, crate::render::short(self.offset.abs()));
        }
        note
    }

    /// An axis title: `title` with the note, or the note alone.
    fn titled(&self, title: &str) -> String {
        let note = self.note();
        match (title.is_empty(), note.is_empty()) {
            (true, _) => note.trim_start().to_string(),
            (false, true) => title.to_string(),
            (false, false) => format!("{title},{note}"),
        }
    }
}

/// The power of ten of `x`'s leading digit (0 for zero).
fn exponent(x: f64) -> i32 {
    if x == 0.0 {
        return 0;
    }
    format!("{:e}", x.abs()).split_once('e').and_then(|(_, e)| e.parse().ok()).unwrap_or(0)
}

type Area<'a, DB> = DrawingArea<DB, Shift>;
type Drawn<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Every joint on one panel, the legend in a column to its right, clear of the curves.
fn together<DB: DrawingBackend>(body: &Area<'_, DB>, r: &PlotRequest<'_>, k: u32) -> Drawn<DB> {
    let px = |n: u32| n * k;
    let n = r.joints.len();
    let labels: Vec<String> =
        r.joints.iter().zip(r.kinds).map(|(name, kind)| format!("{name} ({})", effort_unit(*kind))).collect();
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as u32;
    let legend_width = px(60 + 9 * longest.min(40));
    let (plot, legend) = body.split_horizontally(body.dim_in_pixel().0.saturating_sub(legend_width));
    let (t0, t1) = time_span(r.t);
    let time = Axis::new(t0, t1, TIME_LABELS);
    let (lo, hi) = value_span(r.values.iter().copied());
    let value = Axis::new(lo, hi, 10);
    let mut chart = ChartBuilder::on(&plot)
        .margin(px(16))
        .x_label_area_size(px(56))
        .y_label_area_size(px(90))
        .build_cartesian_2d(time.lo..time.hi, value.lo..value.hi)?;
    mesh(&mut chart, &time, &value, &value.titled(y_label(r.kinds)), Some(TIME_TITLE), k)?;
    for i in 0..n {
        let color = COLORS[i % COLORS.len()].to_rgba();
        let points = r.t.iter().enumerate().map(|(s, &t)| (time.at(t), value.at(r.values[s * n + i])));
        chart.draw_series(LineSeries::new(points, color.stroke_width(px(2))))?;
    }
    let row = px(26) as i32;
    for (i, label) in labels.iter().enumerate() {
        let color = COLORS[i % COLORS.len()].to_rgba();
        let y = px(40) as i32 + row * i as i32;
        legend.draw(&PathElement::new(vec![(0, y), (px(28) as i32, y)], color.stroke_width(px(3))))?;
        let style = TextStyle::from((FAMILY, px(16) as i32).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
        legend.draw(&Text::new(label.clone(), (px(36) as i32, y), style))?;
    }
    Ok(())
}

/// One panel per joint, stacked, the time axis labelled on the lowest.
fn per_joint<DB: DrawingBackend>(body: &Area<'_, DB>, r: &PlotRequest<'_>, k: u32) -> Drawn<DB> {
    let px = |n: u32| n * k;
    let n = r.joints.len();
    let (t0, t1) = time_span(r.t);
    let time = Axis::new(t0, t1, TIME_LABELS);
    for (i, panel) in body.split_evenly((n.max(1), 1)).iter().enumerate().take(n) {
        let last = i + 1 == n;
        let (lo, hi) = value_span(r.values.iter().skip(i).step_by(n).copied());
        let value = Axis::new(lo, hi, 4);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("{} ({})", r.joints[i], effort_unit(r.kinds[i])), (FAMILY, px(16) as i32))
            .margin_left(px(16))
            .margin_right(px(24))
            .x_label_area_size(if last { px(56) } else { px(8) })
            .y_label_area_size(px(90))
            .build_cartesian_2d(time.lo..time.hi, value.lo..value.hi)?;
        mesh(&mut chart, &time, &value, &value.titled(""), last.then_some(TIME_TITLE), k)?;
        let color = COLORS[i % COLORS.len()].to_rgba();
        let points = r.t.iter().enumerate().map(|(s, &t)| (time.at(t), value.at(r.values[s * n + i])));
        chart.draw_series(LineSeries::new(points, color.stroke_width(px(2))))?;
    }
    Ok(())
}

/// The grid and axes of a panel, its y axis titled `y`; the x axis
/// titled `x_title` and labelled where one is given.
fn mesh<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    x: &Axis,
    value: &Axis,
    y: &str,
    x_title: Option<&str>,
    k: u32,
) -> Drawn<DB> {
    let px = |n: u32| (n * k) as i32;
    // A panel of many labels has light lines between them; one of few, a light line each.
    let light = if value.labels > 4 { 5 } else { 1 };
    let mut mesh = chart.configure_mesh();
    // The x axis's numbers where it is titled (the lowest panel of a stack); a few numbers on each value axis.
    let blank = |_: &f64| String::new();
    let x_label = |v: &f64| x.label(*v);
    let value_label = |v: &f64| value.label(*v);
    if x_title.is_some() {
        mesh.x_label_formatter(&x_label);
    } else {
        mesh.x_label_formatter(&blank);
    }
    mesh.x_labels(x.labels)
        .y_labels(value.labels)
        .y_label_formatter(&value_label)
        .max_light_lines(light)
        .y_desc(y)
        .label_style((FAMILY, px(16)))
        .axis_desc_style((FAMILY, px(18)))
        .bold_line_style(BLACK.mix(0.15).stroke_width(k))
        .light_line_style(BLACK.mix(0.05).stroke_width(k))
        .axis_style(BLACK.stroke_width(k));
    if let Some(title) = x_title {
        mesh.x_desc(x.titled(title));
    }
    mesh.draw()
}

/// The time axis's title.
const TIME_TITLE: &str = "time t (s)";

/// A motor to draw against its envelope: joint `index` of the run, seen through `gear_ratio`.
pub struct EnvelopeJoint<'a> {
    pub name: &'a str,
    pub index: usize,
    pub gear_ratio: f64,
    pub motor: MotorEnvelope,
}

/// The motors of a run, and where to draw them.
pub struct EnvelopeRequest<'a> {
    /// `.svg` or `.png`.
    pub path: &'a Path,
    /// The robot and the motion.
    pub title: &'a str,
    pub motors: &'a [EnvelopeJoint<'a>],
    /// The run's joints.
    pub dof: usize,
    /// One row of dof joint torques per sample.
    pub tau: &'a [f64],
    /// One row of dof joint velocities per sample.
    pub qd: &'a [f64],
}

/// The most samples drawn as marks on a torque–speed panel (the line through them is drawn whole).
const MARKS: usize = 400;
/// The colours of the run and of the envelope's lines.
const RUN: RGBColor = COLORS[0];
const RATED: RGBColor = COLORS[2];
const PEAK: RGBColor = COLORS[3];
const SPEED: RGBColor = COLORS[7];

/// One panel per motor, in a grid: the run's (ω_m, τ_m) = (G·q̇, τ/G) as a
/// line with marks, the rated torque ±T_r and the peak torque ±T_p as
/// horizontal lines (out to the maximum speed where it is given), the
/// maximum speed ±ω_max as vertical lines.
fn envelopes<DB: DrawingBackend>(body: &Area<'_, DB>, r: &EnvelopeRequest<'_>, k: u32) -> Drawn<DB> {
    let px = |n: u32| n * k;
    let n = r.motors.len();
    let columns = (1..=n.max(1)).find(|c| c * c >= n).unwrap_or(1);
    let rows = n.max(1).div_ceil(columns);
    let (legend, grid) = body.split_vertically(px(28));
    for (m, panel) in r.motors.iter().zip(grid.split_evenly((rows, columns)).iter()) {
        let points: Vec<(f64, f64)> = r
            .tau
            .chunks(r.dof.max(1))
            .zip(r.qd.chunks(r.dof.max(1)))
            .map(|(tau, qd)| (m.gear_ratio * qd[m.index], tau[m.index] / m.gear_ratio))
            .collect();
        let e = m.motor;
        let symmetric = |x: Option<f64>| x.into_iter().flat_map(|x| [x, -x]);
        let (lo, hi) = value_span(points.iter().map(|p| p.0).chain(symmetric(e.max_speed)));
        let speed = Axis::new(lo, hi, 6);
        let (lo, hi) =
            value_span(points.iter().map(|p| p.1).chain(symmetric(e.rated_torque)).chain(symmetric(e.peak_torque)));
        let torque = Axis::new(lo, hi, 6);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("{} (G = {})", m.name, crate::render::short(m.gear_ratio)), (FAMILY, px(16) as i32))
            .margin(px(12))
            .x_label_area_size(px(48))
            .y_label_area_size(px(80))
            .build_cartesian_2d(speed.lo..speed.hi, torque.lo..torque.hi)?;
        mesh(&mut chart, &speed, &torque, &torque.titled("motor torque (N·m)"), Some("motor speed (rad/s)"), k)?;
        // The torque lines reach the maximum speed, or across the panel without one.
        let reach = e.max_speed.map_or((speed.lo, speed.hi), |w| (speed.at(-w), speed.at(w)));
        for (limit, color) in [(e.peak_torque, PEAK), (e.rated_torque, RATED)] {
            for y in symmetric(limit) {
                let line = vec![(reach.0, torque.at(y)), (reach.1, torque.at(y))];
                chart.draw_series(std::iter::once(PathElement::new(line, color.stroke_width(px(2)))))?;
            }
        }
        for x in symmetric(e.max_speed) {
            let line = vec![(speed.at(x), torque.lo), (speed.at(x), torque.hi)];
            chart.draw_series(std::iter::once(PathElement::new(line, SPEED.stroke_width(px(2)))))?;
        }
        let drawn: Vec<(f64, f64)> = points.iter().map(|(w, t)| (speed.at(*w), torque.at(*t))).collect();
        chart.draw_series(LineSeries::new(drawn.iter().copied(), RUN.mix(0.5).stroke_width(k)))?;
        let every = drawn.len().div_ceil(MARKS).max(1);
        chart.draw_series(drawn.iter().step_by(every).map(|p| Circle::new(*p, px(2), RUN.filled())))?;
    }
    // What the lines are, once for every panel.
    let style = TextStyle::from((FAMILY, px(14) as i32).into_font()).pos(Pos::new(HPos::Left, VPos::Top));
    let lines = [(RUN, "the run's samples"), (RATED, "rated torque"), (PEAK, "peak torque"), (SPEED, "maximum speed")];
    for (i, (color, label)) in lines.iter().enumerate() {
        let x = px(16) as i32 + i as i32 * px(230) as i32;
        let style = style.clone().color(color);
        legend.draw(&Text::new(format!("— {label}"), (x, px(4) as i32), style))?;
    }
    Ok(())
}

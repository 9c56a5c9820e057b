//! Charts of results (plotters): line charts with named curves, reference lines and labelled
//! markers, stacked panels, colour maps. Every chart is written as SVG and, beside it, as PNG
//! with the same name.

pub mod canvas;
pub mod colormap;
pub mod labels;
pub mod panels;
pub mod ticks;

use crate::error::{Error, Result};
use labels::{assign_lanes, Slot};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

pub use colormap::ColourMap;
pub use panels::Panels;

/// The font of every chart (DejaVu Sans, shipped in `assets/fonts` with its licence), so that
/// the PNG files look the same on every machine.
pub(crate) static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the chart font once.
fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // the bytes are a valid TrueType file (tested), so this cannot fail
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Line colours, in order of the series.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
    RGBColor(188, 189, 34),
    RGBColor(127, 127, 127),
];

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Solid line.
    Line,
    /// Dashed line (reference values such as the static force).
    Dashed,
    /// Dots at the points.
    Points,
}

/// One named curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label (every series drawn has one).
    pub name: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub style: Style,
}

/// A marker line with its label: vertical (at an x value) or horizontal (at a y value).
#[derive(Debug, Clone)]
pub struct Marker {
    /// Label; labels that would overlap others are moved to another lane or left out.
    pub label: String,
    /// Position on the marked axis.
    pub x: f64,
}

/// Where the names of the curves are shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    /// Top right corner.
    UpperRight,
    /// Top left corner.
    UpperLeft,
    /// Middle of the right edge.
    MiddleRight,
    /// Bottom right corner.
    LowerRight,
    /// No legend box: each curve's name written at its last point (interference diagrams).
    AtLineEnds,
}

/// A line chart.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series>,
    /// Vertical markers, most important first (their labels are placed in that order).
    pub markers: Vec<Marker>,
    /// Horizontal markers (natural frequencies in a Campbell diagram), most important first.
    pub h_markers: Vec<Marker>,
    /// Fixed x range (else the data's).
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range (else the data's, padded).
    pub y_range: Option<(f64, f64)>,
    /// Legend position.
    pub legend: Legend,
    /// Labels of the horizontal markers at the left edge (else the right).
    pub h_labels_left: bool,
    /// Chart size in px.
    pub size: (u32, u32),
}

impl Chart {
    /// A chart of the given titles, no curves yet.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Chart {
        Chart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            markers: Vec::new(),
            h_markers: Vec::new(),
            x_range: None,
            y_range: None,
            legend: Legend::UpperRight,
            h_labels_left: false,
            size: (900, 480),
        }
    }

    /// Adds a solid curve.
    pub fn with(self, name: &str, points: Vec<(f64, f64)>) -> Chart {
        self.with_style(name, points, Style::Line)
    }

    /// Adds a curve drawn in `style`.
    pub fn with_style(mut self, name: &str, points: Vec<(f64, f64)>, style: Style) -> Chart {
        self.series.push(Series {
            name: name.into(),
            points,
            style,
        });
        self
    }

    /// Adds a dashed horizontal reference line at `y` over the x range of the curves so far.
    pub fn with_reference(self, name: &str, y: f64) -> Chart {
        let (x0, x1) = self.data_x_range();
        self.with_style(name, vec![(x0, y), (x1, y)], Style::Dashed)
    }

    /// The same chart with every y value as a level in dB re `reference` (20 log10(y / ref)),
    /// floored `range_db` below the largest level; `unit` names the reference's unit.
    pub fn in_db(mut self, reference: f64, unit: &str, range_db: f64) -> Chart {
        let db = |y: f64| 20.0 * (y.abs().max(1e-300) / reference).log10();
        let top = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| db(p.1)))
            .fold(f64::MIN, f64::max);
        let floor = top - range_db;
        for s in &mut self.series {
            for p in &mut s.points {
                p.1 = db(p.1).max(floor);
            }
        }
        self.y_label = format!("level (dB re 1 {unit})");
        self.y_range = Some((floor, top + 0.22 * range_db));
        self
    }

    fn data_x_range(&self) -> (f64, f64) {
        let mut r = (f64::MAX, f64::MIN);
        for p in self.series.iter().flat_map(|s| &s.points) {
            if p.0.is_finite() && p.1.is_finite() {
                r = (r.0.min(p.0), r.1.max(p.0));
            }
        }
        if r.0 > r.1 {
            (0.0, 1.0)
        } else if r.0 == r.1 {
            (r.0, r.0 + 1.0)
        } else {
            r
        }
    }

    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let (x0, x1) = self.x_range.unwrap_or_else(|| self.data_x_range());
        if let Some(y) = self.y_range {
            return ((x0, x1), y);
        }
        let (mut y0, mut y1) = (f64::MAX, f64::MIN);
        for p in self.series.iter().flat_map(|s| &s.points) {
            if p.0.is_finite() && p.1.is_finite() && p.0 >= x0 && p.0 <= x1 {
                y0 = y0.min(p.1);
                y1 = y1.max(p.1);
            }
        }
        for m in &self.h_markers {
            y0 = y0.min(m.x);
            y1 = y1.max(m.x);
        }
        if y0 > y1 {
            (y0, y1) = (0.0, 1.0);
        }
        let pad = 0.05 * (y1 - y0).abs().max(1e-30 + y1.abs() * 1e-9);
        // room above the data for the marker labels
        let top = if self.markers.is_empty() { 1.0 } else { 4.0 };
        ((x0, x1), (y0 - pad, y1 + top * pad))
    }

    /// Draws the chart onto `area`.
    pub fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        register_font();
        let err = |e: String| Error::Io {
            path: format!("chart '{}'", self.title),
            message: e,
        };
        let e = |x: DrawingAreaErrorKind<DB::ErrorType>| err(x.to_string());
        let ((x0, x1), (y0, y1)) = self.ranges();
        area.fill(&WHITE).map_err(e)?;
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, ("sans-serif", 17))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(e)?;
        let fx = move |v: &f64| ticks::format_tick(*v, x0, x1);
        let fy = move |v: &f64| ticks::format_tick(*v, y0, y1);
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_labels(10)
            .y_labels(8)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .bold_line_style(RGBColor(215, 215, 215))
            .light_line_style(RGBColor(242, 242, 242))
            .draw()
            .map_err(e)?;
        let grey = RGBColor(150, 150, 150);
        for m in &self.markers {
            chart
                .draw_series(LineSeries::new([(m.x, y0), (m.x, y1)], grey.mix(0.6)))
                .map_err(e)?;
        }
        for m in &self.h_markers {
            chart
                .draw_series(LineSeries::new([(x0, m.x), (x1, m.x)], grey.mix(0.6)))
                .map_err(e)?;
        }
        for (i, s) in self.series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let pts = s
                .points
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite());
            let drawn = match s.style {
                Style::Line => chart
                    .draw_series(LineSeries::new(pts, color.stroke_width(1)))
                    .map_err(e)?,
                Style::Dashed => chart
                    .draw_series(DashedLineSeries::new(
                        pts,
                        7,
                        4,
                        BLACK.mix(0.8).stroke_width(2),
                    ))
                    .map_err(e)?,
                Style::Points => chart
                    .draw_series(pts.map(|p| Circle::new(p, 2, color.filled())))
                    .map_err(e)?,
            };
            if !s.name.is_empty() && self.legend != Legend::AtLineEnds {
                let style = match s.style {
                    Style::Dashed => BLACK.mix(0.8).stroke_width(2),
                    _ => color.stroke_width(2),
                };
                drawn
                    .label(s.name.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
            }
        }
        let plot_w = {
            let (px, _) = chart.plotting_area().get_pixel_range();
            px.end - px.start
        };
        if self.series.iter().any(|s| !s.name.is_empty()) && self.legend != Legend::AtLineEnds {
            chart
                .configure_series_labels()
                .position(match self.legend {
                    // below the marker labels, which sit in three rows at the top
                    Legend::UpperRight if !self.markers.is_empty() => {
                        let w = self
                            .series
                            .iter()
                            .map(|s| {
                                area.estimate_text_size(
                                    &s.name,
                                    &("sans-serif", 12).into_text_style(area),
                                )
                                .map_or(0, |x| x.0)
                            })
                            .max()
                            .unwrap_or(0) as i32;
                        SeriesLabelPosition::Coordinate(plot_w - w - 50, 46)
                    }
                    Legend::UpperRight => SeriesLabelPosition::UpperRight,
                    Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
                    Legend::MiddleRight => SeriesLabelPosition::MiddleRight,
                    Legend::LowerRight | Legend::AtLineEnds => SeriesLabelPosition::LowerRight,
                })
                .label_font(("sans-serif", 12))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(160, 160, 160))
                .draw()
                .map_err(e)?;
        }
        // marker labels in pixel coordinates of `area`, without overlaps
        let base = area.get_base_pixel();
        let (px, py) = chart.plotting_area().get_pixel_range();
        let font = ("sans-serif", 11).into_font().color(&RGBColor(60, 60, 60));
        let size = |t: &str| area.estimate_text_size(t, &font).map_err(e);
        let mut slots = Vec::new();
        for m in &self.markers {
            let (w, _) = size(&m.label)?;
            let x = chart.backend_coord(&(m.x, y1)).0 - base.0;
            // centred on the marker, kept inside the plotting area
            let lo = (px.start - base.0) as f64;
            let hi = (px.end - base.0) as f64 - w as f64;
            slots.push(Slot {
                start: (x as f64 - w as f64 / 2.0).min(hi).max(lo),
                length: w as f64,
            });
        }
        for (m, (s, lane)) in self
            .markers
            .iter()
            .zip(slots.iter().zip(assign_lanes(&slots, 3, 8.0)))
        {
            let Some(lane) = lane else { continue };
            let y = py.start - base.1 + 3 + 13 * lane as i32;
            let x = s.start as i32;
            area.draw(&Text::new(m.label.clone(), (x, y), font.clone()))
                .map_err(e)?;
        }
        let mut hslots = Vec::new();
        let mut col_w = 0u32;
        for m in &self.h_markers {
            let (w, h) = size(&m.label)?;
            col_w = col_w.max(w + 8);
            let y = chart.backend_coord(&(x1, m.x)).1 - base.1;
            hslots.push(Slot {
                start: y as f64 - h as f64,
                length: h as f64,
            });
        }
        for (m, (s, lane)) in self
            .h_markers
            .iter()
            .zip(hslots.iter().zip(assign_lanes(&hslots, 3, 1.0)))
        {
            let Some(lane) = lane else { continue };
            let x = if self.h_labels_left {
                px.start - base.0 + 4 + col_w as i32 * lane as i32
            } else {
                px.end - base.0 - 4 - col_w as i32 * (lane as i32 + 1) + 8
            };
            let y = s.start as i32;
            area.draw(&Text::new(m.label.clone(), (x, y), font.clone()))
                .map_err(e)?;
        }
        if self.legend == Legend::AtLineEnds {
            for (i, s) in self.series.iter().enumerate() {
                let Some(&(x, y)) = s
                    .points
                    .iter()
                    .rev()
                    .find(|p| p.0.is_finite() && p.1.is_finite())
                else {
                    continue;
                };
                if s.name.is_empty() {
                    continue;
                }
                let (w, h) = size(&s.name)?;
                let (ax, ay) = chart.backend_coord(&(x.min(x1), y.min(y1)));
                // inside the plotting area, left of and below the end point
                let tx = (ax - base.0 - w as i32 - 3).max(px.start - base.0 + 2);
                let ty = (ay - base.1 + 2).min(py.end - base.1 - h as i32 - 2);
                let style = ("sans-serif", 12)
                    .into_font()
                    .color(&PALETTE[i % PALETTE.len()]);
                area.draw(&Text::new(s.name.clone(), (tx, ty), style))
                    .map_err(e)?;
            }
        }
        Ok(())
    }

    /// Renders the chart as an SVG document.
    pub fn to_svg(&self) -> Result<String> {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size).into_drawing_area();
            self.draw(&root)?;
            root.present().map_err(|e| Error::Io {
                path: format!("chart '{}'", self.title),
                message: e.to_string(),
            })?;
        }
        Ok(out)
    }

    /// Writes the chart to `path` (SVG) and beside it as PNG (same name, `.png`), each
    /// atomically.
    pub fn write(&self, path: &Path) -> Result<()> {
        write_svg_and_png(path, self.size, |a| self.draw(a))
    }
}

/// Writes an SVG at `path` drawn by `draw`, and beside it the same SVG rasterised as PNG
/// (same name, `.png`), each atomically.
pub(crate) fn write_svg_and_png(
    path: &Path,
    size: (u32, u32),
    draw: impl Fn(&DrawingArea<SVGBackend, Shift>) -> Result<()>,
) -> Result<()> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        draw(&root)?;
        root.present().map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
    }
    crate::files::write_atomic(path, &text)?;
    let png_path = path.with_extension("png");
    let png = svg_to_png(&text).map_err(|m| Error::Io {
        path: png_path.display().to_string(),
        message: m,
    })?;
    crate::files::write_atomic_bytes(&png_path, &png)
}

/// Rasterises an SVG document to PNG bytes at its own size, with the chart font.
pub fn svg_to_png(svg: &str) -> std::result::Result<Vec<u8>, String> {
    use resvg::{tiny_skia, usvg};
    let mut opt = usvg::Options::default();
    {
        let db = opt.fontdb_mut();
        db.load_font_data(FONT.to_vec());
        db.set_sans_serif_family("DejaVu Sans");
    }
    opt.font_family = "DejaVu Sans".into();
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| e.to_string())?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height()).ok_or_else(|| {
        format!(
            "cannot make a {} x {} px image",
            size.width(),
            size.height()
        )
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn font_is_a_valid_truetype_file() {
        assert!(plotters::style::register_font("test-font", FontStyle::Normal, FONT).is_ok());
    }

    #[test]
    fn every_legend_entry_is_named_and_ticks_are_plain() {
        let c = Chart::new("t", "speed (rpm)", "force (N)")
            .with("a", vec![(800.0, 1.0), (10000.0, 2.0)])
            .with_reference("static force", 1.5);
        let svg = c.to_svg().unwrap();
        assert!(svg.contains("static force"));
        let plain = (1..=9)
            .filter(|k| svg.contains(&format!("\n{k}000\n")))
            .count();
        assert!(plain >= 3, "plain thousands as tick labels: {plain}");
        assert!(!svg.contains("e2\n") && !svg.contains("e3\n") && !svg.contains("e4\n"));
    }

    #[test]
    fn png_is_the_rasterised_svg() {
        let svg = Chart::new("t", "x (s)", "y (N)")
            .with("a", vec![(0.0, 0.0), (1.0, 1.0)])
            .to_svg()
            .unwrap();
        let png = svg_to_png(&svg).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        // width and height in the IHDR chunk: the chart's size
        assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 900);
        assert_eq!(u32::from_be_bytes(png[20..24].try_into().unwrap()), 480);
    }

    #[test]
    fn db_levels() {
        let c = Chart::new("t", "f (Hz)", "amplitude (N)")
            .with("a", vec![(1.0, 10.0), (2.0, 1.0), (3.0, 0.0)])
            .in_db(1.0, "N", 60.0);
        let y: Vec<f64> = c.series[0].points.iter().map(|p| p.1).collect();
        assert!((y[0] - 20.0).abs() < 1e-12 && y[1].abs() < 1e-12 && (y[2] + 40.0).abs() < 1e-12);
    }
}

//! SVG line charts of results (plotters, SVG backend): time histories, spectra, sweeps.

use crate::error::{Error, Result};
use plotters::prelude::*;

/// One named curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
}

/// Vertical marker lines with labels (spectrum lines, resonance speeds).
#[derive(Debug, Clone)]
pub struct Marker {
    /// Label drawn at the top.
    pub label: String,
    /// x position.
    pub x: f64,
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
    /// Vertical markers.
    pub markers: Vec<Marker>,
    /// Horizontal markers (label drawn at the right end): natural frequencies in a Campbell
    /// diagram.
    pub h_markers: Vec<Marker>,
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
            size: (900, 480),
        }
    }

    /// Adds a curve.
    pub fn with(mut self, name: &str, points: Vec<(f64, f64)>) -> Chart {
        self.series.push(Series {
            name: name.into(),
            points,
        });
        self
    }

    /// Renders the chart as an SVG document.
    pub fn to_svg(&self) -> Result<String> {
        let err = |e: String| Error::Io {
            path: format!("chart '{}'", self.title),
            message: e,
        };
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for s in &self.series {
            for &(x, y) in s
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
            {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
        if x0 > x1 {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if x1 == x0 {
            x1 = x0 + 1.0;
        }
        let pad = 0.05 * (y1 - y0).abs().max(1e-30 + y1.abs() * 1e-9);
        let (y0, y1) = (y0 - pad, y1 + pad);
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
            let mut chart = ChartBuilder::on(&root)
                .caption(&self.title, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(80)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .y_label_formatter(&|v| format!("{v:.3e}"))
                .draw()
                .map_err(|e| err(e.to_string()))?;
            for m in &self.markers {
                chart
                    .draw_series(LineSeries::new(
                        [(m.x, y0), (m.x, y1)],
                        RGBColor(180, 180, 180),
                    ))
                    .map_err(|e| err(e.to_string()))?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        m.label.clone(),
                        (m.x, y1),
                        ("sans-serif", 11),
                    )))
                    .map_err(|e| err(e.to_string()))?;
            }
            for m in &self.h_markers {
                chart
                    .draw_series(LineSeries::new(
                        [(x0, m.x), (x1, m.x)],
                        RGBColor(180, 180, 180),
                    ))
                    .map_err(|e| err(e.to_string()))?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        m.label.clone(),
                        (x0, m.x),
                        ("sans-serif", 10),
                    )))
                    .map_err(|e| err(e.to_string()))?;
            }
            for (i, s) in self.series.iter().enumerate() {
                let color = Palette99::pick(i).to_rgba();
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        color.stroke_width(1),
                    ))
                    .map_err(|e| err(e.to_string()))?
                    .label(s.name.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
            }
            if self.series.len() > 1 {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| err(e.to_string()))?;
            }
            root.present().map_err(|e| err(e.to_string()))?;
        }
        Ok(out)
    }

    /// Writes the SVG to `path` atomically.
    pub fn write(&self, path: &std::path::Path) -> Result<()> {
        crate::report::write_atomic(path, &self.to_svg()?)
    }
}

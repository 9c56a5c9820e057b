//! Colour maps: a value over a regular x-y grid (short-time spectra against speed), with
//! overlaid lines (mesh orders), horizontal markers (natural frequencies) and a colour bar.

use super::{register_font, ticks::format_tick, write_svg_and_png, Marker, Series, PALETTE};
use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// A value z(x_i, y_j) on cells centred at x_i, y_j, drawn as coloured rectangles.
#[derive(Debug, Clone)]
pub struct ColourMap {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// Colour-bar label with unit.
    pub z_label: String,
    /// Cell centres along x (ascending).
    pub x: Vec<f64>,
    /// Cell centres along y (ascending, evenly spaced).
    pub y: Vec<f64>,
    /// z[i][j] at (x[i], y[j]).
    pub z: Vec<Vec<f64>>,
    /// Lower end of the colour scale (values below are drawn in its colour).
    pub z_min: f64,
    /// Upper end of the colour scale.
    pub z_max: f64,
    /// Overlaid lines, named in the legend.
    pub lines: Vec<Series>,
    /// Horizontal markers with labels at the right (natural frequencies).
    pub h_markers: Vec<Marker>,
    /// Size in px.
    pub size: (u32, u32),
}

/// The colour of `t` in [0, 1]: dark blue over green to yellow (perceptually ordered).
pub fn colour(t: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [68.0, 1.0, 84.0]),
        (0.25, [59.0, 82.0, 139.0]),
        (0.5, [33.0, 145.0, 140.0]),
        (0.75, [94.0, 201.0, 98.0]),
        (1.0, [253.0, 231.0, 37.0]),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let i = STOPS.iter().rposition(|s| s.0 <= t).unwrap_or(0).min(3);
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let u = (t - a.0) / (b.0 - a.0);
    let c = |k: usize| (a.1[k] + u * (b.1[k] - a.1[k])).round() as u8;
    RGBColor(c(0), c(1), c(2))
}

fn edges(c: &[f64]) -> Vec<f64> {
    match c.len() {
        0 => vec![0.0, 1.0],
        1 => vec![c[0] - 0.5, c[0] + 0.5],
        n => {
            let mut e = vec![c[0] - 0.5 * (c[1] - c[0])];
            e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
            e
        }
    }
}

impl ColourMap {
    /// Draws the map and its colour bar onto `area`.
    pub fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        register_font();
        let e = |x: DrawingAreaErrorKind<DB::ErrorType>| Error::Io {
            path: format!("colour map '{}'", self.title),
            message: x.to_string(),
        };
        area.fill(&WHITE).map_err(e)?;
        let (main, bar) = area.split_horizontally(self.size.0.saturating_sub(120));
        let (xe, ye) = (edges(&self.x), edges(&self.y));
        let (x0, x1) = (xe[0], *xe.last().unwrap_or(&1.0));
        let (y0, y1) = (ye[0], *ye.last().unwrap_or(&1.0));
        let mut chart = ChartBuilder::on(&main)
            .caption(&self.title, ("sans-serif", 17))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(e)?;
        let fx = move |v: &f64| format_tick(*v, x0, x1);
        let fy = move |v: &f64| format_tick(*v, y0, y1);
        let span = (self.z_max - self.z_min).max(1e-300);
        let cells = self.z.iter().enumerate().flat_map(|(i, col)| {
            let (xa, xb) = (xe[i], xe[i + 1]);
            let ye = &ye;
            col.iter().enumerate().map(move |(j, &z)| {
                Rectangle::new(
                    [(xa, ye[j]), (xb, ye[j + 1])],
                    colour((z - self.z_min) / span).filled(),
                )
            })
        });
        chart.draw_series(cells).map_err(e)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_labels(10)
            .y_labels(8)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .draw()
            .map_err(e)?;
        for m in &self.h_markers {
            chart
                .draw_series(DashedLineSeries::new(
                    [(x0, m.x), (x1, m.x)],
                    5,
                    4,
                    WHITE.mix(0.8).stroke_width(1),
                ))
                .map_err(e)?;
        }
        for (k, s) in self.lines.iter().enumerate() {
            let color = PALETTE[(k + 1) % PALETTE.len()];
            let style = color.mix(0.8).stroke_width(1);
            chart
                .draw_series(LineSeries::new(
                    s.points.iter().copied().filter(|p| p.1 >= y0 && p.1 <= y1),
                    style,
                ))
                .map_err(e)?
                .label(s.name.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
        }
        if !self.lines.is_empty() {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .label_font(("sans-serif", 12))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(160, 160, 160))
                .draw()
                .map_err(e)?;
        }
        // natural-frequency labels at the right edge, without overlaps
        let base = main.get_base_pixel();
        let (px, _) = chart.plotting_area().get_pixel_range();
        let font = ("sans-serif", 11).into_font().color(&WHITE);
        let mut slots = Vec::new();
        let mut col_w = 0u32;
        for m in &self.h_markers {
            let (w, h) = main.estimate_text_size(&m.label, &font).map_err(e)?;
            col_w = col_w.max(w + 8);
            let y = chart.backend_coord(&(x1, m.x)).1 - base.1;
            slots.push(super::labels::Slot {
                start: y as f64 - h as f64,
                length: h as f64,
            });
        }
        for (m, (s, lane)) in self.h_markers.iter().zip(
            slots
                .iter()
                .zip(super::labels::assign_lanes(&slots, 2, 1.0)),
        ) {
            let Some(lane) = lane else { continue };
            let x = px.end - base.0 - col_w as i32 * (lane as i32 + 1) + 4;
            main.draw(&Text::new(
                m.label.clone(),
                (x, s.start as i32),
                font.clone(),
            ))
            .map_err(e)?;
        }
        // colour bar
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(45)
            .margin_bottom(54)
            .margin_right(8)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..1.0, self.z_min..self.z_max)
            .map_err(e)?;
        let n = 64;
        cb.draw_series((0..n).map(|k| {
            let (a, b) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
            Rectangle::new(
                [(0.0, self.z_min + a * span), (1.0, self.z_min + b * span)],
                colour(0.5 * (a + b)).filled(),
            )
        }))
        .map_err(e)?;
        let (z0, z1) = (self.z_min, self.z_max);
        let fz = move |v: &f64| format_tick(*v, z0, z1);
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.z_label)
            .y_labels(8)
            .y_label_formatter(&fz)
            .label_style(("sans-serif", 11))
            .axis_desc_style(("sans-serif", 12))
            .draw()
            .map_err(e)?;
        Ok(())
    }

    /// Writes the map to `path` (SVG) and beside it as PNG.
    pub fn write(&self, path: &Path) -> Result<()> {
        write_svg_and_png(path, self.size, |a| self.draw(a))
    }
}

#[cfg(test)]
mod tests {
    use super::{colour, edges};

    #[test]
    fn colour_scale_ends_and_cell_edges() {
        assert_eq!(colour(0.0).0, 68);
        assert_eq!(colour(1.0).2, 37);
        assert_eq!(colour(f64::NAN).0, 68);
        assert_eq!(edges(&[1.0, 2.0, 3.0]), vec![0.5, 1.5, 2.5, 3.5]);
    }
}

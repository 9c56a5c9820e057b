//! Several charts stacked in one figure under a common title (mode shapes: v, w and theta
//! along the shafts).

use super::{register_font, write_svg_and_png, Chart};
use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Charts stacked top to bottom.
#[derive(Debug, Clone)]
pub struct Panels {
    /// Title over all panels.
    pub title: String,
    /// The panels, top first.
    pub charts: Vec<Chart>,
    /// Figure size in px.
    pub size: (u32, u32),
}

impl Panels {
    /// A figure of `charts` stacked, each `panel_height` px high.
    pub fn new(title: &str, charts: Vec<Chart>, width: u32, panel_height: u32) -> Panels {
        let n = charts.len().max(1) as u32;
        Panels {
            title: title.into(),
            charts,
            size: (width, 40 + n * panel_height),
        }
    }

    /// Draws the figure onto `area`.
    pub fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        register_font();
        let e = |x: DrawingAreaErrorKind<DB::ErrorType>| Error::Io {
            path: format!("figure '{}'", self.title),
            message: x.to_string(),
        };
        area.fill(&WHITE).map_err(e)?;
        let body = area.titled(&self.title, ("sans-serif", 18)).map_err(e)?;
        for (chart, cell) in self
            .charts
            .iter()
            .zip(body.split_evenly((self.charts.len().max(1), 1)))
        {
            chart.draw(&cell)?;
        }
        Ok(())
    }

    /// Writes the figure to `path` (SVG) and beside it as PNG.
    pub fn write(&self, path: &Path) -> Result<()> {
        write_svg_and_png(path, self.size, |a| self.draw(a))
    }
}

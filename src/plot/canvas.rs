//! A hand-written SVG drawing in px (drawings, not charts): shapes in three layers (behind,
//! body, front), text measured with the chart font, and labels placed where they overlap no
//! other label and no shape marked as an obstacle. The document's size is the extent of what
//! was drawn plus a margin, so a drawing never clips its labels.

use std::fmt::Write;

/// An axis-aligned box in px (x to the right, y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Left (px).
    pub x0: f64,
    /// Top (px).
    pub y0: f64,
    /// Right (px).
    pub x1: f64,
    /// Bottom (px).
    pub y1: f64,
}

impl Rect {
    /// The box of two corners in any order (px).
    pub fn new(xa: f64, ya: f64, xb: f64, yb: f64) -> Rect {
        Rect {
            x0: xa.min(xb),
            y0: ya.min(yb),
            x1: xa.max(xb),
            y1: ya.max(yb),
        }
    }
    /// True when the two boxes share an area (touching edges do not count).
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
    /// The box grown by `d` px on every side.
    pub fn grown(&self, d: f64) -> Rect {
        Rect::new(self.x0 - d, self.y0 - d, self.x1 + d, self.y1 + d)
    }
    fn union(&self, o: &Rect) -> Rect {
        Rect::new(
            self.x0.min(o.x0),
            self.y0.min(o.y0),
            self.x1.max(o.x1),
            self.y1.max(o.y1),
        )
    }
}

/// Horizontal alignment of a text at its x.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    /// The text starts at x.
    Start,
    /// The text is centred on x.
    Middle,
    /// The text ends at x.
    End,
}

impl Align {
    fn svg(self) -> &'static str {
        match self {
            Align::Start => "start",
            Align::Middle => "middle",
            Align::End => "end",
        }
    }
}

/// A place offered for a label: its x (px), the vertical middle of its box (px) and its
/// alignment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spot {
    /// x of the text (px), as `align` reads it.
    pub x: f64,
    /// Vertical middle of the text's box (px).
    pub y_mid: f64,
    /// Horizontal alignment at x.
    pub align: Align,
}

/// A label as placed: its text and its box.
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    /// The text.
    pub text: String,
    /// Its box (px), the glyphs' extent.
    pub bounds: Rect,
}

/// Ascent and descent of the chart font as fractions of the font size (DejaVu Sans: 0.928,
/// 0.236 of the em).
const ASCENT: f64 = 0.928;
const DESCENT: f64 = 0.236;

/// Width (px) of `text` at `size` px in the chart font (advances and kerning).
pub fn text_width(text: &str, size: f64) -> f64 {
    use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
    static FONT: std::sync::OnceLock<FontRef<'static>> = std::sync::OnceLock::new();
    let font = FONT.get_or_init(|| {
        FontRef::try_from_slice(super::FONT).expect("the chart font is a valid TrueType file")
    });
    let em = f64::from(font.units_per_em().unwrap_or(2048.0));
    let scale = PxScale::from((size * f64::from(font.height_unscaled()) / em) as f32);
    let f = font.as_scaled(scale);
    let mut w = 0.0f32;
    let mut prev = None;
    for c in text.chars() {
        let g = f.glyph_id(c);
        if let Some(p) = prev {
            w += f.kern(p, g);
        }
        w += f.h_advance(g);
        prev = Some(g);
    }
    f64::from(w)
}

/// The box of `text` at `size` px drawn at `spot`.
pub fn text_box(text: &str, size: f64, spot: Spot) -> Rect {
    let w = text_width(text, size);
    let x0 = match spot.align {
        Align::Start => spot.x,
        Align::Middle => spot.x - w / 2.0,
        Align::End => spot.x - w,
    };
    let base = baseline(size, spot.y_mid);
    Rect::new(x0, base - ASCENT * size, x0 + w, base + DESCENT * size)
}

fn baseline(size: f64, y_mid: f64) -> f64 {
    y_mid + (ASCENT - DESCENT) / 2.0 * size
}

/// Escapes the XML special characters of `s`.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A drawing being made.
#[derive(Debug, Default)]
pub struct Canvas {
    behind: String,
    body: String,
    front: String,
    obstacles: Vec<Rect>,
    labels: Vec<Placed>,
    extent: Option<Rect>,
}

/// Space kept between a label and anything else (px).
const LABEL_GAP: f64 = 2.0;

impl Canvas {
    /// An empty drawing.
    pub fn new() -> Canvas {
        Canvas::default()
    }
    fn extend(&mut self, r: Rect) {
        self.extent = Some(match self.extent {
            Some(e) => e.union(&r),
            None => r,
        });
    }
    /// Draws an SVG element behind everything else; `r` is its extent (px).
    pub fn behind(&mut self, element: &str, r: Rect) {
        self.behind.push_str(element);
        self.behind.push('\n');
        self.extend(r);
    }
    /// Draws an SVG element; `r` is its extent (px).
    pub fn draw(&mut self, element: &str, r: Rect) {
        self.body.push_str(element);
        self.body.push('\n');
        self.extend(r);
    }
    /// Draws an SVG element whose extent `r` labels must keep clear of.
    pub fn solid(&mut self, element: &str, r: Rect) {
        self.draw(element, r);
        self.obstacles.push(r);
    }
    /// Marks `r` as a place labels keep clear of, without drawing.
    pub fn keep_clear(&mut self, r: Rect) {
        self.obstacles.push(r);
    }
    /// Writes `text` at `spot` as it is (a title, a note): the labels keep clear of it.
    pub fn text(&mut self, text: &str, size: f64, fill: &str, spot: Spot) -> Rect {
        let b = text_box(text, size, spot);
        self.write_text(text, size, fill, spot);
        self.obstacles.push(b);
        self.labels.push(Placed {
            text: text.to_string(),
            bounds: b,
        });
        self.extend(b);
        b
    }
    fn write_text(&mut self, text: &str, size: f64, fill: &str, spot: Spot) {
        let _ = write!(
            self.front,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{size}\" fill=\"{fill}\" text-anchor=\"{}\">{}</text>\n",
            spot.x,
            baseline(size, spot.y_mid),
            spot.align.svg(),
            esc(text)
        );
    }
    /// Places `text` at the first of `spots` where its box keeps clear of every label and
    /// obstacle; where none is clear, at the spot that overlaps the fewest labels, then the
    /// fewest obstacles. Returns the box.
    pub fn label(&mut self, text: &str, size: f64, fill: &str, spots: &[Spot]) -> Rect {
        let cost = |b: &Rect| {
            let g = b.grown(LABEL_GAP);
            let l = self.labels.iter().filter(|p| p.bounds.overlaps(&g)).count();
            let o = self.obstacles.iter().filter(|r| r.overlaps(&g)).count();
            (l, o)
        };
        let mut best: Option<((usize, usize), Spot)> = None;
        for &s in spots {
            let c = cost(&text_box(text, size, s));
            if c == (0, 0) {
                best = Some((c, s));
                break;
            }
            if best.is_none_or(|(b, _)| c < b) {
                best = Some((c, s));
            }
        }
        let spot = best.map(|b| b.1).expect("at least one spot is offered");
        self.text(text, size, fill, spot)
    }
    /// The labels and texts written so far.
    pub fn labels(&self) -> &[Placed] {
        &self.labels
    }
    /// The extent of everything drawn (px); a unit box when nothing was.
    pub fn extent(&self) -> Rect {
        self.extent.unwrap_or(Rect::new(0.0, 0.0, 1.0, 1.0))
    }
    /// Moves everything by (dx, dy) px into an SVG group.
    pub fn group(&self, dx: f64, dy: f64) -> String {
        format!(
            "<g transform=\"translate({dx:.1},{dy:.1})\">\n{}{}{}</g>\n",
            self.behind, self.body, self.front
        )
    }
}

/// An `<svg>` document of the given canvases side by side, left to right, `gap` px apart,
/// with a white background and a margin of `margin` px; `label` is its accessible name.
/// Returns the document and, per canvas, its labels' boxes in document px.
pub fn compose(
    canvases: &[&Canvas],
    gap: f64,
    margin: f64,
    label: &str,
) -> (String, Vec<Vec<Placed>>) {
    let mut x = margin;
    let mut height: f64 = 0.0;
    let mut groups = String::new();
    let mut placed = Vec::new();
    for c in canvases {
        let e = c.extent();
        let (dx, dy) = (x - e.x0, margin - e.y0);
        groups.push_str(&c.group(dx, dy));
        placed.push(
            c.labels()
                .iter()
                .map(|p| Placed {
                    text: p.text.clone(),
                    bounds: Rect::new(
                        p.bounds.x0 + dx,
                        p.bounds.y0 + dy,
                        p.bounds.x1 + dx,
                        p.bounds.y1 + dy,
                    ),
                })
                .collect(),
        );
        x += e.x1 - e.x0 + gap;
        height = height.max(e.y1 - e.y0);
    }
    let width = (x - gap + margin).ceil();
    let height = (height + 2.0 * margin).ceil();
    let svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" \
         viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"DejaVu Sans, Verdana, sans-serif\" \
         role=\"img\" aria-label=\"{}\">\n\
         <defs><marker id=\"arrowhead\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" \
         markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#222\"/>\
         </marker></defs>\n\
         <rect x=\"0\" y=\"0\" width=\"{width:.0}\" height=\"{height:.0}\" fill=\"#fff\"/>\n{groups}</svg>\n",
        esc(label)
    );
    (svg, placed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_measured_with_the_font() {
        // DejaVu Sans: "M" advances 0.863 em, "i" 0.278 em
        assert!((text_width("M", 100.0) - 86.3).abs() < 0.5);
        assert!((text_width("i", 100.0) - 27.8).abs() < 0.5);
        assert!((text_width("MiM", 10.0) - 20.04).abs() < 0.2);
    }

    #[test]
    fn a_label_avoids_the_labels_placed_before_it() {
        let mut c = Canvas::new();
        let at = |x| Spot {
            x,
            y_mid: 0.0,
            align: Align::Start,
        };
        let a = c.label("first", 12.0, "#000", &[at(0.0)]);
        let b = c.label("second", 12.0, "#000", &[at(5.0), at(200.0)]);
        assert!(!a.overlaps(&b));
        assert!(b.x0 >= 199.0);
        // no clear spot: the one overlapping fewest labels
        let d = c.label("third", 12.0, "#000", &[at(5.0), at(0.0)]);
        assert_eq!(d.x0, 5.0);
    }
}

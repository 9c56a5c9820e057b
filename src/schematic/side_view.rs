//! The side view: one row per shaft in power-flow order, axial positions and diameters to one
//! scale, each shaft offset along x so that the gears of a mesh and the two ends of a coupling
//! lie in one transverse plane. The rows are not at the shafts' distances (the train is
//! developed into one plane); a mesh is drawn as a spring joining the facing pitch edges of its
//! two gears, dashed where it passes other rows.

use super::{axial_offsets, mm, power_flow_order, spot, title_and_scale_bar, Schematic};
use crate::plot::canvas::{Align, Canvas, Rect};

/// Axial extent of the drawing at most (px).
const WIDTH_PX: f64 = 760.0;
/// Height of the shafts' and gears' diameters together at most (px).
const HEIGHT_PX: f64 = 760.0;
/// Clear space between two rows (px).
const ROW_GAP_PX: f64 = 56.0;
/// Side of a bearing's square (px).
const BEARING_PX: f64 = 9.0;

const GEAR_FILL: &str = "#f6e2b8";
const GEAR_STROKE: &str = "#8a5a00";
const SHAFT_FILL: &str = "#d6d9de";
const SHAFT_STROKE: &str = "#333";
const BEARING_STROKE: &str = "#245";
const MESH: &str = "#c00";
const COUPLING: &str = "#1d6b2f";

fn zigzag(x: f64, ya: f64, yb: f64) -> String {
    // a spring of six strokes in the middle third of a vertical segment
    let (top, bottom) = (ya.min(yb), ya.max(yb));
    let len = bottom - top;
    let spring = (len / 3.0).clamp(0.0, 30.0);
    let s0 = top + (len - spring) / 2.0;
    let step = spring / 6.0;
    let mut d = format!("M{x:.1},{top:.1} L{x:.1},{s0:.1}");
    for k in 0..6 {
        let dx = if k % 2 == 0 { 5.0 } else { -5.0 };
        d.push_str(&format!(
            " L{:.1},{:.1}",
            x + dx,
            s0 + step * (k as f64 + 0.5)
        ));
    }
    d.push_str(&format!(" L{x:.1},{:.1} L{x:.1},{bottom:.1}", s0 + spring));
    d
}

/// The extent of each shaft's row above and below its axis (m): its largest shaft and pitch
/// radius.
fn extents_m(s: &Schematic) -> Vec<f64> {
    (0..s.shafts.len())
        .map(|i| {
            s.gears
                .iter()
                .filter(|g| g.shaft == i)
                .map(|g| g.pitch_radius_m)
                .fold(s.shafts[i].max_radius(), f64::max)
        })
        .collect()
}

/// The scale of the side view (px per m): the axial extent in [`WIDTH_PX`], the rows'
/// diameters together in [`HEIGHT_PX`].
pub fn scale(s: &Schematic) -> f64 {
    let x_off = axial_offsets(s);
    let span_m = (0..s.shafts.len())
        .map(|i| x_off[i] + s.shafts[i].length_m)
        .fold(0.0, f64::max);
    let height_m: f64 = extents_m(s).iter().map(|e| 2.0 * e).sum();
    (WIDTH_PX / span_m).min(HEIGHT_PX / height_m)
}

/// Draws the side view.
pub fn draw(s: &Schematic) -> Canvas {
    let mut c = Canvas::new();
    let order = power_flow_order(s);
    let x_off = axial_offsets(s);
    let n = s.shafts.len();
    // extent above and below each axis (m): the largest shaft and pitch radius
    let ext_m = extents_m(s);
    let scale = scale(s);
    let px = |shaft: usize, x_m: f64| scale * (x_off[shaft] + x_m);

    // row axes (px), first row's axis at 0
    let reach = |i: usize| (ext_m[i] * scale).max(s.shafts[i].max_radius() * scale + BEARING_PX);
    let mut row_y = vec![0.0; n];
    let mut row_of = vec![0; n];
    for (k, &i) in order.iter().enumerate() {
        row_of[i] = k;
        if k > 0 {
            let prev = order[k - 1];
            row_y[i] = row_y[prev] + reach(prev) + ROW_GAP_PX + reach(i);
        }
    }

    // title and scale bar above the first row
    let top = row_y[order[0]] - reach(order[0]) - 58.0;
    title_and_scale_bar(
        &mut c,
        "Side view: shafts in power-flow order, lengths and diameters to scale",
        top,
        scale,
    );

    // meshes: a spring joining the facing pitch edges; one that passes other rows runs
    // dashed in a lane beside their gears
    let mut lanes = 0;
    for m in &s.meshes {
        let (p, g) = (&s.gears[m.pinion], &s.gears[m.gear]);
        let (xp, xg) = (px(p.shaft, p.position_m), px(g.shaft, g.position_m));
        let (yp, yg) = (row_y[p.shaft], row_y[g.shaft]);
        let down = if yg > yp { 1.0 } else { -1.0 };
        let ya = yp + down * p.pitch_radius_m * scale;
        let yb = yg - down * g.pitch_radius_m * scale;
        let (ra, rb) = (row_of[p.shaft], row_of[g.shaft]);
        if ra.abs_diff(rb) <= 1 {
            let x = (xp + xg) / 2.0;
            c.behind(
                &format!(
                    "<path d=\"{}\" fill=\"none\" stroke=\"{MESH}\" stroke-width=\"1.6\"/>",
                    zigzag(x, ya, yb)
                ),
                Rect::new(x - 6.0, ya, x + 6.0, yb),
            );
            let ym = (ya + yb) / 2.0;
            c.keep_clear(Rect::new(x - 6.0, ya.min(yb), x + 6.0, ya.max(yb)));
            c.label(
                &m.name,
                11.0,
                MESH,
                &[
                    spot(x + 9.0, ym, Align::Start),
                    spot(x - 9.0, ym, Align::End),
                    spot(x + 9.0, ym - 12.0, Align::Start),
                    spot(x - 9.0, ym + 12.0, Align::End),
                ],
            );
            continue;
        }
        // the lane: right of every gear of the rows between that the straight line would cross
        let (lo, hi) = (xp.min(xg) - 8.0, xp.max(xg) + 8.0);
        let between = |sh: usize| {
            let r = row_of[sh];
            r > ra.min(rb) && r < ra.max(rb)
        };
        let right = s
            .gears
            .iter()
            .filter(|o| between(o.shaft))
            .map(|o| {
                let x = px(o.shaft, o.position_m);
                let w = o.face_width_m * scale / 2.0;
                (x - w, x + w)
            })
            .filter(|&(a, b)| a < hi && b > lo)
            .map(|(_, b)| b)
            .fold(hi, f64::max);
        let xl = right + 12.0 + 10.0 * f64::from(lanes);
        lanes += 1;
        let y1 = yp + down * (reach(p.shaft) + 14.0);
        let y2 = yg - down * (reach(g.shaft) + 14.0);
        let (xa, xb) = (
            xp + p.face_width_m * scale / 4.0,
            xg + g.face_width_m * scale / 4.0,
        );
        c.behind(
            &format!(
                "<path d=\"M{xa:.1},{ya:.1} L{xl:.1},{y1:.1} L{xl:.1},{y2:.1} L{xb:.1},{yb:.1}\" fill=\"none\" stroke=\"{MESH}\" stroke-width=\"1.4\" stroke-dasharray=\"5,3\"/>"
            ),
            Rect::new(xa.min(xb), ya, xl + 1.0, yb),
        );
        c.keep_clear(Rect::new(xl - 2.0, y1.min(y2), xl + 2.0, y1.max(y2)));
        let ym = y1 + down * 14.0;
        c.label(
            &m.name,
            11.0,
            MESH,
            &[
                spot(xl + 6.0, ym, Align::Start),
                spot(xl + 6.0, ym + down * 13.0, Align::Start),
                spot(xl + 6.0, y2 - down * 14.0, Align::Start),
                spot(xl + 6.0, y2 - down * 27.0, Align::Start),
                spot(xl - 6.0, y2 - down * 14.0, Align::End),
                spot(xl - 6.0, ym + down * 13.0, Align::End),
                spot(xl + 6.0, (y1 + y2) / 2.0, Align::Start),
            ],
        );
    }

    // couplings: a line between the two ends with a pair of flanges, behind the shafts
    for cp in &s.couplings {
        let (xa, ya) = (px(cp.a.0, cp.a.1), row_y[cp.a.0]);
        let (xb, yb) = (px(cp.b.0, cp.b.1), row_y[cp.b.0]);
        let (mx, my) = ((xa + xb) / 2.0, (ya + yb) / 2.0);
        let (dx, dy) = (xb - xa, yb - ya);
        let len = dx.hypot(dy).max(1e-9);
        let (ux, uy) = (dx / len, dy / len);
        let (nx, ny) = (-uy, ux);
        let flange = |o: f64| {
            let (cx, cy) = (mx + ux * o, my + uy * o);
            format!(
                "M{:.1},{:.1} L{:.1},{:.1}",
                cx - nx * 9.0,
                cy - ny * 9.0,
                cx + nx * 9.0,
                cy + ny * 9.0
            )
        };
        c.behind(
            &format!(
                "<path d=\"M{xa:.1},{ya:.1} L{xb:.1},{yb:.1}\" stroke=\"{COUPLING}\" stroke-width=\"2.5\"/>\
                 <path d=\"{} {}\" stroke=\"{COUPLING}\" stroke-width=\"3.5\"/>",
                flange(-3.0),
                flange(3.0)
            ),
            Rect::new(xa, ya, xb, yb).grown(10.0),
        );
        c.keep_clear(Rect::new(mx - 10.0, my - 10.0, mx + 10.0, my + 10.0));
        c.label(
            &cp.name,
            11.0,
            COUPLING,
            &[
                spot(mx + 14.0, my, Align::Start),
                spot(mx - 14.0, my, Align::End),
                spot(mx, my - 18.0, Align::Middle),
                spot(mx, my + 18.0, Align::Middle),
            ],
        );
    }

    // shafts: centre line, sections, bores; obstacles for the labels
    for (i, sh) in s.shafts.iter().enumerate() {
        let y = row_y[i];
        let (x0, x1) = (px(i, 0.0), px(i, sh.length_m));
        c.behind(
            &format!(
                "<path d=\"M{:.1},{y:.1} H{:.1}\" stroke=\"#888\" stroke-width=\"0.8\" stroke-dasharray=\"12,3,2,3\"/>",
                x0 - 10.0,
                x1 + 10.0
            ),
            Rect::new(x0 - 10.0, y - 1.0, x1 + 10.0, y + 1.0),
        );
        for sec in &sh.sections {
            let (a, b) = (px(i, sec.from_m), px(i, sec.to_m));
            let r = sec.outer_radius_m * scale;
            c.solid(
                &format!(
                    "<rect x=\"{a:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{SHAFT_FILL}\" stroke=\"{SHAFT_STROKE}\" stroke-width=\"1\"/>",
                    y - r,
                    b - a,
                    2.0 * r
                ),
                Rect::new(a, y - r, b, y + r),
            );
            if sec.inner_radius_m > 0.0 {
                let ri = sec.inner_radius_m * scale;
                c.draw(
                    &format!(
                        "<path d=\"M{a:.1},{:.1} H{b:.1} M{a:.1},{:.1} H{b:.1}\" stroke=\"{SHAFT_STROKE}\" stroke-width=\"0.9\" stroke-dasharray=\"4,2\"/>",
                        y - ri,
                        y + ri
                    ),
                    Rect::new(a, y - ri, b, y + ri),
                );
            }
        }
    }

    // gears
    for g in &s.gears {
        let (x, y) = (px(g.shaft, g.position_m), row_y[g.shaft]);
        let (w, h) = (g.face_width_m * scale, 2.0 * g.pitch_radius_m * scale);
        c.solid(
            &format!(
                "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"{GEAR_FILL}\" stroke=\"{GEAR_STROKE}\" stroke-width=\"1.4\" fill-opacity=\"0.92\"/>",
                x - w / 2.0,
                y - h / 2.0
            ),
            Rect::new(x - w / 2.0, y - h / 2.0, x + w / 2.0, y + h / 2.0),
        );
    }

    // bearings: a square with a ball on each side of the shaft
    for b in &s.bearings {
        let sh = &s.shafts[b.shaft];
        let (x, y) = (px(b.shaft, b.position_m), row_y[b.shaft]);
        let r = sh.radius_at(b.position_m) * scale;
        let q = BEARING_PX;
        let x0 = (x - q / 2.0).clamp(px(b.shaft, 0.0), px(b.shaft, sh.length_m) - q);
        for top in [y - r - q, y + r] {
            c.solid(
                &format!(
                    "<rect x=\"{x0:.1}\" y=\"{top:.1}\" width=\"{q}\" height=\"{q}\" fill=\"#fff\" stroke=\"{BEARING_STROKE}\" stroke-width=\"1.2\"/>\
                     <circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.1}\" fill=\"#9cc3e6\" stroke=\"{BEARING_STROKE}\" stroke-width=\"0.8\"/>",
                    x0 + q / 2.0,
                    top + q / 2.0,
                    q / 2.0 - 1.5
                ),
                Rect::new(x0, top, x0 + q, top + q),
            );
        }
    }

    // node ticks on the centre lines, over the shafts and gears
    for (i, sh) in s.shafts.iter().enumerate() {
        let y = row_y[i];
        let d: String = sh
            .nodes_m
            .iter()
            .map(|&xn| format!("M{:.1},{:.1} v6 ", px(i, xn), y - 3.0))
            .collect();
        c.draw(
            &format!(
                "<path class=\"nodes\" d=\"{}\" stroke=\"#222\" stroke-width=\"0.8\"/>",
                d.trim_end()
            ),
            Rect::new(px(i, 0.0), y - 3.0, px(i, sh.length_m), y + 3.0),
        );
    }

    // the driven and the loaded end: an arrow into the shaft's end
    for ((shaft, x_m), note, colour) in [
        (s.driven_end, &s.driven_note, "#222"),
        (s.loaded_end, &s.loaded_note, "#222"),
    ] {
        let sh = &s.shafts[shaft];
        let (x, y) = (px(shaft, x_m), row_y[shaft]);
        let first = x_m < sh.length_m / 2.0;
        let dir = if first { -1.0 } else { 1.0 };
        let tail = x + dir * 34.0;
        let head = x + dir * 3.0;
        c.solid(
            &format!(
                "<path d=\"M{tail:.1},{y:.1} L{head:.1},{y:.1}\" stroke=\"{colour}\" stroke-width=\"1.5\" marker-end=\"url(#arrowhead)\"/>"
            ),
            Rect::new(tail, y - 4.0, head, y + 4.0),
        );
        let align = if first { Align::End } else { Align::Start };
        c.label(
            note,
            10.0,
            colour,
            &[
                spot(tail + dir * 4.0, y, align),
                spot(tail + dir * 4.0, y - 14.0, align),
                spot(tail + dir * 4.0, y + 14.0, align),
                spot(tail, y - 24.0, align),
                spot(tail, y + 24.0, align),
            ],
        );
    }

    // labels: shafts, gears, bearings
    for (i, sh) in s.shafts.iter().enumerate() {
        let y = row_y[i];
        let (x0, x1) = (px(i, 0.0), px(i, sh.length_m));
        let r = sh.radius_at(0.0) * scale;
        let text = format!("{} ({} elements)", sh.name, sh.nodes_m.len() - 1);
        c.label(
            &text,
            12.0,
            "#111",
            &[
                spot(x0 - 14.0, y - r - 9.0, Align::End),
                spot(x0 - 14.0, y + r + 9.0, Align::End),
                spot(x1 + 14.0, y - r - 9.0, Align::Start),
                spot(x1 + 14.0, y + r + 9.0, Align::Start),
                spot(x0 - 44.0, y - r - 22.0, Align::End),
                spot(x1 + 44.0, y + r + 22.0, Align::Start),
            ],
        );
    }
    for g in &s.gears {
        let (x, y) = (px(g.shaft, g.position_m), row_y[g.shaft]);
        let (w, h) = (g.face_width_m * scale, 2.0 * g.pitch_radius_m * scale);
        let text = format!(
            "{} (z {}, d {} mm)",
            g.name,
            g.teeth,
            mm(2.0 * g.pitch_radius_m)
        );
        let (l, r, t, b) = (
            x - w / 2.0 - 5.0,
            x + w / 2.0 + 5.0,
            y - h / 2.0,
            y + h / 2.0,
        );
        c.label(
            &text,
            11.0,
            GEAR_STROKE,
            &[
                spot(r, t + 9.0, Align::Start),
                spot(l, t + 9.0, Align::End),
                spot(r, b - 9.0, Align::Start),
                spot(l, b - 9.0, Align::End),
                spot(r, (t + y) / 2.0, Align::Start),
                spot(l, (t + y) / 2.0, Align::End),
                spot(r, (b + y) / 2.0, Align::Start),
                spot(l, (b + y) / 2.0, Align::End),
                spot(x, t - 9.0, Align::Middle),
                spot(x, b + 9.0, Align::Middle),
            ],
        );
    }
    for b in &s.bearings {
        let sh = &s.shafts[b.shaft];
        let (x, y) = (px(b.shaft, b.position_m), row_y[b.shaft]);
        let r = sh.radius_at(b.position_m) * scale + BEARING_PX;
        c.label(
            &b.name,
            10.0,
            BEARING_STROKE,
            &[
                spot(x, y + r + 9.0, Align::Middle),
                spot(x, y - r - 9.0, Align::Middle),
                spot(x, y + r + 21.0, Align::Middle),
                spot(x, y - r - 21.0, Align::Middle),
                spot(x + 8.0, y + r + 9.0, Align::Start),
                spot(x - 8.0, y + r + 9.0, Align::End),
                spot(x + 8.0, y - r - 9.0, Align::Start),
                spot(x - 8.0, y - r - 9.0, Align::End),
            ],
        );
    }

    // what the symbols are
    let bottom = order.last().map(|&i| row_y[i] + reach(i)).unwrap_or(0.0) + 34.0;
    c.text(
        "Ticks: finite-element nodes. Rectangles: gears (pitch diameter x face width). Squares: bearings.",
        10.0,
        "#333",
        spot(0.0, bottom, Align::Start),
    );
    c.text(
        "Red springs: meshes (dashed lines: meshes past other rows). Green: couplings. Dashed in a shaft: its bore.",
        10.0,
        "#333",
        spot(0.0, bottom + 14.0, Align::Start),
    );
    c
}

#[cfg(test)]
mod tests {
    use crate::config::Config;
    use crate::schematic::Schematic;

    /// The numbers of attribute `name` of every `<rect>` whose fill is `fill`, in order.
    fn rects(svg: &str, fill: &str, name: &str) -> Vec<f64> {
        svg.split("<rect ")
            .skip(1)
            .filter(|r| r.contains(&format!("fill=\"{fill}\"")))
            .map(|r| {
                let k = format!(" {name}=\"");
                let r = &r[r.find(&k).unwrap() + k.len()..];
                r[..r.find('"').unwrap()].parse().unwrap()
            })
            .collect()
    }

    /// The paper's gears are drawn pitch diameter x face width at one scale (to the 0.1 px
    /// the SVG is written with), their shafts' diameter at the same scale.
    #[test]
    fn gears_and_shafts_are_drawn_to_one_scale() {
        let s = Schematic::of_config(&Config::default()).unwrap();
        let c = super::draw(&s);
        let svg = c.group(0.0, 0.0);
        let scale = super::scale(&s);
        let w = rects(&svg, super::GEAR_FILL, "width");
        let h = rects(&svg, super::GEAR_FILL, "height");
        assert_eq!(w.len(), s.gears.len());
        for (g, (w, h)) in s.gears.iter().zip(w.iter().zip(&h)) {
            assert!((w - g.face_width_m * scale).abs() <= 0.05, "{}", g.name);
            assert!(
                (h - 2.0 * g.pitch_radius_m * scale).abs() <= 0.05,
                "{}",
                g.name
            );
        }
        let shafts = rects(&svg, super::SHAFT_FILL, "height");
        assert_eq!(shafts.len(), 3);
        for (sh, h) in s.shafts.iter().zip(&shafts) {
            assert!(
                (h - 2.0 * sh.max_radius() * scale).abs() <= 0.05,
                "{}",
                sh.name
            );
        }
    }
}

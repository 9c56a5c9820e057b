//! The end view: the housing plane (y to the right, z up) seen from +x, to scale. Each shaft's
//! axis at its (y, z) with its sense of rotation about +x, each gear's pitch circle, and each
//! mesh's line of action as the model has it: the unit vector n = (sin a, cos a) on (y, z),
//! a = 180 deg - psi_c + s alpha_w, from the driving gear's base circle at r_bp (-cos a, sin a)
//! to the driven gear's at r_bg (cos a, -sin a), the arrow along n.

use super::{spot, title_and_scale_bar, Schematic};
use crate::plot::canvas::{Align, Canvas, Rect};

/// Larger side of the view at most (px).
const SIZE_PX: f64 = 520.0;

const GEAR_STROKE: &str = "#8a5a00";
const MESH: &str = "#c00";

/// The tangent points of mesh `k`'s line of action on the driving and the driven gear's base
/// circles, (y, z) in m.
pub(crate) fn tangent_points(s: &Schematic, k: usize) -> [[f64; 2]; 2] {
    let m = &s.meshes[k];
    let (p, g) = (&s.gears[m.pinion], &s.gears[m.gear]);
    let (cp, cg) = (s.shafts[p.shaft].axis_m, s.shafts[g.shaft].axis_m);
    let (sa, ca) = m.direction_rad.sin_cos();
    [
        [cp[0] - p.base_radius_m * ca, cp[1] + p.base_radius_m * sa],
        [cg[0] + g.base_radius_m * ca, cg[1] - g.base_radius_m * sa],
    ]
}

/// Draws the end view.
pub fn draw(s: &Schematic) -> Canvas {
    let mut c = Canvas::new();
    let n = s.shafts.len();
    let reach: Vec<f64> = (0..n)
        .map(|i| {
            s.gears
                .iter()
                .filter(|g| g.shaft == i)
                .map(|g| g.pitch_radius_m)
                .fold(s.shafts[i].max_radius(), f64::max)
        })
        .collect();
    let lo_y = (0..n)
        .map(|i| s.shafts[i].axis_m[0] - reach[i])
        .fold(f64::INFINITY, f64::min);
    let hi_y = (0..n)
        .map(|i| s.shafts[i].axis_m[0] + reach[i])
        .fold(f64::NEG_INFINITY, f64::max);
    let lo_z = (0..n)
        .map(|i| s.shafts[i].axis_m[1] - reach[i])
        .fold(f64::INFINITY, f64::min);
    let hi_z = (0..n)
        .map(|i| s.shafts[i].axis_m[1] + reach[i])
        .fold(f64::NEG_INFINITY, f64::max);
    // px per m: the plane in SIZE_PX, at most 1.5 times the side view's scale
    let scale = (SIZE_PX / (hi_y - lo_y).max(hi_z - lo_z)).min(1.5 * super::side_view::scale(s));
    let at = |p: [f64; 2]| (scale * (p[0] - lo_y), scale * (hi_z - p[1]));

    let top = -58.0;
    title_and_scale_bar(
        &mut c,
        "End view from +x: housing plane, y to the right, z up, to scale",
        top,
        scale,
    );

    // base circles of the meshing gears, dashed, behind
    for m in &s.meshes {
        for gi in [m.pinion, m.gear] {
            let g = &s.gears[gi];
            let (x, y) = at(s.shafts[g.shaft].axis_m);
            let r = g.base_radius_m * scale;
            c.behind(
                &format!(
                    "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{r:.1}\" fill=\"none\" stroke=\"#999\" stroke-width=\"0.7\" stroke-dasharray=\"3,3\"/>"
                ),
                Rect::new(x - r, y - r, x + r, y + r),
            );
        }
    }
    // pitch circles
    for g in &s.gears {
        let (x, y) = at(s.shafts[g.shaft].axis_m);
        let r = g.pitch_radius_m * scale;
        c.draw(
            &format!(
                "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{r:.1}\" fill=\"#f6e2b8\" fill-opacity=\"0.25\" stroke=\"{GEAR_STROKE}\" stroke-width=\"1.4\"/>"
            ),
            Rect::new(x - r, y - r, x + r, y + r),
        );
    }
    // axes and senses of rotation
    let mut arc_radius = Vec::new();
    for (i, sh) in s.shafts.iter().enumerate() {
        let (x, y) = at(sh.axis_m);
        let r = (sh.max_radius() * scale).max(2.5);
        let bore = sh
            .sections
            .iter()
            .map(|q| q.inner_radius_m)
            .fold(0.0, f64::max)
            * scale;
        let bore = if bore > 0.0 {
            format!(
                "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{bore:.1}\" fill=\"#fff\" stroke=\"#333\" stroke-width=\"0.9\" stroke-dasharray=\"4,2\"/>"
            )
        } else {
            String::new()
        };
        c.solid(
            &format!(
                "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{r:.1}\" fill=\"#d6d9de\" stroke=\"#333\" stroke-width=\"1\"/>{bore}\
                 <path d=\"M{:.1},{y:.1} h14 M{x:.1},{:.1} v14\" stroke=\"#111\" stroke-width=\"1\"/>",
                x - 7.0,
                y - 7.0,
            ),
            Rect::new(x - r.max(7.0), y - r.max(7.0), x + r.max(7.0), y + r.max(7.0)),
        );
        let smallest = s
            .gears
            .iter()
            .filter(|g| g.shaft == i)
            .map(|g| g.pitch_radius_m)
            .fold(f64::INFINITY, f64::min);
        let rho = if smallest.is_finite() {
            (0.55 * smallest * scale).clamp(12.0, 30.0)
        } else {
            sh.max_radius() * scale + 10.0
        }
        .max(sh.max_radius() * scale + 5.0);
        let p = |deg: f64| {
            let t = deg.to_radians();
            (x + rho * t.cos(), y - rho * t.sin())
        };
        let (a0, a1) = (100.0, 100.0 + sh.sense * 250.0);
        let ((x0, y0), (x1, y1)) = (p(a0), p(a1));
        let sweep = if sh.sense > 0.0 { 0 } else { 1 };
        c.solid(
            &format!(
                "<path d=\"M{x0:.1},{y0:.1} A{rho:.1},{rho:.1} 0 1 {sweep} {x1:.1},{y1:.1}\" fill=\"none\" stroke=\"#222\" stroke-width=\"1.3\" marker-end=\"url(#arrowhead)\"/>"
            ),
            Rect::new(x - rho, y - rho, x + rho, y + rho).grown(3.0),
        );
        arc_radius.push(rho);
    }
    // lines of action
    for (k, m) in s.meshes.iter().enumerate() {
        let [t1, t2] = tangent_points(s, k);
        let ((x1, y1), (x2, y2)) = (at(t1), at(t2));
        // the arrow points along n = (sin a, cos a)
        let (sa, ca) = m.direction_rad.sin_cos();
        let along = (t2[0] - t1[0]) * sa + (t2[1] - t1[1]) * ca >= 0.0;
        let ((xa, ya), (xb, yb)) = if along {
            ((x1, y1), (x2, y2))
        } else {
            ((x2, y2), (x1, y1))
        };
        c.draw(
            &format!(
                "<path d=\"M{xa:.1},{ya:.1} L{xb:.1},{yb:.1}\" stroke=\"{MESH}\" stroke-width=\"1.8\" marker-end=\"url(#arrowhead)\"/>\
                 <circle cx=\"{x1:.1}\" cy=\"{y1:.1}\" r=\"2.2\" fill=\"{MESH}\"/><circle cx=\"{x2:.1}\" cy=\"{y2:.1}\" r=\"2.2\" fill=\"{MESH}\"/>"
            ),
            Rect::new(x1, y1, x2, y2).grown(3.0),
        );
        let (mx, my) = ((x1 + x2) / 2.0, (y1 + y2) / 2.0);
        let len = (x2 - x1).hypot(y2 - y1).max(1e-9);
        let (nx, ny) = (-(y2 - y1) / len, (x2 - x1) / len);
        let text = m.name.clone();
        let mut spots = Vec::new();
        for d in [14.0, 30.0, 48.0, 70.0, 95.0] {
            for sign in [1.0, -1.0] {
                let (sx, sy) = (mx + sign * nx * d, my + sign * ny * d);
                let align = if sign * nx >= 0.0 {
                    Align::Start
                } else {
                    Align::End
                };
                spots.push(spot(sx, sy, align));
            }
        }
        for f in [0.25, 0.75, 0.0, 1.0, -0.3, 1.3] {
            let (qx, qy) = (x1 + f * (x2 - x1), y1 + f * (y2 - y1));
            spots.push(spot(qx + 10.0, qy, Align::Start));
            spots.push(spot(qx - 10.0, qy, Align::End));
        }
        let b = c.label(&text, 11.0, MESH, &spots);
        // a leader from a label set off its line
        let (qx, qy) = (mx.clamp(b.x0, b.x1), my.clamp(b.y0, b.y1));
        if (qx - mx).hypot(qy - my) > 16.0 {
            c.draw(
                &format!(
                    "<path d=\"M{mx:.1},{my:.1} L{qx:.1},{qy:.1}\" stroke=\"{MESH}\" stroke-width=\"0.6\"/>"
                ),
                Rect::new(mx, my, qx, qy),
            );
        }
    }
    // names: shafts at their axes, gears at their pitch circles
    for (i, sh) in s.shafts.iter().enumerate() {
        let (x, y) = at(sh.axis_m);
        let text = format!("{} ({})", sh.name, if sh.sense > 0.0 { "+" } else { "-" });
        let d = arc_radius[i] + 4.0;
        let h = 6.0 + 2.0; // half the text's height and a gap (px)
        let spots = [
            spot(x, y + d + h, Align::Middle),
            spot(x + d + 4.0, y, Align::Start),
            spot(x - d - 4.0, y, Align::End),
            spot(x, y - d - h, Align::Middle),
            spot(x + d, y + d + h, Align::Start),
            spot(x - d, y + d + h, Align::End),
            spot(x + d, y - d - h, Align::Start),
            spot(x - d, y - d - h, Align::End),
            spot(x, y + d + 3.0 * h, Align::Middle),
            spot(x, y - d - 3.0 * h, Align::Middle),
        ];
        c.label(&text, 12.0, "#111", &spots);
    }
    for g in &s.gears {
        let (x, y) = at(s.shafts[g.shaft].axis_m);
        let r = g.pitch_radius_m * scale;
        let mut spots = Vec::new();
        for deg in [
            60.0, 120.0, 300.0, 240.0, 30.0, 150.0, 330.0, 210.0, 90.0, 270.0, 0.0, 180.0, 75.0,
            105.0, 285.0, 255.0,
        ] {
            for out in [5.0, -5.0] {
                let t: f64 = f64::to_radians(deg);
                let (px, py) = (x + (r + out) * t.cos(), y - (r + out) * t.sin());
                let right = (t.cos() >= 0.0) == (out > 0.0);
                let align = if t.cos().abs() < 0.2 {
                    Align::Middle
                } else if right {
                    Align::Start
                } else {
                    Align::End
                };
                let dy = if t.cos().abs() < 0.2 {
                    -8.0 * t.sin().signum() * out.signum()
                } else {
                    0.0
                };
                spots.push(spot(px, py + dy, align));
            }
        }
        c.label(&g.name, 11.0, GEAR_STROKE, &spots);
    }

    // axes and what the symbols are
    let e = c.extent();
    let (ax, ay) = (e.x0 + 4.0, e.y1 + 46.0);
    c.solid(
        &format!(
            "<path d=\"M{ax:.1},{ay:.1} h34\" stroke=\"#222\" stroke-width=\"1.2\" marker-end=\"url(#arrowhead)\"/>\
             <path d=\"M{ax:.1},{ay:.1} v-34\" stroke=\"#222\" stroke-width=\"1.2\" marker-end=\"url(#arrowhead)\"/>\
             <circle cx=\"{ax:.1}\" cy=\"{ay:.1}\" r=\"3.5\" fill=\"none\" stroke=\"#222\"/><circle cx=\"{ax:.1}\" cy=\"{ay:.1}\" r=\"1\" fill=\"#222\"/>"
        ),
        Rect::new(ax - 4.0, ay - 36.0, ax + 36.0, ay + 4.0),
    );
    c.text("y", 11.0, "#222", spot(ax + 40.0, ay, Align::Start));
    c.text("z", 11.0, "#222", spot(ax, ay - 44.0, Align::Middle));
    c.text(
        "x (out of the page)",
        10.0,
        "#222",
        spot(ax + 8.0, ay + 17.0, Align::Start),
    );
    let note_x = ax + 120.0;
    c.text(
        "Arrows at the axes: sense of rotation about +x (+ / - relative to the driven shaft).",
        10.0,
        "#333",
        spot(note_x, ay - 14.0, Align::Start),
    );
    c.text(
        "Solid circles: pitch circles; dashed: base circles. Red: lines of action, arrow along n = (sin a, cos a).",
        10.0,
        "#333",
        spot(note_x, ay, Align::Start),
    );
    // the model's direction a and the working pressure angle of each mesh, three a line
    for (k, chunk) in s.meshes.chunks(3).enumerate() {
        let text: Vec<String> = chunk
            .iter()
            .map(|m| {
                format!(
                    "{}: a = {:.1} deg, alpha_w = {:.2} deg",
                    m.name,
                    m.direction_rad.to_degrees().rem_euclid(360.0),
                    m.working_pressure_angle_rad.to_degrees()
                )
            })
            .collect();
        c.text(
            &text.join("; "),
            10.0,
            MESH,
            spot(note_x, ay + 14.0 * (k as f64 + 1.0), Align::Start),
        );
    }
    c
}

#[cfg(test)]
mod tests {
    use super::tangent_points;
    use crate::config::Config;
    use crate::schematic::Schematic;

    /// The line of action of every mesh of the paper's train crosses the line of centres
    /// between the two axes (the pitch point), at the ratio of the base radii, and is
    /// tangent to both base circles.
    #[test]
    fn the_lines_of_action_cross_the_line_of_centres_at_the_pitch_point() {
        let s = Schematic::of_config(&Config::default()).unwrap();
        for k in 0..s.meshes.len() {
            let m = &s.meshes[k];
            let (p, g) = (&s.gears[m.pinion], &s.gears[m.gear]);
            let (cp, cg) = (s.shafts[p.shaft].axis_m, s.shafts[g.shaft].axis_m);
            let [t1, t2] = tangent_points(&s, k);
            // intersection of t1 + u (t2 - t1) with cp + v (cg - cp)
            let d1 = [t2[0] - t1[0], t2[1] - t1[1]];
            let d2 = [cg[0] - cp[0], cg[1] - cp[1]];
            let det = d1[0] * (-d2[1]) - d1[1] * (-d2[0]);
            let r = [cp[0] - t1[0], cp[1] - t1[1]];
            let u = (r[0] * (-d2[1]) - r[1] * (-d2[0])) / det;
            let v = (d1[0] * r[1] - d1[1] * r[0]) / det;
            assert!(u > 0.0 && u < 1.0, "{}: u = {u}", m.name);
            let share = p.base_radius_m / (p.base_radius_m + g.base_radius_m);
            assert!((v - share).abs() < 1e-9, "{}: v = {v}, {share}", m.name);
        }
    }
}

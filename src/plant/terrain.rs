//! Ground profiles and courses: height, slope and soil as functions of x (thesis 4.5.2).
//!
//! Specs: `flat`, `slope:DEG` (flat run-in to x = 1.2 m then an incline, as the appendix),
//! `bump:HEIGHT[:LENGTH]` (half-sine obstacle from x = 1.2 m, default length 1.2 m),
//! `points:x,y;x,y;…` (piecewise-linear). A course (`config/courses/*.yaml`) chains segments,
//! each with its own profile (relative to its start) and soil; segments must touch exactly.

use nalgebra::Vector2;
use serde::Deserialize;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::physics::Soil;

/// Where the incline or bump of a single-profile spec starts (appendix: Ground_x = 1.2 m).
pub const RUN_IN_M: f64 = 1.2;
/// Terrain start (behind the rover) and end of a single-profile spec, m.
const SPEC_START_M: f64 = -5.0;
const SPEC_END_M: f64 = 60.0;
/// Sampling of curved profiles, m (the appendix samples at 1 cm).
const SAMPLE_M: f64 = 0.01;
const TOUCH_TOL_M: f64 = 1e-9;
/// Segments per bounding box of the ground search.
const BOX_SEGMENTS: usize = 8;

/// How far a box reaches past its vertices, m: far more than the rounding of a projected
/// point (a few ulps of its coordinates), so no segment is ever nearer than its box.
fn box_pad(extent: f64) -> f64 {
    1e-9 + 1e-12 * extent
}

/// A piecewise-linear ground with soils by x.
#[derive(Debug, Clone)]
pub struct Terrain {
    /// Ground vertices, x strictly increasing; flat beyond both ends.
    pts: Vec<Vector2<f64>>,
    /// 1 / |pts[k+1] − pts[k]|² per segment (the ground search projects onto each).
    inv_len2: Vec<f64>,
    /// Bounds of each run of [`BOX_SEGMENTS`] segments (box b holds segments from b · BOX_SEGMENTS):
    /// `[x_min, x_max, y_min, y_max]`, padded outward by [`box_pad`].
    boxes: Vec<[f64; 4]>,
    /// (start_m, end_m, soil index) per segment, contiguous.
    segments: Vec<(f64, f64, usize)>,
    soils: Vec<Soil>,
    pub name: String,
}

/// Closest ground point to a wheel centre.
#[derive(Debug, Clone, Copy)]
pub struct GroundContact {
    pub point: Vector2<f64>,
    /// Distance from the centre to the ground, m.
    pub distance_m: f64,
    /// Outward unit normal of the ground at the contact (towards the wheel centre).
    pub normal: Vector2<f64>,
}

/// One course segment as written in YAML.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpec {
    pub start_m: f64,
    pub end_m: f64,
    /// Profile spec relative to the segment start (`flat`, `slope:DEG`, `bump:H[:L]`,
    /// `points:…`).
    pub profile: String,
    /// Built-in soil name or soil file (relative to the course file).
    pub soil: String,
}

/// A course file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CourseSpec {
    pub name: String,
    pub segments: Vec<SegmentSpec>,
}

/// Profile shapes, relative to a segment's start (x from 0, y from 0).
#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Flat,
    Slope { deg: f64 },
    Bump { height: f64, length: f64 },
    Points(Vec<(f64, f64)>),
}

fn parse_shape(spec: &str) -> Result<Shape> {
    let bad = |why: &str| Error::InvalidParameter {
        what: format!("terrain '{spec}'"),
        value: f64::NAN,
        reason: why.to_string(),
    };
    let num = |s: &str, what: &str| -> Result<f64> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(&format!("{what} '{s}' is not a number")))
    };
    let mut parts = spec.trim().splitn(2, ':');
    let kind = parts.next().unwrap_or("");
    let rest = parts.next();
    match (kind, rest) {
        ("flat", None) => Ok(Shape::Flat),
        ("slope", Some(d)) => {
            let deg = num(d, "slope angle")?;
            if deg.abs() >= 60.0 {
                return Err(bad("slope must be within ±60°"));
            }
            Ok(Shape::Slope { deg })
        }
        ("bump", Some(args)) => {
            let mut it = args.split(':');
            let height = num(it.next().unwrap_or(""), "bump height")?;
            let length = match it.next() {
                Some(l) => num(l, "bump length")?,
                None => RUN_IN_M,
            };
            if length <= 0.0 || height.abs() > length {
                return Err(bad("bump length must be positive and at least its height"));
            }
            Ok(Shape::Bump { height, length })
        }
        ("points", Some(list)) => {
            let mut pts = Vec::new();
            for pair in list.split(';').filter(|p| !p.trim().is_empty()) {
                let mut xy = pair.split(',');
                let x = num(xy.next().unwrap_or(""), "x")?;
                let y = num(xy.next().unwrap_or(""), "y")?;
                pts.push((x, y));
            }
            if pts.len() < 2 || pts.windows(2).any(|w| w[1].0 <= w[0].0) {
                return Err(bad("points need at least two vertices with increasing x"));
            }
            Ok(Shape::Points(pts))
        }
        _ => Err(bad(
            "expected flat, slope:DEG, bump:HEIGHT[:LENGTH] or points:x,y;x,y;…",
        )),
    }
}

/// Appends the vertices of `shape` over [x0, x0 + len] starting at height y0.
fn append_shape(pts: &mut Vec<Vector2<f64>>, shape: &Shape, x0: f64, len: f64, y0: f64) {
    let mut push = |x: f64, y: f64| {
        if pts.last().is_none_or(|p| x > p.x + 1e-12) {
            pts.push(Vector2::new(x, y));
        }
    };
    match shape {
        Shape::Flat => {
            push(x0, y0);
            push(x0 + len, y0);
        }
        Shape::Slope { deg } => {
            push(x0, y0);
            push(x0 + len, y0 + len * deg.to_radians().tan());
        }
        Shape::Bump { height, length } => {
            let n = (length / SAMPLE_M).ceil().max(2.0) as usize;
            let l = length.min(len);
            for i in 0..=n {
                let x = l * i as f64 / n as f64;
                push(
                    x0 + x,
                    y0 + height * (std::f64::consts::PI * x / length).sin(),
                );
            }
            push(x0 + len, pts_last_y(l, *height, *length, y0));
        }
        Shape::Points(list) => {
            push(x0, y0);
            let mut last = y0;
            for &(x, y) in list.iter().filter(|(x, _)| *x > 0.0 && *x <= len) {
                push(x0 + x, y0 + y);
                last = y0 + y;
            }
            push(x0 + len, last);
        }
    }
}

fn pts_last_y(l: f64, h: f64, length: f64, y0: f64) -> f64 {
    y0 + h * (std::f64::consts::PI * l / length).sin()
}

impl Terrain {
    /// A single-profile terrain from a spec string on one soil.
    pub fn from_spec(spec: &str, soil: Soil) -> Result<Terrain> {
        let shape = parse_shape(spec)?;
        let mut pts = Vec::new();
        match &shape {
            Shape::Flat => append_shape(
                &mut pts,
                &shape,
                SPEC_START_M,
                SPEC_END_M - SPEC_START_M,
                0.0,
            ),
            // Absolute vertices, flat before the first and after the last.
            Shape::Points(list) => pts.extend(list.iter().map(|&(x, y)| Vector2::new(x, y))),
            _ => {
                let run_in = RUN_IN_M - SPEC_START_M;
                append_shape(&mut pts, &Shape::Flat, SPEC_START_M, run_in, 0.0);
                append_shape(&mut pts, &shape, RUN_IN_M, SPEC_END_M - RUN_IN_M, 0.0);
            }
        }
        Ok(Terrain::assemble(
            pts,
            vec![(f64::NEG_INFINITY, f64::INFINITY, 0)],
            vec![soil],
            spec.to_string(),
        ))
    }

    /// Reads a course file; soils named by path are resolved relative to it.
    pub fn from_course_file(path: &Path) -> Result<Terrain> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Terrain::from_course_str(&text, path)
    }

    /// Parses and validates a course (contiguous segments, valid profiles and soils).
    pub fn from_course_str(text: &str, origin: &Path) -> Result<Terrain> {
        let spec: CourseSpec =
            serde_yaml::from_str(text).map_err(|e| Error::yaml_in(origin, text, &e))?;
        let cfg_err = |i: usize, msg: String| Error::Config {
            file: origin.to_path_buf(),
            line: line_of_nth(text, "start_m", i),
            msg: format!("segments[{i}]: {msg}"),
        };
        if spec.segments.is_empty() {
            return Err(Error::Config {
                file: origin.to_path_buf(),
                line: None,
                msg: "segments: a course needs at least one segment".into(),
            });
        }
        let base: PathBuf = origin.parent().map(Path::to_path_buf).unwrap_or_default();
        let mut pts: Vec<Vector2<f64>> = Vec::new();
        let mut segments = Vec::new();
        let mut soils: Vec<Soil> = Vec::new();
        let mut y = 0.0;
        for (i, seg) in spec.segments.iter().enumerate() {
            if !(seg.start_m.is_finite() && seg.end_m.is_finite() && seg.end_m > seg.start_m) {
                return Err(cfg_err(
                    i,
                    format!(
                        "end_m ({}) must be greater than start_m ({})",
                        seg.end_m, seg.start_m
                    ),
                ));
            }
            if let Some(&(_, prev_end, _)) = segments.last() {
                let gap: f64 = seg.start_m - prev_end;
                if gap > TOUCH_TOL_M {
                    return Err(cfg_err(
                        i,
                        format!(
                            "gap of {gap:.4} m between the previous segment's end_m ({prev_end}) \
                         and start_m ({})",
                            seg.start_m
                        ),
                    ));
                }
                if gap < -TOUCH_TOL_M {
                    return Err(cfg_err(
                        i,
                        format!(
                            "overlaps the previous segment by {:.4} m (previous end_m {prev_end}, \
                         start_m {})",
                            -gap, seg.start_m
                        ),
                    ));
                }
            }
            let shape =
                parse_shape(&seg.profile).map_err(|e| cfg_err(i, format!("profile: {e}")))?;
            let soil_path = base.join(&seg.soil);
            let soil = if Soil::builtin_names().contains(&seg.soil.as_str()) || !soil_path.exists()
            {
                Soil::resolve(&seg.soil)
            } else {
                Soil::from_file(&soil_path)
            }
            .map_err(|e| cfg_err(i, format!("soil: {e}")))?;
            let idx = match soils.iter().position(|s| *s == soil) {
                Some(k) => k,
                None => {
                    soils.push(soil);
                    soils.len() - 1
                }
            };
            let len = seg.end_m - seg.start_m;
            append_shape(&mut pts, &shape, seg.start_m, len, y);
            y = pts.last().map_or(y, |p| p.y);
            segments.push((seg.start_m, seg.end_m, idx));
        }
        Ok(Terrain::assemble(pts, segments, soils, spec.name))
    }

    /// A terrain from absolute ground vertices (x strictly increasing, flat beyond both ends)
    /// and soil segments `(start_m, end_m, soil)` covering it in order (the first soil before
    /// the first segment, the last one after the last). Used by the bag replay, which builds
    /// the ground from the terrain stream as the rover drives.
    pub fn from_parts(
        name: &str,
        vertices: &[[f64; 2]],
        segments: Vec<(f64, f64, Soil)>,
    ) -> Result<Terrain> {
        let bad = |reason: String| Error::InvalidParameter {
            what: format!("terrain '{name}'"),
            value: f64::NAN,
            reason,
        };
        if vertices.len() < 2 || segments.is_empty() {
            return Err(bad(
                "needs at least two vertices and one soil segment".into()
            ));
        }
        for (i, w) in vertices.windows(2).enumerate() {
            let ok = w.iter().all(|p| p[0].is_finite() && p[1].is_finite());
            if !ok || w[1][0] <= w[0][0] {
                return Err(bad(format!(
                    "vertex {} must be finite with x greater than the previous one",
                    i + 1
                )));
            }
        }
        let mut soils: Vec<Soil> = Vec::new();
        let mut segs = Vec::with_capacity(segments.len());
        for (start, end, soil) in segments {
            if end.partial_cmp(&start) != Some(std::cmp::Ordering::Greater) {
                return Err(bad(format!("soil segment [{start}, {end}] is empty")));
            }
            if let Some(&(_, prev_end, _)) = segs.last() {
                let prev_end: f64 = prev_end;
                if (start - prev_end).abs() > TOUCH_TOL_M {
                    return Err(bad(format!(
                        "soil segment at {start} m does not touch {prev_end} m"
                    )));
                }
            }
            let idx = match soils.iter().position(|s| *s == soil) {
                Some(k) => k,
                None => {
                    soils.push(soil);
                    soils.len() - 1
                }
            };
            segs.push((start, end, idx));
        }
        Ok(Terrain::assemble(
            vertices.iter().map(|p| Vector2::new(p[0], p[1])).collect(),
            segs,
            soils,
            name.to_string(),
        ))
    }

    /// The terrain of these vertices (continued flat beyond both ends), soil segments and
    /// soils.
    fn assemble(
        pts: Vec<Vector2<f64>>,
        segments: Vec<(f64, f64, usize)>,
        soils: Vec<Soil>,
        name: String,
    ) -> Terrain {
        let pts = extend_flat(pts);
        let inv_len2 = pts
            .windows(2)
            .map(|w| 1.0 / (w[1] - w[0]).norm_squared())
            .collect();
        let segment_count = pts.len().saturating_sub(1);
        let boxes = (0..segment_count.div_ceil(BOX_SEGMENTS))
            .map(|b| {
                let last = ((b + 1) * BOX_SEGMENTS).min(segment_count);
                let run = pts.get(b * BOX_SEGMENTS..=last).unwrap_or(&[]);
                let mut bx = [
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                ];
                for p in run {
                    bx = [
                        bx[0].min(p.x),
                        bx[1].max(p.x),
                        bx[2].min(p.y),
                        bx[3].max(p.y),
                    ];
                }
                let pad = box_pad(bx.iter().fold(0.0, |m: f64, v| m.max(v.abs())));
                [bx[0] - pad, bx[1] + pad, bx[2] - pad, bx[3] + pad]
            })
            .collect();
        Terrain {
            pts,
            inv_len2,
            boxes,
            segments,
            soils,
            name,
        }
    }

    /// Ground vertices (for plots).
    pub fn vertices(&self) -> &[Vector2<f64>] {
        &self.pts
    }

    /// Ground height at x, m.
    pub fn height(&self, x: f64) -> f64 {
        let i = self.pts.partition_point(|p| p.x <= x);
        match (
            i.checked_sub(1).and_then(|k| self.pts.get(k)),
            self.pts.get(i),
        ) {
            (Some(a), Some(b)) => a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x),
            (Some(a), None) => a.y,
            (None, Some(b)) => b.y,
            (None, None) => 0.0,
        }
    }

    /// Ground slope angle at x, radians.
    pub fn slope_rad(&self, x: f64) -> f64 {
        let i = self.pts.partition_point(|p| p.x <= x);
        match (
            i.checked_sub(1).and_then(|k| self.pts.get(k)),
            self.pts.get(i),
        ) {
            (Some(a), Some(b)) => (b.y - a.y).atan2(b.x - a.x),
            _ => 0.0,
        }
    }

    /// Index of the soil at x (the first segment's before the course, the last one's after).
    pub fn soil_index_at(&self, x: f64) -> usize {
        let i = self
            .segments
            .partition_point(|s| s.1 <= x)
            .min(self.segments.len().saturating_sub(1));
        self.segments.get(i).map_or(0, |s| s.2)
    }

    /// Soil by index (clamped; a terrain always has at least one soil).
    pub fn soil(&self, index: usize) -> &Soil {
        &self.soils[index.min(self.soils.len() - 1)]
    }

    /// Soil at x.
    pub fn soil_at(&self, x: f64) -> &Soil {
        self.soil(self.soil_index_at(x))
    }

    /// All soils of the terrain.
    pub fn soils(&self) -> &[Soil] {
        &self.soils
    }

    /// Closest ground point to `centre` among the ground within `reach` of it in x.
    pub fn closest(&self, centre: Vector2<f64>, reach: f64) -> GroundContact {
        let mut from = self
            .pts
            .partition_point(|p| p.x < centre.x - reach)
            .saturating_sub(1);
        self.closest_from(centre, reach, &mut from)
    }

    /// [`Terrain::closest`] for a point that moves a little between calls: `from` is the
    /// first vertex of the window the last call used (any index is valid; near the answer,
    /// the window is found by a short walk instead of two searches). Updated on return.
    pub fn closest_from(
        &self,
        centre: Vector2<f64>,
        reach: f64,
        from: &mut usize,
    ) -> GroundContact {
        let best = self.nearest_segment(centre, reach, from);
        self.contact(centre, best)
    }

    /// The segment of the window nearest `centre` and its squared distance, the first of
    /// equals; `(∞, usize::MAX)` when no segment answered. `from` as for
    /// [`Terrain::closest_from`].
    #[inline(always)]
    fn nearest_segment(&self, centre: Vector2<f64>, reach: f64, from: &mut usize) -> (f64, usize) {
        let pts = &self.pts;
        let n = pts.len();
        let (x_lo, x_hi) = (centre.x - reach, centre.x + reach);
        // lo: the last vertex left of x − reach (or the first vertex).
        let mut lo = (*from).min(n.saturating_sub(1));
        let mut walked = false;
        for _ in 0..16 {
            if lo + 1 < n && pts[lo + 1].x < x_lo {
                lo += 1;
            } else if lo > 0 && pts[lo].x >= x_lo {
                lo -= 1;
            } else {
                walked = true;
                break;
            }
        }
        if !walked {
            lo = pts.partition_point(|p| p.x < x_lo).saturating_sub(1);
        }
        *from = lo;
        // The window's segments: k ≥ lo whose first vertex is at most x + reach (x increases
        // strictly). The nearest by squared distance, the first of equals; a box of segments
        // farther than the best so far is skipped, since none of its segments can be nearer
        // (or as near). Only the winner is measured again for its point, and pays for the
        // root and its normal.
        let segment_count = n.saturating_sub(1);
        let gap2 = |bx: &[f64; 4]| {
            let dx = (bx[0] - centre.x).max(centre.x - bx[1]).max(0.0);
            let dy = (bx[2] - centre.y).max(centre.y - bx[3]).max(0.0);
            dx * dx + dy * dy
        };
        // Box b's segments in the window, or None past the window's end.
        let box_window = |b: usize| {
            let start = (b * BOX_SEGMENTS).max(lo);
            let end = ((b + 1) * BOX_SEGMENTS).min(segment_count);
            match pts.get(start) {
                Some(p) if start < end && p.x <= x_hi => Some(start..end),
                _ => None,
            }
        };
        // The box under the centre first (the window's last if the centre is past it), then
        // the window's others.
        let first_box = lo / BOX_SEGMENTS;
        let mut centre_box = first_box;
        while self
            .boxes
            .get(centre_box)
            .is_some_and(|bx| bx[1] < centre.x)
            && box_window(centre_box + 1).is_some()
        {
            centre_box += 1;
        }
        let mut best = (f64::INFINITY, usize::MAX);
        if let Some(segments) = box_window(centre_box) {
            self.measure(segments, x_hi, centre, &mut best);
        }
        let mut b = first_box;
        while let (Some(bx), Some(segments)) = (self.boxes.get(b), box_window(b)) {
            if b != centre_box && gap2(bx) <= best.0 {
                self.measure(segments, x_hi, centre, &mut best);
            }
            b += 1;
        }
        best
    }

    /// Segments `segments` whose first vertex is at most `x_hi`, measured into `best`
    /// (squared distance and index, the first of equals).
    #[inline(always)]
    fn measure(
        &self,
        segments: std::ops::Range<usize>,
        x_hi: f64,
        centre: Vector2<f64>,
        best: &mut (f64, usize),
    ) {
        let (start, end) = (segments.start, segments.end);
        let (Some(starts), Some(ends), Some(inv)) = (
            self.pts.get(start..end),
            self.pts.get(start + 1..end + 1),
            self.inv_len2.get(start..end),
        ) else {
            return;
        };
        // (Zipped slices, not `windows(2)`: LLVM reliably makes them a counted loop.)
        for (j, ((&a, &b), &inv_len2)) in starts.iter().zip(ends).zip(inv).enumerate() {
            if a.x > x_hi {
                break;
            }
            let d2 = (centre - Self::foot(a, b, inv_len2, centre).0).norm_squared();
            let k = start + j;
            if d2 < best.0 || (d2 == best.0 && k < best.1) {
                *best = (d2, k);
            }
        }
    }

    /// The contact with segment `best.1` at squared distance `best.0`: its point, the signed
    /// distance and the normal; the flat ground under the centre when no segment answered.
    #[inline(always)]
    fn contact(&self, centre: Vector2<f64>, best: (f64, usize)) -> GroundContact {
        let pts = &self.pts;
        // (No segment answered: k = usize::MAX, and neither look-up below finds one.)
        let k = best.1;
        let nearest = match (pts.get(k..k.saturating_add(2)), self.inv_len2.get(k)) {
            (Some(&[a, b]), Some(&inv_len2)) => {
                let (p, u) = Self::foot(a, b, inv_len2, centre);
                Some((best.0, p, b - a, u > 0.0 && u < 1.0))
            }
            _ => None,
        };
        match nearest {
            Some((d2, p, ab, interior)) if d2.is_finite() => {
                let d = d2.sqrt();
                let up = Vector2::new(-ab.y, ab.x).normalize();
                // Inside a segment the normal is the segment's own; at a vertex, the
                // direction to the centre.
                let normal = if interior || d <= 1e-12 {
                    up
                } else {
                    (centre - p) / d
                };
                // A centre below the ground: keep the signed distance negative.
                let below = (centre - p).dot(&up) < 0.0;
                GroundContact {
                    point: p,
                    distance_m: if below { -d } else { d },
                    normal: if below { up } else { normal },
                }
            }
            // (The flat fallback, a search of its own, only when no segment answered.)
            _ => {
                let p = Vector2::new(centre.x, self.height(centre.x));
                GroundContact {
                    point: p,
                    distance_m: centre.y - p.y,
                    normal: Vector2::new(0.0, 1.0),
                }
            }
        }
    }

    /// The point of segment [a, b] (1 / |b − a|² = `inv_len2`) nearest `centre`, and the
    /// projection's parameter u along it (inside the segment for 0 < u < 1).
    #[inline(always)]
    fn foot(
        a: Vector2<f64>,
        b: Vector2<f64>,
        inv_len2: f64,
        centre: Vector2<f64>,
    ) -> (Vector2<f64>, f64) {
        let ab = b - a;
        let u = (centre - a).dot(&ab) * inv_len2;
        (a + ab * u.clamp(0.0, 1.0), u)
    }
}

/// How far the ground continues flat beyond both ends, m: farther than any bounded run
/// drives (a day at the motors' no-load speed is under 70 km).
pub const RUN_OUT_M: f64 = 1.0e6;

/// Continues the ground flat for [`RUN_OUT_M`] beyond both ends.
fn extend_flat(mut pts: Vec<Vector2<f64>>) -> Vec<Vector2<f64>> {
    if let (Some(first), Some(last)) = (pts.first().copied(), pts.last().copied()) {
        pts.insert(0, Vector2::new(first.x - RUN_OUT_M, first.y));
        pts.push(Vector2::new(last.x + RUN_OUT_M, last.y));
    }
    pts
}

/// 1-based line of the `n`th occurrence of `key:` in `text`.
pub fn line_of_nth(text: &str, key: &str, n: usize) -> Option<usize> {
    let pat = format!("{key}:");
    text.lines()
        .enumerate()
        .filter(|(_, l)| l.contains(&pat))
        .nth(n)
        .map(|(i, _)| i + 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The window's nearest segment and its squared distance by measuring every segment,
    /// the first of equals.
    fn full_scan(t: &Terrain, c: Vector2<f64>, reach: f64) -> (f64, usize) {
        let lo = t
            .pts
            .partition_point(|p| p.x < c.x - reach)
            .saturating_sub(1);
        let hi = (lo + t.pts[lo..].partition_point(|p| p.x <= c.x + reach) + 1).min(t.pts.len());
        let mut best = (f64::INFINITY, usize::MAX);
        for (k, w) in t.pts[lo..hi].windows(2).enumerate() {
            let (p, _) = Terrain::foot(w[0], w[1], 1.0 / (w[1] - w[0]).norm_squared(), c);
            let d2 = (c - p).norm_squared();
            if d2 < best.0 {
                best = (d2, lo + k);
            }
        }
        best
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]
        /// From any starting vertex, the walked window gives what the searched one gives, bit
        /// for bit, and leaves the start where a search would put it.
        #[test]
        fn a_search_from_any_start_finds_the_same_ground(
            ys in proptest::collection::vec(-0.3f64..0.3, 2..80),
            dx in 0.002f64..0.08,
            cx in -0.5f64..4.0,
            cy in -0.2f64..0.6,
            reach in 0.05f64..0.4,
            start in 0usize..100,
        ) {
            let vertices: Vec<[f64; 2]> =
                ys.iter().enumerate().map(|(i, &y)| [i as f64 * dx, y]).collect();
            let soil = Soil::builtin("dry_sand").unwrap();
            let t = Terrain::from_parts("test", &vertices, vec![(0.0, 10.0, soil)]).unwrap();
            let c = Vector2::new(cx, cy);
            let searched = t.closest(c, reach);
            let mut from = start;
            let walked = t.closest_from(c, reach, &mut from);
            prop_assert_eq!(walked.point, searched.point);
            prop_assert_eq!(walked.distance_m.to_bits(), searched.distance_m.to_bits());
            prop_assert_eq!(walked.normal, searched.normal);
            let lo = t.pts.partition_point(|p| p.x < cx - reach).saturating_sub(1);
            prop_assert_eq!(from, lo);
        }

        /// The boxed search finds the segment that measuring every segment of the window
        /// finds, at the same distance bit for bit: on rough ground, on ground of few heights
        /// (many equal distances, where the first segment must win) and far from the origin.
        #[test]
        fn skipping_boxes_finds_the_segment_a_full_scan_finds(
            ys in proptest::collection::vec(0usize..4, 2..120),
            rough in proptest::collection::vec(-0.05f64..0.05, 120),
            smooth in proptest::bool::ANY,
            dx in 0.002f64..0.08,
            x0 in prop_oneof![Just(0.0), Just(5.0e5)],
            cx in -0.5f64..6.0,
            cy in -0.2f64..0.6,
            reach in 0.0f64..0.6,
        ) {
            let vertices: Vec<[f64; 2]> = ys
                .iter()
                .zip(&rough)
                .enumerate()
                .map(|(i, (&y, &r))| {
                    let y = 0.05 * y as f64 + if smooth { 0.0 } else { r };
                    [x0 + i as f64 * dx, y]
                })
                .collect();
            let soil = Soil::builtin("dry_sand").unwrap();
            let t = Terrain::from_parts("test", &vertices, vec![(0.0, 10.0, soil)]).unwrap();
            let c = Vector2::new(x0 + cx, cy);
            let mut from = 0;
            let (d2, k) = t.nearest_segment(c, reach, &mut from);
            let (scan_d2, scan_k) = full_scan(&t, c, reach);
            prop_assert_eq!(k, scan_k);
            prop_assert_eq!(d2.to_bits(), scan_d2.to_bits());
        }
    }
}

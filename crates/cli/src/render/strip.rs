//! One world-scale strip: every snapshot's outlines overlaid in the x–z plane (equal aspect,
//! axes in metres), the ground and terrain boxes behind them, the trunk's path as a thin line
//! and each pose's label (its time) under it, in the pose's colour. Colours run along time
//! (dark blue → green); the primitives on the far side of the trunk (larger y: the left legs
//! seen from the robot's right) are drawn first and paler.

use std::path::Path;

use anyhow::{Context, Result, anyhow, bail};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::plot::register_font;
use crate::render::animation::write_gif;
use crate::render::project::{Outline, Point2};

/// The strip's look: sizes in pixels, paddings in metres.
#[derive(Clone, Debug, PartialEq)]
pub struct StripStyle {
    /// Image width (px); the height follows from the scene at equal aspect.
    pub width: u32,
    /// Title font size (px).
    pub title_font: u32,
    /// Axis description and tick label font size (px).
    pub axis_font: u32,
    /// Pose label font size (px).
    pub label_font: u32,
    /// Outer margin (px).
    pub margin: u32,
    /// Room for the title above the plot (px).
    pub title_area: u32,
    /// Room for the x ticks and description (px).
    pub x_label_area: u32,
    /// Room for the z ticks and description (px).
    pub y_label_area: u32,
    /// Free space around the scene (m).
    pub pad: f64,
    /// Gap between a pose's lowest point and its label (m).
    pub label_gap: f64,
    /// Depth of ground shown below z = 0 when no label needs more (m).
    pub ground_depth: f64,
}

impl Default for StripStyle {
    fn default() -> Self {
        StripStyle {
            width: 2400,
            title_font: 44,
            axis_font: 36,
            label_font: 32,
            margin: 20,
            title_area: 70,
            x_label_area: 100,
            y_label_area: 120,
            pad: 0.25,
            label_gap: 0.03,
            ground_depth: 0.15,
        }
    }
}

impl StripStyle {
    /// The look of an animation frame `width` px wide (a README-sized GIF): fonts and margins
    /// at about a third of the strip's.
    pub fn animation(width: u32) -> Self {
        StripStyle {
            width,
            title_font: 16,
            axis_font: 16,
            label_font: 16,
            margin: 8,
            title_area: 30,
            x_label_area: 44,
            y_label_area: 56,
            ..StripStyle::default()
        }
    }

    /// Checks the sizes leave a plot area and the paddings are finite and ≥ 0.
    pub fn validate(&self) -> Result<()> {
        let used = 2 * self.margin + self.y_label_area;
        if self.width < used + 100 {
            bail!(
                "--width {} px leaves no room for the plot (at least {} px)",
                self.width,
                used + 100
            );
        }
        for (name, v) in [
            ("pad", self.pad),
            ("label_gap", self.label_gap),
            ("ground_depth", self.ground_depth),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                bail!("strip style `{name}` = {v} must be finite and ≥ 0");
            }
        }
        Ok(())
    }

    /// Width of the plot area (px).
    fn area_width(&self) -> u32 {
        self.width - 2 * self.margin - self.y_label_area
    }

    /// Image height (px) for a plot area of `area_height` px.
    fn height(&self, area_height: u32) -> u32 {
        area_height + 2 * self.margin + self.title_area + self.x_label_area
    }
}

/// One pose of the strip.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// Outlines, drawing order (farthest first).
    pub outlines: Vec<Outline>,
    /// World y of the trunk (m): outlines beyond it are the far side.
    pub trunk_y: f64,
    /// Label lines under the pose.
    pub label: Vec<String>,
}

/// What the strip shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Title above the plot.
    pub title: String,
    /// The poses, in time order.
    pub snapshots: Vec<Snapshot>,
    /// Whether the ground `z ≤ 0` is there.
    pub ground: bool,
    /// Terrain boxes' side views (x–z rectangles).
    pub boxes: Vec<Vec<Point2>>,
    /// The trunk's path over the shown interval (x, z).
    pub path: Vec<Point2>,
}

/// What was drawn: image size and the plot's scale along each axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripInfo {
    /// Image (width, height) in px.
    pub size: (u32, u32),
    /// Plot-area pixels per metre along x.
    pub px_per_m_x: f64,
    /// Plot-area pixels per metre along z.
    pub px_per_m_z: f64,
}

/// A label placed in world coordinates: top centre and size (m).
#[derive(Clone, Copy, Debug)]
struct Placed {
    x: f64,
    top: f64,
    w: f64,
    h: f64,
}

impl Placed {
    /// Whether the two rectangles share more than a sliver ([`TOUCH`]) of area.
    fn overlaps(&self, o: &Placed) -> bool {
        (self.x - o.x).abs() < 0.5 * (self.w + o.w) - TOUCH
            && self.top > o.top - o.h + TOUCH
            && o.top > self.top - self.h + TOUCH
    }
}

/// Rectangles that share an edge up to this (m) do not overlap: labels stacked exactly one
/// under the other would otherwise collide by rounding.
const TOUCH: f64 = 1e-9;

/// Colour of snapshot `i` of `n`: a dark-blue → teal → green ramp (viridis, 0–0.8).
fn ramp(i: usize, n: usize) -> RGBColor {
    const STOPS: [(u8, u8, u8); 5] = [
        (68, 1, 84),
        (59, 82, 139),
        (33, 145, 140),
        (53, 183, 121),
        (122, 209, 81),
    ];
    let s = if n > 1 {
        i as f64 / (n - 1) as f64
    } else {
        0.0
    } * (STOPS.len() - 1) as f64;
    let k = (s.floor() as usize).min(STOPS.len() - 2);
    let f = s - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// `c` mixed with white by `f ∈ [0, 1]`.
fn pale(c: RGBColor, f: f64) -> RGBColor {
    let m = |x: u8| (x as f64 + f * (255.0 - x as f64)).round() as u8;
    RGBColor(m(c.0), m(c.1), m(c.2))
}

/// (min, max) of `f` over every point, or `None` without points.
fn span<'a>(
    points: impl Iterator<Item = &'a Point2>,
    f: impl Fn(&Point2) -> f64,
) -> Option<(f64, f64)> {
    points.fold(None, |acc, p| {
        let v = f(p);
        Some(match acc {
            None => (v, v),
            Some((lo, hi)) => (lo.min(v), hi.max(v)),
        })
    })
}

/// Every outline point of the snapshots.
fn pose_points(scene: &Scene) -> impl Iterator<Item = &Point2> {
    scene
        .snapshots
        .iter()
        .flat_map(|s| s.outlines.iter().flat_map(|o| o.points.iter()))
}

/// Size (w, h) in px of `lines` of text in `font`.
fn text_size(lines: &[String], font: &TextStyle) -> Result<(u32, u32)> {
    let mut buf = vec![0u8; 3];
    let probe = BitMapBackend::with_buffer(&mut buf, (1, 1)).into_drawing_area();
    let (mut w, mut h) = (0, 0);
    for l in lines {
        let (lw, lh) = probe
            .estimate_text_size(l, font)
            .map_err(|e| anyhow!("cannot measure the label `{l}`: {e}"))?;
        w = w.max(lw);
        h += lh + 2;
    }
    Ok((w, h))
}

/// Bounding box of a snapshot's outlines as a [`Placed`], or `None` without outlines.
fn bounds(s: &Snapshot) -> Option<Placed> {
    let pts = || s.outlines.iter().flat_map(|o| o.points.iter());
    let ((x0, x1), (z0, z1)) = (span(pts(), |p| p[0])?, span(pts(), |p| p[1])?);
    Some(Placed {
        x: 0.5 * (x0 + x1),
        top: z1,
        w: x1 - x0,
        h: z1 - z0,
    })
}

/// Places each snapshot's label under its pose, or over it, or just under one of the labels
/// placed before, at the first place clear of those labels and of the other poses' bounding
/// boxes; when none is, under the labels it would overlap (clear of labels only).
fn place_labels(
    scene: &Scene,
    px_per_m: f64,
    style: &StripStyle,
    font: &TextStyle,
) -> Result<Vec<Placed>> {
    let boxes: Vec<Option<Placed>> = scene.snapshots.iter().map(bounds).collect();
    let mut placed: Vec<Placed> = Vec::new();
    for (i, s) in scene.snapshots.iter().enumerate() {
        let Some(own) = boxes[i] else {
            placed.push(Placed {
                x: 0.0,
                top: 0.0,
                w: 0.0,
                h: 0.0,
            });
            continue;
        };
        let (w, h) = text_size(&s.label, font)?;
        let (w, h) = (w as f64 / px_per_m, h as f64 / px_per_m);
        let at = |top: f64| Placed {
            x: own.x,
            top,
            w,
            h,
        };
        let under = own.top - own.h - style.label_gap;
        let clear = |p: &Placed| {
            !placed.iter().any(|o| o.overlaps(p))
                && !boxes
                    .iter()
                    .enumerate()
                    .any(|(k, b)| k != i && b.is_some_and(|b| b.overlaps(p)))
        };
        // under the pose, over it, then just under each label placed below `under`
        let mut lower: Vec<f64> = placed
            .iter()
            .map(|o| o.top - o.h - 0.2 * style.label_gap)
            .filter(|&t| t < under)
            .collect();
        lower.sort_by(|a, b| b.total_cmp(a));
        let mut tries = vec![at(under), at(own.top + style.label_gap + h)];
        tries.extend(lower.into_iter().map(at));
        let p = match tries.into_iter().find(|p| clear(p)) {
            Some(p) => p,
            None => {
                let mut p = at(under);
                while let Some(o) = placed.iter().find(|o| o.overlaps(&p)) {
                    p.top = o.top - o.h - 0.2 * style.label_gap;
                }
                p
            }
        };
        placed.push(p);
    }
    Ok(placed)
}

/// The strip's world window (m), its labels and its image size.
struct Layout {
    x: (f64, f64),
    z: (f64, f64),
    labels: Vec<Placed>,
    size: (u32, u32),
}

/// The window around the poses and path (padded), the labels placed at the scale the width
/// gives, and the height that keeps the aspect equal.
fn layout(scene: &Scene, style: &StripStyle) -> Result<Layout> {
    let all = || pose_points(scene).chain(scene.path.iter());
    let (Some((xa, xb)), Some((_, za))) = (span(all(), |p| p[0]), span(all(), |p| p[1])) else {
        bail!("nothing to draw: the snapshots have no collision outline");
    };
    let (x0, x1) = (xa - style.pad, xb + style.pad);
    let px_per_m = style.area_width() as f64 / (x1 - x0);
    let label_font = TextStyle::from(("sans-serif", style.label_font).into_font());
    let labels = place_labels(scene, px_per_m, style, &label_font)?;
    let label_low = labels
        .iter()
        .map(|l| l.top - l.h)
        .fold(f64::INFINITY, f64::min);
    let box_top = scene
        .boxes
        .iter()
        .filter_map(|b| span(b.iter(), |p| p[1]))
        .map(|(_, hi)| hi)
        .fold(f64::NEG_INFINITY, f64::max);
    let z0 = label_low.min(-style.ground_depth) - 0.5 * style.pad;
    let z1 = za.max(box_top) + style.pad;
    let area_h = ((z1 - z0) * px_per_m).round() as u32;
    Ok(Layout {
        x: (x0, x1),
        z: (z0, z1),
        labels,
        size: (style.width, style.height(area_h)),
    })
}

/// The chart of a strip.
type Chart<'a, 'b> =
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A closed polygon: filled with `fill`, edged with `edge`.
fn polygon(chart: &mut Chart, pts: Vec<(f64, f64)>, fill: RGBColor, edge: RGBColor) -> Result<()> {
    chart.draw_series(std::iter::once(Polygon::new(pts.clone(), fill.filled())))?;
    let mut ring = pts;
    ring.push(ring[0]);
    chart.draw_series(LineSeries::new(ring, edge.stroke_width(2)))?;
    Ok(())
}

/// The ground band, the terrain boxes (clipped to the window) and the trunk's path.
fn draw_terrain(chart: &mut Chart, scene: &Scene, lay: &Layout) -> Result<()> {
    let ((x0, x1), (z0, z1)) = (lay.x, lay.z);
    if scene.ground {
        let soil = RGBColor(222, 214, 196);
        chart.draw_series(std::iter::once(Rectangle::new(
            [(x0, z0), (x1, 0.0)],
            soil.filled(),
        )))?;
        chart.draw_series(LineSeries::new(
            [(x0, 0.0), (x1, 0.0)],
            BLACK.stroke_width(2),
        ))?;
    }
    for b in &scene.boxes {
        let pts = b.iter().map(|p| (p[0].clamp(x0, x1), p[1].clamp(z0, z1)));
        polygon(chart, pts.collect(), RGBColor(190, 190, 190), BLACK)?;
    }
    if scene.path.len() > 1 {
        chart.draw_series(LineSeries::new(
            scene.path.iter().map(|p| (p[0], p[1])),
            RGBColor(150, 150, 150).stroke_width(2),
        ))?;
    }
    Ok(())
}

/// A snapshot's outlines in colour `c` (the far side paler).
fn draw_pose(chart: &mut Chart, s: &Snapshot, c: RGBColor) -> Result<()> {
    for o in &s.outlines {
        let far = o.depth > s.trunk_y + 1e-3;
        let (fill, edge) = if far {
            (pale(c, 0.7), pale(c, 0.4))
        } else {
            (pale(c, 0.35), c)
        };
        polygon(
            chart,
            o.points.iter().map(|p| (p[0], p[1])).collect(),
            fill,
            edge,
        )?;
    }
    Ok(())
}

/// Each snapshot's outlines (far side paler) and label, in its colour along time.
fn draw_poses(chart: &mut Chart, scene: &Scene, lay: &Layout, style: &StripStyle) -> Result<()> {
    let n = scene.snapshots.len();
    for (i, s) in scene.snapshots.iter().enumerate() {
        let c = ramp(i, n);
        draw_pose(chart, s, c)?;
        let l = &lay.labels[i];
        let line_h = l.h / s.label.len().max(1) as f64;
        for (k, line) in s.label.iter().enumerate() {
            chart.draw_series(std::iter::once(Text::new(
                line.clone(),
                (l.x, l.top - k as f64 * line_h),
                ("sans-serif", style.label_font)
                    .into_font()
                    .color(&c)
                    .pos(Pos::new(HPos::Center, VPos::Top)),
            )))?;
        }
    }
    Ok(())
}

/// Clears `root`, writes `title` over it and draws the axes of the window of `lay`.
fn chart_on<'a, 'b>(
    root: &'a DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>,
    title: &str,
    lay: &Layout,
    style: &StripStyle,
) -> Result<Chart<'a, 'b>> {
    root.fill(&WHITE)?;
    root.draw(&Text::new(
        title.to_string(),
        ((style.width / 2) as i32, style.margin as i32),
        ("sans-serif", style.title_font)
            .into_font()
            .into_text_style(root)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    let mut chart = ChartBuilder::on(root)
        .margin(style.margin)
        .margin_top(style.margin + style.title_area)
        .x_label_area_size(style.x_label_area)
        .y_label_area_size(style.y_label_area)
        .build_cartesian_2d(lay.x.0..lay.x.1, lay.z.0..lay.z.1)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("z (m)")
        .axis_desc_style(("sans-serif", style.axis_font))
        .label_style(("sans-serif", style.axis_font))
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(225, 225, 225))
        .draw()?;
    Ok(chart)
}

/// What was drawn on `chart` at the window of `lay`.
fn info(chart: &Chart, lay: &Layout) -> StripInfo {
    let (pw, ph) = chart.plotting_area().dim_in_pixel();
    StripInfo {
        size: lay.size,
        px_per_m_x: pw as f64 / (lay.x.1 - lay.x.0),
        px_per_m_z: ph as f64 / (lay.z.1 - lay.z.0),
    }
}

/// Draws `scene` into the PNG file `path`; the image is `style.width` px wide and as high as
/// the scene needs at equal aspect.
pub fn draw_strip(path: &Path, scene: &Scene, style: &StripStyle) -> Result<StripInfo> {
    style.validate()?;
    register_font();
    let lay = layout(scene, style)?;
    let root = BitMapBackend::new(path, lay.size).into_drawing_area();
    let draw = || -> Result<StripInfo> {
        let mut chart = chart_on(&root, &scene.title, &lay, style)?;
        draw_terrain(&mut chart, scene, &lay)?;
        draw_poses(&mut chart, scene, &lay, style)?;
        let drawn = info(&chart, &lay);
        root.present()?;
        Ok(drawn)
    };
    draw().with_context(|| format!("cannot write the strip {}", path.display()))
}

/// Colour of the animated pose.
const ANIMATION_POSE: RGBColor = RGBColor(59, 82, 139);

/// The animation's world window: every pose and the path, padded, the ground below, at the
/// width's scale (equal aspect); no labels under the poses.
fn animation_layout(scene: &Scene, style: &StripStyle) -> Result<Layout> {
    let all = || pose_points(scene).chain(scene.path.iter());
    let (Some((xa, xb)), Some((_, za))) = (span(all(), |p| p[0]), span(all(), |p| p[1])) else {
        bail!("nothing to draw: the frames have no collision outline");
    };
    let (x0, x1) = (xa - style.pad, xb + style.pad);
    let px_per_m = style.area_width() as f64 / (x1 - x0);
    let box_top = scene
        .boxes
        .iter()
        .filter_map(|b| span(b.iter(), |p| p[1]))
        .map(|(_, hi)| hi)
        .fold(f64::NEG_INFINITY, f64::max);
    let (z0, z1) = (-style.ground_depth, za.max(box_top) + style.pad);
    let area_h = ((z1 - z0) * px_per_m).round() as u32;
    Ok(Layout {
        x: (x0, x1),
        z: (z0, z1),
        labels: Vec::new(),
        size: (style.width, style.height(area_h)),
    })
}

/// Draws `scene` as an animated GIF into `path`: one frame per snapshot, `delay_ms` apart,
/// each the terrain, the whole path and that one pose, its label after the title; the
/// window holds every pose.
pub fn draw_animation(
    path: &Path,
    scene: &Scene,
    style: &StripStyle,
    delay_ms: u32,
) -> Result<StripInfo> {
    style.validate()?;
    register_font();
    let lay = animation_layout(scene, style)?;
    let (w, h) = lay.size;
    let draw = || -> Result<StripInfo> {
        let mut frames = Vec::with_capacity(scene.snapshots.len());
        let mut drawn = None;
        for s in &scene.snapshots {
            let mut buf = vec![0u8; 3 * w as usize * h as usize];
            {
                let root = BitMapBackend::with_buffer(&mut buf, lay.size).into_drawing_area();
                let title = format!("{}  {}", scene.title, s.label.join(" "));
                let mut chart = chart_on(&root, &title, &lay, style)?;
                draw_terrain(&mut chart, scene, &lay)?;
                draw_pose(&mut chart, s, ANIMATION_POSE)?;
                drawn = Some(info(&chart, &lay));
                root.present()?;
            }
            frames.push(buf);
        }
        write_gif(path, lay.size, &frames, delay_ms)?;
        drawn.ok_or_else(|| anyhow!("nothing to draw: no frames"))
    };
    draw().with_context(|| format!("cannot write the animation {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, z: f64, h: f64) -> Outline {
        Outline {
            points: vec![
                [x - h, z - h],
                [x + h, z - h],
                [x + h, z + h],
                [x - h, z + h],
            ],
            depth: 0.0,
            body: 0,
        }
    }

    #[test]
    fn strip_has_equal_aspect_and_the_requested_width() {
        let dir = std::env::temp_dir().join(format!("lunar-strip-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let snap = |x: f64, z: f64| Snapshot {
            outlines: vec![square(x, z, 0.1)],
            trunk_y: 0.0,
            label: vec!["0.00 s".into()],
        };
        let scene = Scene {
            title: "test".into(),
            snapshots: vec![snap(0.1, 0.1), snap(0.15, 0.1), snap(3.0, 2.0)],
            ground: true,
            boxes: vec![vec![[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]]],
            path: vec![[0.1, 0.1], [3.0, 2.0]],
        };
        let style = StripStyle::default();
        let info = draw_strip(&dir.join("s.png"), &scene, &style).unwrap();
        assert_eq!(info.size.0, style.width);
        let rel = (info.px_per_m_x - info.px_per_m_z).abs() / info.px_per_m_x;
        assert!(
            rel < 0.01,
            "x {} px/m, z {} px/m",
            info.px_per_m_x,
            info.px_per_m_z
        );
        // the close poses' labels overlap neither each other nor the other pose
        let font = TextStyle::from(("sans-serif", style.label_font).into_font());
        let placed = place_labels(&scene, info.px_per_m_x, &style, &font).unwrap();
        assert!(!placed[0].overlaps(&placed[1]));
        let pose0 = bounds(&scene.snapshots[0]).unwrap();
        assert!(
            !pose0.overlaps(&placed[1]),
            "{:?} over pose 0 {pose0:?}",
            placed[1]
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn empty_scene_is_an_error() {
        let scene = Scene {
            title: String::new(),
            snapshots: vec![],
            ground: true,
            boxes: vec![],
            path: vec![],
        };
        let e = draw_strip(
            Path::new("/nonexistent/x.png"),
            &scene,
            &StripStyle::default(),
        );
        assert!(e.unwrap_err().to_string().contains("nothing to draw"));
    }
}

//! `<visual>` geometry, read from the URDF text itself (quick-xml): urdf-rs never sees
//! `<visual>` (the loader strips it, urdfdom drops a malformed one), so this is its own pass.
//!
//! What each `<visual>` becomes, checked like the collision geometry:
//! - a non-finite (or absurd, beyond [`MAX_MAGNITUDE`](crate::MAX_MAGNITUDE)) `<origin>`, size, radius, length or
//!   mesh scale is an error naming the link;
//! - a size, radius or length ≤ 0 (laikago's zero-radius toe spheres) is a
//!   [`ModelWarning::Visual`] and the visual is left out;
//! - a malformed visual urdfdom drops (a number that does not parse, a mesh scale that is not
//!   three numbers, no geometry) is a [`ModelWarning::Visual`] and is left out;
//! - a mesh becomes the convex hull of its file's vertices ([`Shape::ConvexHull`]); a file
//!   that is missing or unreadable keeps a [`Shape::Mesh`] (nothing to draw) with a
//!   [`ModelWarning::Visual`].
//!
//! Materials and colours are not read.

use nalgebra::Vector3;
use quick_xml::events::{BytesStart, Event};

use crate::error::{ModelError, ModelWarning};
use crate::mesh::{self, MeshPaths};
use crate::model::{Placement, Shape};
use crate::urdf::check_finite;

/// One `<visual>` of a link.
#[derive(Clone, Debug, PartialEq)]
pub struct Visual {
    /// The URDF link declaring it (find its body and `body_from_frame` in `Model::frames`).
    pub link: String,
    /// The geometry, in the visual's own frame (the `Shape` conventions: cylinders along z,
    /// boxes by half extents).
    pub shape: Shape<f64>,
    /// `link_from_shape` placement (its `<origin>`).
    pub link_from_shape: Placement<f64>,
}

/// What was read of one `<visual>` element before it closed.
#[derive(Default)]
struct Pending {
    /// `<origin>` attributes `xyz`, `rpy` (text).
    xyz: Option<String>,
    rpy: Option<String>,
    /// The geometry element's tag and its attributes (name, text).
    geometry: Option<(String, Vec<(String, String)>)>,
    /// Whether the element is inside `<geometry>`.
    in_geometry: bool,
}

/// The attributes of `e` as (name, unescaped value); an attribute that does not decode is
/// left out (the value then reads as missing).
fn attributes(e: &BytesStart) -> Vec<(String, String)> {
    e.attributes()
        .filter_map(|a| a.ok())
        .filter_map(|a| {
            let key = String::from_utf8_lossy(a.key.local_name().as_ref()).into_owned();
            a.unescape_value().ok().map(|v| (key, v.into_owned()))
        })
        .collect()
}

/// `text` as exactly `n` numbers, or why not (a malformed visual).
fn numbers(text: &str, n: usize, what: &str) -> Result<Vec<f64>, String> {
    let v: Result<Vec<f64>, _> = text.split_whitespace().map(str::parse::<f64>).collect();
    match v {
        Ok(v) if v.len() == n => Ok(v),
        _ => Err(format!("{what} `{text}` is not {n} number(s)")),
    }
}

/// Every `<visual>` of every robot-level link of `xml`, checked (see the module doc); warnings
/// are appended to `warnings`. A document that does not tokenize gives no visuals (urdf-rs
/// then reports the error).
pub fn parse_visuals(
    xml: &str,
    paths: &MeshPaths,
    warnings: &mut Vec<ModelWarning>,
) -> Result<Vec<Visual>, ModelError> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    let mut depth = 0usize; // element depth: <robot> is 1
    let mut link = String::new();
    let mut pending: Option<Pending> = None;
    loop {
        let Ok(event) = reader.read_event() else {
            return Ok(Vec::new());
        };
        let (e, empty) = match &event {
            Event::Eof => break,
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                if depth == 3
                    && let Some(p) = pending.take()
                {
                    finish(&link, p, paths, warnings, &mut out)?;
                }
                if depth == 4
                    && let Some(p) = &mut pending
                {
                    p.in_geometry = false;
                }
                depth = depth.saturating_sub(1);
                continue;
            }
            _ => continue,
        };
        let d = depth + 1;
        if !empty {
            depth = d;
        }
        let tag = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        match (d, tag.as_str(), &mut pending) {
            (2, "link", _) => {
                link = attributes(e)
                    .into_iter()
                    .find(|(k, _)| k == "name")
                    .map(|(_, v)| v)
                    .unwrap_or_default();
            }
            (3, "visual", _) if empty => {
                warnings.push(ModelWarning::Visual {
                    link: link.clone(),
                    reason: "an empty <visual/> (no geometry) left out".into(),
                });
            }
            (3, "visual", _) => pending = Some(Pending::default()),
            (4, "origin", Some(p)) => {
                for (k, v) in attributes(e) {
                    match k.as_str() {
                        "xyz" => p.xyz = Some(v),
                        "rpy" => p.rpy = Some(v),
                        _ => {}
                    }
                }
            }
            (4, "geometry", Some(p)) => p.in_geometry = !empty,
            (5, _, Some(p)) if p.in_geometry && p.geometry.is_none() => {
                p.geometry = Some((tag, attributes(e)));
            }
            _ => {}
        }
    }
    Ok(out)
}

/// Checks one closed `<visual>` and appends it to `out` (or a warning when it is left out).
fn finish(
    link: &str,
    p: Pending,
    paths: &MeshPaths,
    warnings: &mut Vec<ModelWarning>,
    out: &mut Vec<Visual>,
) -> Result<(), ModelError> {
    let element = || format!("link `{link}` <visual>");
    let left_out = |reason: String| ModelWarning::Visual {
        link: link.to_string(),
        reason,
    };
    let triple = |text: &Option<String>, what: &str| match text {
        None => Ok(vec![0.0; 3]),
        Some(t) => numbers(t, 3, what),
    };
    let (xyz, rpy) = match (triple(&p.xyz, "origin xyz"), triple(&p.rpy, "origin rpy")) {
        (Ok(x), Ok(r)) => (x, r),
        (Err(reason), _) | (_, Err(reason)) => {
            warnings.push(left_out(format!("{reason}: left out")));
            return Ok(());
        }
    };
    check_finite(&xyz, element, "origin xyz")?;
    check_finite(&rpy, element, "origin rpy")?;
    let Some((tag, attrs)) = p.geometry else {
        warnings.push(left_out("no geometry: left out".into()));
        return Ok(());
    };
    let shape = match shape(link, &tag, &attrs, paths) {
        Ok(Ok(shape)) => shape,
        Ok(Err(reason)) => {
            warnings.push(left_out(reason));
            return Ok(());
        }
        Err(e) => return Err(e),
    };
    if let Shape::Mesh { path, .. } = &shape {
        warnings.push(left_out(format!(
            "mesh `{path}` not found or unreadable: nothing to draw"
        )));
    }
    out.push(Visual {
        link: link.to_string(),
        shape,
        link_from_shape: Placement::from_xyz_rpy(
            &Vector3::new(xyz[0], xyz[1], xyz[2]),
            &Vector3::new(rpy[0], rpy[1], rpy[2]),
        ),
    });
    Ok(())
}

/// The geometry element `tag` with `attrs`: `Ok(Ok(shape))`, `Ok(Err(why it is left out))`
/// (malformed or degenerate: a warning), or `Err` for a non-finite or absurd number.
fn shape(
    link: &str,
    tag: &str,
    attrs: &[(String, String)],
    paths: &MeshPaths,
) -> Result<Result<Shape<f64>, String>, ModelError> {
    let get = |name: &str| {
        attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    };
    let element = || format!("link `{link}` <visual> <{tag}>");
    // the named attributes as numbers: `Ok(Err)` when malformed, `Err` when non-finite
    let read = |names: &[(&str, usize)]| -> Result<Result<Vec<f64>, String>, ModelError> {
        let mut v = Vec::new();
        for &(name, n) in names {
            let Some(text) = get(name) else {
                return Ok(Err(format!("<{tag}> has no `{name}`: left out")));
            };
            match numbers(text, n, &format!("<{tag} {name}>")) {
                Ok(x) => v.extend(x),
                Err(reason) => return Ok(Err(format!("{reason}: left out"))),
            }
        }
        check_finite(&v, element, "size")?;
        if let Some(x) = v.iter().find(|&&x| x <= 0.0) {
            return Ok(Err(format!(
                "<{tag}> has a size {x} (not > 0): left out, nothing to draw"
            )));
        }
        Ok(Ok(v))
    };
    Ok(match tag {
        "box" => read(&[("size", 3)])?.map(|s| Shape::Cuboid {
            half_extents: Vector3::new(s[0], s[1], s[2]) * 0.5,
        }),
        "sphere" => read(&[("radius", 1)])?.map(|s| Shape::Sphere { radius: s[0] }),
        "cylinder" => read(&[("radius", 1), ("length", 1)])?.map(|s| Shape::Cylinder {
            radius: s[0],
            length: s[1],
        }),
        "capsule" => read(&[("radius", 1), ("length", 1)])?.map(|s| Shape::Capsule {
            radius: s[0],
            length: s[1],
        }),
        "mesh" => mesh_shape(get("filename"), get("scale"), element, paths)?,
        other => Err(format!("unknown geometry <{other}>: left out")),
    })
}

/// A visual `<mesh>`: its file's convex hull, or an unloaded [`Shape::Mesh`].
fn mesh_shape(
    filename: Option<&str>,
    scale: Option<&str>,
    element: impl Fn() -> String,
    paths: &MeshPaths,
) -> Result<Result<Shape<f64>, String>, ModelError> {
    let Some(filename) = filename else {
        return Ok(Err("<mesh> has no `filename`: left out".into()));
    };
    let scale = match scale.map(|s| numbers(s, 3, "<mesh scale>")) {
        None => vec![1.0; 3],
        Some(Ok(s)) => s,
        Some(Err(reason)) => return Ok(Err(format!("{reason}: left out"))),
    };
    check_finite(&scale, &element, "mesh scale")?;
    let scale = Vector3::new(scale[0], scale[1], scale[2]);
    let (path, found) = mesh::resolve(filename, paths);
    let path = path.to_string_lossy().into_owned();
    Ok(Ok(if found {
        match mesh::convex_hull(std::path::Path::new(&path), &scale) {
            Ok(points) => Shape::ConvexHull { path, points },
            Err(_) => Shape::Mesh { path, scale },
        }
    } else {
        Shape::Mesh { path, scale }
    }))
}

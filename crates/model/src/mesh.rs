//! Collision meshes: resolving a URDF `<mesh filename>` to a file, reading STL (`stl_io`) or
//! OBJ (`tobj`) vertices, and their convex hull (parry3d-f64), so that robots whose collision
//! geometry is only meshes can touch the ground.
//!
//! Paths: relative to the URDF's directory; `file://` absolute; `package://rest` against the
//! user-given package root (`root/rest`, or `root/rest-without-its-first-component` when the
//! root is the package directory itself).

use std::path::{Path, PathBuf};

use nalgebra::Vector3;

use crate::urdf::MAX_MAGNITUDE;

/// Where mesh files are looked up.
#[derive(Clone, Copy, Debug, Default)]
pub struct MeshPaths<'a> {
    /// The URDF's directory (relative paths), if the document came from a file.
    pub dir: Option<&'a Path>,
    /// The root `package://` URIs resolve against (`None`: they stay unresolved).
    pub package_root: Option<&'a Path>,
}

/// The file a mesh URI names: `(path, found)`; `path` is the first candidate when none exists
/// (or the URI itself when it cannot be resolved at all).
pub fn resolve(filename: &str, paths: &MeshPaths) -> (PathBuf, bool) {
    let candidates: Vec<PathBuf> = if let Some(rest) = filename.strip_prefix("file://") {
        vec![PathBuf::from(rest)]
    } else if let Some(rest) = filename.strip_prefix("package://") {
        match paths.package_root {
            Some(root) => {
                let mut c = vec![root.join(rest)];
                if let Some((_, inner)) = rest.split_once('/') {
                    c.push(root.join(inner));
                }
                c
            }
            None => vec![],
        }
    } else if filename.contains("://") {
        vec![]
    } else {
        let p = Path::new(filename);
        match paths.dir {
            Some(d) if p.is_relative() => vec![d.join(p)],
            _ => vec![p.to_path_buf()],
        }
    };
    match candidates.iter().find(|p| p.is_file()) {
        Some(p) => (p.clone(), true),
        None => (
            candidates
                .into_iter()
                .next()
                .unwrap_or_else(|| PathBuf::from(filename)),
            false,
        ),
    }
}

/// The vertices of an STL or OBJ file (by extension, case-insensitive).
fn read_vertices(path: &Path) -> Result<Vec<[f64; 3]>, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ext.as_str() {
        "stl" => {
            let mut f = std::fs::File::open(path).map_err(|e| e.to_string())?;
            let mesh = stl_io::read_stl(&mut f).map_err(|e| format!("STL: {e}"))?;
            Ok(mesh
                .vertices
                .iter()
                .map(|v| [v[0] as f64, v[1] as f64, v[2] as f64])
                .collect())
        }
        "obj" => {
            let (models, _materials) = tobj::load_obj(path, &tobj::LoadOptions::default())
                .map_err(|e| format!("OBJ: {e}"))?;
            Ok(models
                .iter()
                .flat_map(|m| m.mesh.positions.chunks_exact(3))
                .map(|p| [p[0] as f64, p[1] as f64, p[2] as f64])
                .collect())
        }
        other => Err(format!(
            "unsupported mesh format `.{other}` (STL and OBJ are read)"
        )),
    }
}

/// The convex hull's vertices of the mesh file at `path`, scaled per axis by `scale`, in the
/// mesh frame. Errors (unreadable file, non-finite or absurd coordinates, a flat or empty
/// mesh) are messages for a warning.
pub fn convex_hull(path: &Path, scale: &Vector3<f64>) -> Result<Vec<Vector3<f64>>, String> {
    let raw = read_vertices(path)?;
    let mut points = Vec::with_capacity(raw.len());
    for v in &raw {
        let p = parry3d_f64::math::Vector3::new(v[0] * scale.x, v[1] * scale.y, v[2] * scale.z);
        let sane = |x: f64| x.is_finite() && x.abs() <= MAX_MAGNITUDE;
        if !(sane(p.x) && sane(p.y) && sane(p.z)) {
            return Err(format!(
                "vertex {v:?} is not finite or beyond {MAX_MAGNITUDE:e} m"
            ));
        }
        points.push(p);
    }
    if points.len() < 4 {
        return Err(format!("{} vertices, a hull needs 4", points.len()));
    }
    // parry documents `try_convex_hull` as the non-panicking entry point; contain it anyway.
    let hull = std::panic::catch_unwind(|| parry3d_f64::transformation::try_convex_hull(&points))
        .map_err(|_| "the convex hull computation panicked".to_string())?
        .map_err(|e| format!("no convex hull: {e:?}"))?;
    Ok(hull.0.iter().map(|p| Vector3::new(p.x, p.y, p.z)).collect())
}

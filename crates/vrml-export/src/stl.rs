//! Binary STL: world-space triangles, for 3D printing.
//!
//! The layout: an 80-byte header (which must not begin with `solid`, or readers take the file
//! for ASCII STL), the triangle count as a little-endian `u32`, then 50 bytes per triangle:
//! the facet normal, the three corners (each three little-endian `f32`) and a `u16` attribute
//! count of 0. Corners are counterclockwise seen from the front, and the facet normal points
//! to the front, as the format requires; a mirroring transform (a negative scale, which files in
//! the wild use) has its triangles wound back.

use crate::place::Places;
use crate::{Error, Report};
use glam::Vec3;
use std::io::Write;
use vrml_geometry::Tessellation;
use vrml_parser::Code;
use vrml_runtime::Scene;

/// The 80-byte header.
const HEADER: &[u8] = b"binary STL from VRML97, written by wrl (world space, counterclockwise)";

/// Write every triangle of every Shape place, in world space, as binary STL. Lines and points
/// have no place in STL and are left out, with a warning; so are triangles with a corner that
/// is not finite. A triangle of zero area is written with a zero normal (and a warning), as
/// readers expect.
pub fn write_stl(
    scene: &Scene,
    tessellation: &Tessellation,
    out: &mut dyn Write,
) -> Result<Report, Error> {
    let mut report = Report::default();
    // The count comes first: one pass to count what will be written.
    let mut count = 0u64;
    let mut places = Places::new(tessellation, false);
    while let Some(place) = places.next() {
        count += if place.bad.is_empty() {
            place.mesh.triangles().len() as u64
        } else {
            let t = place.mesh.triangles().iter();
            t.filter(|&&t| place.triangle(t).is_some()).count() as u64
        };
    }
    let count = u32::try_from(count).map_err(|_| {
        Error::TooBig(format!(
            "{count} triangles: binary STL holds at most {} (its count is a u32)",
            u32::MAX
        ))
    })?;

    let mut header = [b' '; 80];
    header[..HEADER.len()].copy_from_slice(HEADER);
    out.write_all(&header)?;
    out.write_all(&count.to_le_bytes())?;
    let mut places = Places::new(tessellation, false);
    // Facets go out in chunks: a few hundred small writes per call rather than one per facet.
    let mut chunk: Vec<u8> = Vec::with_capacity(CHUNK + 50);
    while let Some(place) = places.next() {
        let (instance, mesh) = (place.instance, place.mesh);
        let lost = mesh.segments().len() + mesh.point_count();
        if lost > 0 {
            let what = if mesh.segments().is_empty() {
                "points"
            } else {
                "line segments"
            };
            report.warn(
                scene,
                mesh.node,
                &instance.path,
                Code::Geometry,
                format!("{lost} {what}: STL holds only triangles, they are left out"),
            );
        }
        report.non_finite(scene, &place, "the triangles touching them are");
        let mut degenerate = 0usize;
        for &t in mesh.triangles() {
            let Some(corners) = place.triangle(t) else {
                continue;
            };
            let [a, b, c] = corners.map(|v| Vec3::from(place.positions[v as usize]));
            let normal = (b - a).cross(c - a);
            let normal = if normal.length_squared() > 0.0 && normal.is_finite() {
                normal.normalize()
            } else {
                degenerate += 1;
                Vec3::ZERO
            };
            for v in [normal, a, b, c] {
                for x in v.to_array() {
                    chunk.extend_from_slice(&x.to_le_bytes());
                }
            }
            chunk.extend_from_slice(&0u16.to_le_bytes());
            if chunk.len() >= CHUNK {
                out.write_all(&chunk)?;
                chunk.clear();
            }
        }
        if degenerate > 0 {
            report.warn(
                scene,
                mesh.node,
                &instance.path,
                Code::Geometry,
                format!(
                    "{degenerate} triangle(s) of zero area in world space: written with a zero normal"
                ),
            );
        }
    }
    out.write_all(&chunk)?;
    Ok(report)
}

/// Bytes gathered before each write.
const CHUNK: usize = 64 << 10;

//! IndexedLineSet (6.24) and PointSet (6.36): unlit, untextured lines and points.

use crate::faces::{Binding, Count, IndexProblems, for_each_face, lookup, weld::Weld};
use crate::fields;
use crate::geometry::{Built, Job};
use crate::mesh::{Primitives, Vertices};

/// IndexedLineSet: polylines separated by -1, each joining consecutive vertices; colours per
/// polyline or per vertex as in IndexedFaceSet's table (polylines in place of faces).
pub(crate) fn indexed_line_set(job: &mut Job) -> Result<Built, crate::Error> {
    let (scene, id) = (job.scene, job.id);
    let node = scene.node(id);
    let points = fields::coord(scene, id, "coord", job.report).unwrap_or(&[]);
    let index = fields::indices(node, "coordIndex");
    let color = fields::colors(scene, id, job.report).map(|values| Binding {
        values,
        index: fields::indices(node, "colorIndex"),
        per_vertex: fields::bool(node, "colorPerVertex", true),
    });
    if points.is_empty() {
        if !index.is_empty() {
            job.report.warn(
                scene,
                id,
                "coord",
                "no points; the polylines of coordIndex are not drawn",
            );
        }
        return Ok(Built::Mesh(Vertices::default().into_mesh(
            id,
            Primitives::Lines(Vec::new()),
            true,
        )));
    }
    // Segments are at most the indices: checked before anything is built.
    job.fits(index.len().saturating_sub(1))?;
    // A vertex per index at most.
    let mut weld = Weld::new(points.len(), index.len(), color.is_some(), false);
    let mut segments: Vec<[u32; 2]> = Vec::new();
    let (mut separators, mut out_of_range, mut single) =
        (Count::default(), Count::default(), Count::default());
    let mut bad = IndexProblems::default();
    let mut line: Vec<u32> = Vec::new();
    for_each_face(index, &mut separators, |f, start, end| {
        if let Some(k) = (start..end).find(|&k| index[k] as u32 as usize >= points.len()) {
            out_of_range.add(f, i64::from(index[k]));
            return;
        }
        if end - start < 2 {
            if end > start {
                single.add(f, 0);
            }
            return;
        }
        line.clear();
        for k in start..end {
            let v = index[k] as usize;
            let c = color
                .as_ref()
                .map(|b| lookup(b, f, k, index, &mut bad).unwrap_or([1.0; 3]));
            line.push(weld.vertex(v, points[v], [0.0; 3], c, None));
        }
        // A repeated vertex makes a segment of no length: not drawn.
        segments.extend(
            line.windows(2)
                .filter(|w| w[0] != w[1])
                .map(|w| [w[0], w[1]]),
        );
    });
    let report = &mut *job.report;
    if separators.n > 0 {
        report.warn(scene, id, "coordIndex", format!(
            "{} value(s) below -1 read as the end of a polyline (the first, {}, at position {})",
            separators.n, separators.value, separators.first));
    }
    if out_of_range.n > 0 {
        report.warn(scene, id, "coordIndex", format!(
            "{} polyline(s) skipped: they refer to points past the {} of coord (the first is polyline {}, index {})",
            out_of_range.n, points.len(), out_of_range.first, out_of_range.value));
    }
    if single.n > 0 {
        report.warn(
            scene,
            id,
            "coordIndex",
            format!(
                "{} polyline(s) of a single vertex draw nothing (the first is polyline {})",
                single.n, single.first
            ),
        );
    }
    if let Some(b) = &color {
        let unit = if b.per_vertex {
            "coordIndex position"
        } else {
            "polyline"
        };
        if bad.short.n > 0 {
            report.warn(
                scene,
                id,
                "colorIndex",
                format!(
                    "only {} entries: {} {unit}(s) fall back to {} (the first at {unit} {})",
                    bad.short.value,
                    bad.short.n,
                    if b.per_vertex {
                        "coordIndex"
                    } else {
                        "the polyline number"
                    },
                    bad.short.first
                ),
            );
        }
        if bad.out_of_range.n > 0 {
            let field = if b.index.is_empty() {
                "color"
            } else {
                "colorIndex"
            };
            report.warn(scene, id, field, format!(
                "{} reference(s) past the {} colours are white (the first, index {}, at {unit} {})",
                bad.out_of_range.n, b.values.len(), bad.out_of_range.value, bad.out_of_range.first));
        }
    }
    let mut vertices = weld.finish();
    vertices.normals.clear();
    Ok(Built::Mesh(vertices.into_mesh(
        id,
        Primitives::Lines(segments),
        true,
    )))
}

/// PointSet: every point of `coord`, coloured `color[i]` when there is a Color.
pub(crate) fn point_set(job: &mut Job) -> Result<Built, crate::Error> {
    let (scene, id) = (job.scene, job.id);
    let points = fields::coord(scene, id, "coord", job.report).unwrap_or(&[]);
    job.fits(points.len())?;
    let mut vertices = Vertices {
        positions: points.to_vec(),
        ..Vertices::default()
    };
    if let Some(colors) = fields::colors(scene, id, job.report) {
        if colors.len() < points.len() {
            job.report.warn(
                scene,
                id,
                "color",
                format!(
                    "{} colour(s) for {} points; the rest are white",
                    colors.len(),
                    points.len()
                ),
            );
        }
        vertices.colors = (0..points.len())
            .map(|i| colors.get(i).copied().unwrap_or([1.0; 3]))
            .collect();
    }
    Ok(Built::Mesh(vertices.into_mesh(
        id,
        Primitives::Points,
        true,
    )))
}

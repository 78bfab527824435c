//! Where the viewer stands at load time, for choosing LOD levels by distance (6.26).

use glam::Vec3;
use std::collections::HashSet;
use vrml_runtime::{Edge, NodeKind, Scene};

/// The world position of the Viewpoint bound at load time: the first one in file order (4.6.10),
/// met in the depth-first pre-order of the transformation hierarchy with every Switch choice and
/// LOD level included. Viewpoints of inlined files are never bound (6.25), so the walk does not
/// enter the Groups that stand for Inline nodes. `None` when the scene has no Viewpoint (the
/// spec's default viewer then stands at `0 0 10`), or none within the first `max_places`
/// places.
///
/// For [`Options::viewer`](crate::Options::viewer):
///
/// ```
/// let text = "#VRML V2.0 utf8
/// Transform { translation 0 0 -5 children Viewpoint { position 1 2 3 } }";
/// let document = vrml_parser::parse(text).unwrap();
/// let scene = vrml_runtime::resolve(&document, &Default::default()).unwrap().scene;
/// assert_eq!(vrml_geometry::bound_viewpoint(&scene, 1000), Some([1.0, 2.0, -2.0]));
/// ```
pub fn bound_viewpoint(scene: &Scene, max_places: usize) -> Option<[f32; 3]> {
    let inlined: HashSet<_> = scene.inlined().iter().copied().collect();
    scene
        .walk_with(|_: &Scene, edge: &Edge<'_>| !inlined.contains(&edge.parent))
        .take(max_places)
        .find_map(|visit| {
            let node = scene.node(visit.node);
            if !matches!(node.kind(), NodeKind::Builtin(_)) || node.type_name() != "Viewpoint" {
                return None;
            }
            let position = node.field("position").and_then(|v| v.as_vec3f())?;
            Some(
                visit
                    .world
                    .transform_point3(Vec3::from(position))
                    .to_array(),
            )
        })
}

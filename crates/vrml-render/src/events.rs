//! The world's first moment (4.10, 6.38): a picture shows the scene as it is loaded, where the
//! events that ProximitySensors send as the world starts have arrived: a sensor whose box
//! holds the viewer sends `position_changed` and `orientation_changed`, the viewer in its
//! coordinates. A sensor as large as the world, routed to a Transform, is how heads-up
//! displays follow the viewer (6.38.2: such a sensor's enterTime is the load time).
//!
//! Events follow ROUTEs (4.10.2) into exposed fields, which take the value and pass it on
//! through their own `_changed` event. Each field is set once (4.10.3: a loop of routes ends
//! where it meets an event already sent at this time); events into Scripts go nowhere (no
//! Script is run), and an event into a field of another type changes nothing.
//!
//! TimeSensors are left alone: the spec's clock is absolute (seconds since 1970), so what a
//! running sensor sends at load time depends on the hour, and view3dscene's screenshots do not
//! show a first frame either; the picture keeps the fields as the file gives them.

use crate::camera::Camera;
use crate::traverse::drawn;
use glam::{Quat, Vec3};
use std::collections::HashSet;
use vrml_runtime::{FieldValue, NodeId, NodeKind, Scene};

/// Most events followed (the cascade of a real scene is a few hundred at most).
const MAX_EVENTS: usize = 100_000;

/// The fields that the world's first events set, seen from `camera` (at most `max_places`
/// places of `scene` walked): `(node, field, value)` in the order the events arrive. Setting
/// them with [`Scene::set_field`] gives the scene [`render`](crate::render) draws.
///
/// ```
/// let text = "#VRML V2.0 utf8
/// DEF S ProximitySensor { size 100 100 100 }
/// DEF HUD Transform { }
/// ROUTE S.position_changed TO HUD.set_translation";
/// let scene = vrml_runtime::resolve(&vrml_parser::parse(text).unwrap(), &Default::default())
///     .unwrap()
///     .scene;
/// let camera = vrml_render::Camera::default(); // at (0, 0, 10)
/// let set = vrml_render::first_events(&scene, &camera, 1000);
/// let hud = scene.find_def("HUD").unwrap();
/// assert_eq!(set, [(hud, "translation".to_string(), vrml_runtime::FieldValue::SFVec3f([0.0, 0.0, 10.0]))]);
/// ```
pub fn first_events(
    scene: &Scene,
    camera: &Camera,
    max_places: usize,
) -> Vec<(NodeId, String, FieldValue)> {
    let mut seen = HashSet::new();
    // Events sent and not yet followed: (node, event name without `_changed`, value).
    let mut queue: Vec<(NodeId, String, FieldValue)> = Vec::new();
    for visit in scene.walk_with(drawn).take(max_places) {
        let node = scene.node(visit.node);
        let sensor =
            matches!(node.kind(), NodeKind::Builtin(_)) && node.type_name() == "ProximitySensor";
        // A USE'd sensor senses at its first place (as bindable nodes bind, 4.6.10).
        if !sensor || !seen.insert(visit.node) {
            continue;
        }
        if node.field("enabled").and_then(FieldValue::as_bool) == Some(false) {
            continue;
        }
        let vec3 = |name: &str| node.field(name).and_then(FieldValue::as_vec3f);
        let (Some(center), Some(size)) = (vec3("center"), vec3("size")) else {
            continue;
        };
        let (center, size) = (Vec3::from(center), Vec3::from(size));
        let (scale, rotation, _) = visit.world.to_scale_rotation_translation();
        let to_local = visit.world.inverse();
        if !to_local.is_finite() || scale.min_element() <= 0.0 {
            continue;
        }
        let position = to_local.transform_point3(camera.position);
        // The box is closed; a size of 0 on an axis makes a sensor that senses nothing.
        let inside = size.min_element() > 0.0 && (position - center).abs().cmple(size / 2.0).all();
        if inside {
            let orientation = (rotation.inverse() * camera.orientation).normalize();
            queue.push((
                visit.node,
                "position".into(),
                FieldValue::SFVec3f(position.into()),
            ));
            queue.push((
                visit.node,
                "orientation".into(),
                FieldValue::SFRotation(axis_angle(orientation)),
            ));
        }
    }
    follow(scene, queue)
}

/// Follow `queue` along the routes; the fields set.
fn follow(
    scene: &Scene,
    mut queue: Vec<(NodeId, String, FieldValue)>,
) -> Vec<(NodeId, String, FieldValue)> {
    let mut set: Vec<(NodeId, String, FieldValue)> = Vec::new();
    let mut done: HashSet<(NodeId, String)> = HashSet::new();
    let mut followed = 0;
    let mut next = 0;
    while next < queue.len() && followed < MAX_EVENTS {
        let (from, event, value) = queue[next].clone();
        next += 1;
        for route in scene.routes().iter().filter(|r| r.from == from) {
            if base(&route.from_field) != event {
                continue;
            }
            followed += 1;
            let target = scene.node(route.to);
            let field = base(&route.to_field).to_string();
            if !done.insert((route.to, field.clone())) {
                continue;
            }
            if !matches!(target.kind(), NodeKind::Builtin(_)) {
                continue;
            }
            // Only fields hold values (an eventIn of a Script or a sensor does not).
            if target.field(&field).is_none() || target.type_name() == "Script" {
                continue;
            }
            set.push((route.to, field.clone(), value.clone()));
            queue.push((route.to, field, value.clone()));
        }
    }
    set
}

/// An event's name without the `set_` or `_changed` of an exposed field (4.7).
fn base(name: &str) -> &str {
    let name = name.strip_prefix("set_").unwrap_or(name);
    name.strip_suffix("_changed").unwrap_or(name)
}

/// An SFRotation (axis, angle) of `q`; the identity as a turn of 0 about +Z.
fn axis_angle(q: Quat) -> [f32; 4] {
    let (axis, angle) = q.to_axis_angle();
    if !axis.is_finite() || axis.length_squared() < 0.5 || angle.abs() < 1e-7 {
        [0.0, 0.0, 1.0, 0.0]
    } else {
        [axis.x, axis.y, axis.z, angle]
    }
}

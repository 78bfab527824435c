//! ProximitySensors at load time (6.38): a sensor whose box holds the viewer when the world is
//! entered sends `position_changed` and `orientation_changed` (the viewer in the sensor's
//! coordinates) as the world starts, which is how heads-up displays are made: a Transform
//! routed from a sensor as large as the world follows the viewer, so that what it holds stays
//! in front of the eye. A static picture is the world at that first moment, so those events
//! are applied to the fields they are routed to straight from the sensor (a Transform's
//! `translation` and `rotation`, or any field of the same type); events that would pass
//! through Scripts or interpolators are not followed (no Script is run).

use crate::camera::Camera;
use crate::traverse::drawn;
use glam::{Quat, Vec3};
use std::collections::HashSet;
use vrml_runtime::{FieldValue, NodeId, NodeKind, Scene};

/// The field values the sensors' first events give: `(node, field, value)`, in route order.
pub(crate) fn first_events(
    scene: &Scene,
    camera: &Camera,
    max_places: usize,
) -> Vec<(NodeId, String, FieldValue)> {
    let mut seen = HashSet::new();
    let mut events = Vec::new();
    for visit in scene.walk_with(drawn).take(max_places) {
        let node = scene.node(visit.node);
        if !matches!(node.kind(), NodeKind::Builtin(_)) || node.type_name() != "ProximitySensor" {
            continue;
        }
        // A USE'd sensor at several places: its first one (as for bindable nodes, 10.1).
        if !seen.insert(visit.node) {
            continue;
        }
        if node.field("enabled").and_then(FieldValue::as_bool) == Some(false) {
            continue;
        }
        let vec3 = |name: &str| {
            node.field(name)
                .and_then(FieldValue::as_vec3f)
                .map(Vec3::from)
        };
        let (Some(center), Some(size)) = (vec3("center"), vec3("size")) else {
            continue;
        };
        let (scale, rotation, _) = visit.world.to_scale_rotation_translation();
        let to_local = visit.world.inverse();
        if !to_local.is_finite() || scale.min_element() <= 0.0 {
            continue;
        }
        let position = to_local.transform_point3(camera.position);
        // The box is closed (6.38.2: "within or on the box"); a size of 0 on an axis makes
        // an empty box, a sensor that senses nothing.
        let inside = (position - center).abs().cmple(size / 2.0).all() && size.min_element() > 0.0;
        if !inside {
            continue;
        }
        let orientation = (rotation.inverse() * camera.orientation).normalize();
        for route in scene.routes().iter().filter(|r| r.from == visit.node) {
            let value = match route.from_field.as_ref() {
                "position_changed" => FieldValue::SFVec3f(position.into()),
                "orientation_changed" => FieldValue::SFRotation(axis_angle(orientation)),
                _ => continue,
            };
            let target = route
                .to_field
                .strip_prefix("set_")
                .unwrap_or(&route.to_field);
            events.push((route.to, target.to_string(), value));
        }
    }
    events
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

//! Billboard (6.6) turned toward the camera: the tessellation treats a Billboard as a Group
//! (its rotation needs a viewer, which a converter has not), so the renderer recomputes the
//! world matrix of every Shape below one, once it knows the camera (spec/geometry.md 1.4).
//! Lights below a Billboard are not turned.

use crate::Camera;
use glam::{Mat3, Mat4, Quat, Vec3};
use vrml_runtime::{NodeId, NodeKind, Scene};

/// Whether `path` (a root down to a Shape) goes through a Billboard.
pub(crate) fn under_billboard(scene: &Scene, path: &[NodeId]) -> bool {
    path.iter().any(|&id| is_billboard(scene, id))
}

fn is_billboard(scene: &Scene, id: NodeId) -> bool {
    let node = scene.node(id);
    matches!(node.kind(), NodeKind::Builtin(_)) && node.type_name() == "Billboard"
}

/// The world matrix of the Shape at the end of `path` with every Billboard on it turned
/// toward `camera`: the Transforms' matrices (`vrml_runtime::local_matrix`) in order, each
/// Billboard's rotation computed in the frame its parents make.
pub(crate) fn world(scene: &Scene, path: &[NodeId], camera: &Camera) -> Mat4 {
    let view = (camera.orientation * Vec3::Y, camera.orientation * Vec3::Z);
    let mut world = Mat4::IDENTITY;
    for &id in path {
        let node = scene.node(id);
        if let Some(local) = vrml_runtime::local_matrix(node) {
            world *= local;
        } else if is_billboard(scene, id) {
            let axis = node
                .field("axisOfRotation")
                .and_then(|v| v.as_vec3f())
                .map_or(Vec3::Y, Vec3::from);
            world *= Mat4::from_quat(turn(world, axis, camera.position, view));
        }
    }
    world
}

/// The rotation of a Billboard whose frame is `frame`, turning about `axis` (its local
/// coordinates) toward the eye at `eye`, or aligned with the viewer when `axis` is zero:
/// `(up, back)` are the viewer's Y and Z axes (world), and the Billboard's local Y is kept
/// parallel to the viewer's Y as 6.6 says, its Z along the viewer's Z (facing the picture
/// plane, as view3dscene and OpenGL browsers do; Z toward the eye point, geometry.md 1.4's
/// recipe, cannot keep Y parallel off the centre of the picture). The identity where the spec
/// leaves the turn undefined (the eye on the axis, the axis along Z, a frame that cannot be
/// inverted).
fn turn(frame: Mat4, axis: Vec3, eye: Vec3, (up, back): (Vec3, Vec3)) -> Quat {
    let inverse = frame.inverse();
    if !inverse.is_finite() {
        return Quat::IDENTITY;
    }
    let v = inverse.transform_point3(eye);
    const TINY: f32 = 1e-6;
    if axis.length() < TINY {
        // Viewer alignment: Z' along the viewer's Z, Y' the viewer's up made orthogonal to it.
        let z = inverse.transform_vector3(back).normalize_or_zero();
        let up = inverse.transform_vector3(up);
        let y = (up - up.dot(z) * z).normalize_or_zero();
        if z == Vec3::ZERO || y == Vec3::ZERO {
            return Quat::IDENTITY;
        }
        return Quat::from_mat3(&Mat3::from_cols(y.cross(z), y, z));
    }
    let a = axis.normalize();
    let p = v - v.dot(a) * a;
    let z0 = Vec3::Z - a.z * a;
    if p.length() < TINY || z0.length() < TINY {
        return Quat::IDENTITY;
    }
    let (p, z0) = (p.normalize(), z0.normalize());
    let angle = a.dot(z0.cross(p)).atan2(z0.dot(p));
    Quat::from_axis_angle(a, angle)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRONT: (Vec3, Vec3) = (Vec3::Y, Vec3::Z);

    fn turned(frame: Mat4, axis: Vec3, eye: Vec3) -> Vec3 {
        turn(frame, axis, eye, FRONT) * Vec3::Z
    }

    #[test]
    fn turns_its_z_toward_the_eye_about_its_axis() {
        // Eye to the right (+X): about Y, local Z turns to +X.
        let z = turned(Mat4::IDENTITY, Vec3::Y, Vec3::new(10.0, 3.0, 0.0));
        assert!(z.abs_diff_eq(Vec3::X, 1e-5), "{z}");
        // Behind: half a turn.
        let z = turned(Mat4::IDENTITY, Vec3::Y, Vec3::new(0.0, 0.0, -4.0));
        assert!(z.abs_diff_eq(Vec3::NEG_Z, 1e-5), "{z}");
        // In front already: no turn.
        let q = turn(Mat4::IDENTITY, Vec3::Y, Vec3::new(0.0, 5.0, 9.0), FRONT);
        assert!(q.abs_diff_eq(Quat::IDENTITY, 1e-6), "{q}");
        // The eye seen in the billboard's own frame: a parent turned a quarter about Y.
        let frame = Mat4::from_rotation_y(std::f32::consts::FRAC_PI_2);
        let z = turned(frame, Vec3::Y, Vec3::new(0.0, 0.0, 10.0));
        assert!(z.abs_diff_eq(Vec3::NEG_X, 1e-5), "{z}");
    }

    #[test]
    fn a_billboard_already_facing_the_eye_keeps_the_tessellations_matrix() {
        // Transforms with every field, around a Billboard whose Z already points at the eye:
        // the path's product is the walk's world matrix.
        let scene = crate::tests::resolved(
            "#VRML V2.0 utf8
Transform { translation 1 2 3 rotation 0 1 0 0 scale 2 2 2 center 1 0 0
  children Billboard { children Transform { translation 0 1 0 rotation 0 0 1 0.5
    scaleOrientation 1 0 0 0.3 scale 1 3 1
    children Shape { geometry Box {} } } } }",
        );
        let tessellation =
            vrml_geometry::tessellate(&scene, &vrml_geometry::Options::default()).unwrap();
        let instance = &tessellation.instances[0];
        assert!(under_billboard(&scene, &instance.path));
        // The Billboard's origin is at T + C - S C = (0, 2, 3), unrotated: an eye along its +Z.
        let camera = Camera {
            position: Vec3::new(0.0, 2.0, 13.0),
            ..Camera::default()
        };
        let world = world(&scene, &instance.path, &camera);
        assert!(
            world.abs_diff_eq(instance.world, 1e-5),
            "{world} {}",
            instance.world
        );
    }

    #[test]
    fn undefined_turns_are_none_and_zero_axis_aligns_with_the_viewer() {
        // Eye on the axis, axis along Z: the identity.
        assert_eq!(
            turn(Mat4::IDENTITY, Vec3::Y, Vec3::new(0.0, 5.0, 0.0), FRONT),
            Quat::IDENTITY
        );
        assert_eq!(
            turn(Mat4::IDENTITY, Vec3::Z, Vec3::new(1.0, 0.0, 5.0), FRONT),
            Quat::IDENTITY
        );
        assert_eq!(turn(Mat4::ZERO, Vec3::Y, Vec3::ONE, FRONT), Quat::IDENTITY);
        // Viewer alignment, a viewer looking down (its Y is -Z, its Z is +Y): the Billboard's
        // Z along the viewer's Z, wherever the eye stands, and its Y along the viewer's Y.
        let down = (Vec3::NEG_Z, Vec3::Y);
        for eye in [Vec3::new(0.0, 8.0, 0.0), Vec3::new(5.0, 8.0, 3.0)] {
            let q = turn(Mat4::IDENTITY, Vec3::ZERO, eye, down);
            assert!((q * Vec3::Z).abs_diff_eq(Vec3::Y, 1e-5), "{eye}");
            assert!((q * Vec3::Y).abs_diff_eq(Vec3::NEG_Z, 1e-5), "{eye}");
        }
    }
}

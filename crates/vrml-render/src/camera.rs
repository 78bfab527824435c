//! The camera (6.53, 6.29, geometry.md 10.2 and 10.3): from the bound or chosen Viewpoint, or
//! the spec's default, or framing the world bounding box; and the projection onto the image.

use crate::bind::{Bound, Placed};
use crate::{RenderError, warning};
use glam::{Affine3A, Mat4, Quat, Vec3};
use vrml_parser::Code;
use vrml_runtime::{Diagnostic, FieldValue, Scene};

/// Where the picture is taken from and what it sees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye, in world coordinates.
    pub position: Vec3,
    /// Turns the default view (along -Z, +Y up) into the camera's.
    pub orientation: Quat,
    /// The viewing angle of the smaller image dimension, in radians (6.53), in (0, π).
    pub field_of_view: f32,
    /// Distance of the near clipping plane (NavigationInfo `avatarSize[0] / 2`, or
    /// `Options::near_plane` of it).
    pub near: f32,
    /// Distance of the far clipping plane (NavigationInfo `visibilityLimit`, or beyond the
    /// world bounding box when that is 0); may be infinite.
    pub far: f32,
}

impl Default for Camera {
    /// The spec's default viewer: at (0, 0, 10) looking along -Z, fieldOfView π/4, near 0.125.
    fn default() -> Self {
        Camera {
            position: Vec3::new(0.0, 0.0, 10.0),
            orientation: Quat::IDENTITY,
            field_of_view: std::f32::consts::FRAC_PI_4,
            near: 0.125,
            far: f32::INFINITY,
        }
    }
}

impl Camera {
    /// The direction the camera looks in.
    pub fn forward(&self) -> Vec3 {
        self.orientation * Vec3::NEG_Z
    }
}

/// Which Viewpoint the picture is taken from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum ViewpointChoice {
    /// The first Viewpoint in file order (the one bound at load time, 4.6.10), or the spec's
    /// default viewer when there is none.
    #[default]
    First,
    /// The Viewpoint with this DEF name.
    Def(String),
    /// The Viewpoint at this position (from 0) among the file's Viewpoints in file order.
    Index(usize),
}

/// The camera of `choice`, with near and far from the bound NavigationInfo (the near plane
/// `near_share` × avatarSize[0]), framing `bounds` when `fit` is set (keeping the view
/// direction, backing off along it until the bounding sphere fits the field of view).
pub(crate) fn choose(
    scene: &Scene,
    bound: &Bound,
    (choice, near_share): (&ViewpointChoice, f32),
    fit: bool,
    bounds: Option<(Vec3, Vec3)>,
    warnings: &mut Vec<Diagnostic>,
) -> Result<Camera, RenderError> {
    let viewpoint = match choice {
        ViewpointChoice::First => bound.viewpoints.first(),
        ViewpointChoice::Def(name) => Some(
            bound
                .viewpoints
                .iter()
                .find(|v| scene.node(v.node).def_name() == Some(name.as_str()))
                .ok_or_else(|| RenderError::NoSuchViewpoint {
                    wanted: name.clone(),
                    known: viewpoint_names(scene, bound),
                })?,
        ),
        ViewpointChoice::Index(i) => {
            Some(
                bound
                    .viewpoints
                    .get(*i)
                    .ok_or_else(|| RenderError::NoSuchViewpoint {
                        wanted: format!("number {i}"),
                        known: viewpoint_names(scene, bound),
                    })?,
            )
        }
    };
    let mut camera = Camera::default();
    // NavigationInfo's sizes are in the bound Viewpoint's coordinate system (6.29).
    let mut scale = 1.0;
    if let Some(placed) = viewpoint {
        scale = from_viewpoint(scene, placed, &mut camera, warnings);
    }
    let mut avatar = 0.25;
    let mut visibility_limit = 0.0;
    if let Some(nav) = bound.navigation_info {
        let node = scene.node(nav.node);
        let size = node
            .field("avatarSize")
            .and_then(FieldValue::as_f32_slice)
            .and_then(|s| s.first().copied());
        if let Some(size) = size.filter(|s| *s > 0.0 && s.is_finite()) {
            avatar = size;
        }
        let limit = node.field("visibilityLimit").and_then(FieldValue::as_f32);
        if let Some(limit) = limit.filter(|l| *l > 0.0 && l.is_finite()) {
            visibility_limit = limit;
        }
    }
    let near_share = if near_share > 0.0 && near_share.is_finite() {
        near_share
    } else {
        0.5
    };
    camera.near = avatar * near_share * scale;
    camera.far = if visibility_limit > 0.0 {
        visibility_limit * scale
    } else {
        f32::INFINITY
    };
    if let Some((min, max)) = bounds {
        let center = (min + max) / 2.0;
        let radius = ((max - min).length() / 2.0).max(1e-6 * center.length().max(1.0));
        if fit {
            let distance = radius / (camera.field_of_view / 2.0).sin();
            camera.position = center - camera.forward() * distance;
            // Close enough for a small world, never nearer than the sphere allows.
            camera.near = camera.near.min(0.5 * (distance - radius));
        }
        if camera.far.is_infinite() {
            // Beyond the farthest point of the box: nothing drawn is clipped.
            let farthest = (camera.position - center).length() + radius;
            camera.far = (farthest * 1.01).max(camera.near * 2.0);
        }
    }
    Ok(camera)
}

fn viewpoint_names(scene: &Scene, bound: &Bound) -> Vec<String> {
    bound
        .viewpoints
        .iter()
        .enumerate()
        .map(|(i, v)| match scene.node(v.node).def_name() {
            Some(name) => format!("{i}: {name}"),
            None => format!("{i}"),
        })
        .collect()
}

/// Set position, orientation and field of view from a placed Viewpoint:
/// `camera_world = M · translate(position) · rot(orientation)` (geometry.md 10.2). Returns the
/// Viewpoint's accumulated scale (the mean of the three axes' scales).
fn from_viewpoint(
    scene: &Scene,
    placed: &Placed,
    camera: &mut Camera,
    warnings: &mut Vec<Diagnostic>,
) -> f32 {
    let node = scene.node(placed.node);
    let position = node
        .field("position")
        .and_then(FieldValue::as_vec3f)
        .map_or(Vec3::new(0.0, 0.0, 10.0), Vec3::from);
    let orientation = node
        .field("orientation")
        .and_then(FieldValue::as_rotation)
        .map_or(Quat::IDENTITY, rotation);
    let fov = node
        .field("fieldOfView")
        .and_then(FieldValue::as_f32)
        .unwrap_or(std::f32::consts::FRAC_PI_4);
    if fov > 0.0 && fov < std::f32::consts::PI {
        camera.field_of_view = fov;
    } else {
        warnings.push(warning(
            Code::BadValue,
            node,
            format!("Viewpoint fieldOfView {fov} is not in (0, π) (6.53); π/4 is used"),
        ));
    }
    let (scale, rotation, _) = placed.world.to_scale_rotation_translation();
    let world_position = placed.world.transform_point3(position);
    if world_position.is_finite() && rotation.is_finite() {
        camera.position = world_position;
        camera.orientation = (rotation * orientation).normalize();
    } else {
        warnings.push(warning(
            Code::BadValue,
            node,
            "the Viewpoint's transformation is degenerate; the default viewer is used".into(),
        ));
    }
    let scale = (scale.x.abs() + scale.y.abs() + scale.z.abs()) / 3.0;
    if scale.is_finite() && scale > 0.0 {
        scale
    } else {
        1.0
    }
}

/// An SFRotation as a unit quaternion (a zero axis is no rotation).
pub(crate) fn rotation([x, y, z, angle]: [f32; 4]) -> Quat {
    let axis = Vec3::new(x, y, z);
    let length = axis.length();
    if !(length > 0.0 && length.is_finite() && angle.is_finite()) {
        return Quat::IDENTITY;
    }
    Quat::from_axis_angle(axis / length, angle)
}

/// The camera's projection onto an image of `width` x `height` samples.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Projection {
    /// World to view coordinates (the camera at the origin looking along -Z).
    pub view: Affine3A,
    pub eye: Vec3,
    pub orientation: Quat,
    /// tan of half the horizontal and vertical viewing angles.
    pub tan_x: f32,
    pub tan_y: f32,
    pub width: f32,
    pub height: f32,
    pub near: f32,
    pub far: f32,
}

impl Projection {
    /// fieldOfView is the angle of the smaller dimension; the other follows from the aspect
    /// ratio, `tan(fovX/2) / tan(fovY/2) = width / height` (6.53).
    pub fn new(camera: &Camera, width: u32, height: u32) -> Projection {
        let (w, h) = (width as f32, height as f32);
        let t = (camera.field_of_view / 2.0).tan();
        let (tan_x, tan_y) = if w >= h {
            (t * w / h, t)
        } else {
            (t, t * h / w)
        };
        let camera_to_world = Mat4::from_rotation_translation(camera.orientation, camera.position);
        Projection {
            view: Affine3A::from_mat4(camera_to_world.inverse()),
            eye: camera.position,
            orientation: camera.orientation,
            tan_x,
            tan_y,
            width: w,
            height: h,
            near: camera.near,
            far: camera.far,
        }
    }

    /// Clip coordinates of a world point: `(x, y, w)` with the visible part in
    /// `-w <= x, y <= w` and `w` the distance in front of the eye.
    #[inline]
    pub fn clip(&self, p: Vec3) -> Vec3 {
        let v = self.view.transform_point3(p);
        Vec3::new(v.x / self.tan_x, v.y / self.tan_y, -v.z)
    }

    /// Sample coordinates of clip coordinates (x to the right, y down, in samples).
    #[inline]
    pub fn screen(&self, c: Vec3) -> (f32, f32) {
        let inv = 1.0 / c.z;
        (
            (c.x * inv + 1.0) * 0.5 * self.width,
            (1.0 - c.y * inv) * 0.5 * self.height,
        )
    }

    /// The world direction (not unit) of the ray through sample position (x, y).
    #[inline]
    pub fn ray(&self, x: f32, y: f32) -> Vec3 {
        let v = Vec3::new(
            (2.0 * x / self.width - 1.0) * self.tan_x,
            (1.0 - 2.0 * y / self.height) * self.tan_y,
            -1.0,
        );
        self.orientation * v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_of_view_goes_to_the_smaller_dimension() {
        let camera = Camera::default();
        let wide = Projection::new(&camera, 800, 400);
        assert!((wide.tan_y - (std::f32::consts::FRAC_PI_8).tan()).abs() < 1e-6);
        assert!((wide.tan_x - 2.0 * wide.tan_y).abs() < 1e-6);
        let tall = Projection::new(&camera, 400, 800);
        assert!((tall.tan_x - (std::f32::consts::FRAC_PI_8).tan()).abs() < 1e-6);
    }

    #[test]
    fn the_origin_projects_to_the_centre_and_rays_go_back_through_it() {
        let p = Projection::new(&Camera::default(), 800, 600);
        let c = p.clip(Vec3::ZERO);
        assert_eq!(c.z, 10.0);
        let (x, y) = p.screen(c);
        assert!((x - 400.0).abs() < 1e-3 && (y - 300.0).abs() < 1e-3);
        let corner = p.clip(Vec3::new(1.0, 1.0, 0.0));
        let (x, y) = p.screen(corner);
        let ray = p.ray(x, y);
        let hit = p.eye + ray * (10.0 / -ray.z);
        assert!((hit - Vec3::new(1.0, 1.0, 0.0)).length() < 1e-4, "{hit}");
        assert!(y < 300.0, "+Y is up in the picture");
    }
}

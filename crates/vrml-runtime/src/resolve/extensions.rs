//! Fields that real files give built-in nodes although VRML97 does not define them: X3D's
//! additions to the VRML97 node types, and Castle Game Engine's documented VRML extensions. A
//! field in this table is kept as written with a warning; any other unknown field on a built-in
//! node is an error (a typo, most likely).
//!
//! The table lists what the shared corpus of real files uses; it is data, so a new extension
//! is one line.

/// `(node type, field)`; `*` stands for every node type.
const EXTENSIONS: &[(&str, &str)] = &[
    // X3D: every node may carry metadata.
    ("*", "metadata"),
    // X3D additions to VRML97 nodes.
    ("Box", "solid"),
    ("Cone", "solid"),
    ("Cylinder", "solid"),
    ("Sphere", "solid"),
    ("Viewpoint", "centerOfRotation"),
    ("MovieTexture", "pauseTime"),
    ("MovieTexture", "resumeTime"),
    ("Appearance", "lineProperties"),
    ("Appearance", "fillProperties"),
    ("Appearance", "shaders"),
    ("Appearance", "blendMode"),
    ("ImageTexture", "textureProperties"),
    ("PixelTexture", "textureProperties"),
    ("MovieTexture", "textureProperties"),
    ("IndexedFaceSet", "attrib"),
    ("IndexedFaceSet", "fogCoord"),
    ("Shape", "shading"),
    ("TouchSensor", "description"),
    ("PlaneSensor", "description"),
    ("CylinderSensor", "description"),
    ("SphereSensor", "description"),
    // Castle Game Engine's VRML 2.0 extensions.
    ("Fog", "volumetric"),
    ("Fog", "volumetricDirection"),
    ("Fog", "volumetricVisibilityStart"),
    ("Viewpoint", "gravityUp"),
    ("Viewpoint", "up"),
    ("Viewpoint", "direction"),
    ("Viewpoint", "autoCenterOfRotation"),
    ("Material", "normalTexture"),
    ("Material", "mirror"),
    ("ImageTexture", "alphaChannel"),
    ("ImageTexture", "effects"),
    ("SpotLight", "shadows"),
    ("PointLight", "shadowVolumes"),
    ("PointLight", "shadowVolumesMain"),
    ("Background", "transparency"),
];

/// Whether `field` is a known extension of the built-in node type `node`.
pub(crate) fn is_extension(node: &str, field: &str) -> bool {
    EXTENSIONS
        .iter()
        .any(|&(n, f)| f == field && (n == node || n == "*"))
}

//! Every VRML97-to-X3D change of names this converter makes, in one place (the README lists
//! them with their clauses).
//!
//! X3D kept the VRML97 node set (19775-1 Annex E, the Immersive profile, is VRML97's), but
//! renamed three fields, the access types, and the ECMAScript protocol, and it writes in XML which
//! parent field a node stands in (`containerField`, 19776-1 4.3.5) with a default per node type.

use vrml_parser::FieldType;

/// The X3D name of field `name` of the built-in node `node`:
/// * `Switch.choice` is `children` (19775-1 10.4.4: Switch is an X3DGroupingNode),
/// * `LOD.level` is `children` (19775-1 23.4.3),
/// * `Collision.collide` is `enabled` (19775-1 23.4.2),
///
/// the same for their event forms (`set_choice`, `level_changed`, 4.4.2.2). Every other name is
/// unchanged.
pub fn field<'n>(node: &str, name: &'n str) -> &'n str {
    let renamed = |base: &str| -> Option<&'static str> {
        match (node, base) {
            ("Switch", "choice") | ("LOD", "level") => Some("children"),
            ("Collision", "collide") => Some("enabled"),
            _ => None,
        }
    };
    if let Some(new) = renamed(name) {
        return new;
    }
    if let Some(base) = name.strip_prefix("set_")
        && let Some(new) = renamed(base)
    {
        return match new {
            "children" => "set_children",
            _ => "set_enabled",
        };
    }
    if let Some(base) = name.strip_suffix("_changed")
        && let Some(new) = renamed(base)
    {
        return match new {
            "children" => "children_changed",
            _ => "enabled_changed",
        };
    }
    name
}

/// The `containerField` a node of type `node` gets in XML when none is written (19776-1 4.3.5,
/// the defaults of 19775-1's node definitions): the field that usually holds it. `children` for
/// children nodes, prototype instances and types this converter does not know.
pub fn default_container(node: &str) -> &'static str {
    match node {
        "Appearance" => "appearance",
        "AudioClip" => "source",
        "Box" | "Cone" | "Cylinder" | "ElevationGrid" | "Extrusion" | "IndexedFaceSet"
        | "IndexedLineSet" | "PointSet" | "Sphere" | "Text" => "geometry",
        "Color" => "color",
        "Coordinate" => "coord",
        "FontStyle" => "fontStyle",
        "ImageTexture" | "MovieTexture" | "PixelTexture" => "texture",
        "Material" => "material",
        "Normal" => "normal",
        "TextureCoordinate" => "texCoord",
        "TextureTransform" => "textureTransform",
        name if name.starts_with("Metadata") => "metadata",
        _ => "children",
    }
}

/// Fields whose X3D default differs from the VRML97 one, with the VRML97 default in X3D
/// syntax: the converter writes them even when the file left them out, so that the scene
/// means the same. NavigationInfo.type is `"WALK" "ANY"` in VRML97 (6.29) and `"EXAMINE" "ANY"`
/// in X3D (19775-1 23.4.4).
pub fn vrml97_defaults(node: &str) -> &'static [(&'static str, &'static [&'static str])] {
    match node {
        "NavigationInfo" => &[("type", &["WALK", "ANY"])],
        _ => &[],
    }
}

/// The protocols of inline Script code that X3D calls `ecmascript:` (19775-1 29.2.2 and
/// 19777-1): VRML97's `javascript:` (Annex C) and Cosmo's `vrmlscript:` dialect, a subset of it.
const SCRIPT_PROTOCOLS: [&str; 2] = ["javascript:", "vrmlscript:"];

/// A Script url entry with its protocol renamed: `javascript: code` becomes
/// `ecmascript: code`; anything else is returned as it is.
pub fn script_url(url: &str) -> Option<String> {
    SCRIPT_PROTOCOLS.iter().find_map(|p| {
        let rest = strip_prefix_ignore_case(url, p)?;
        Some(format!("ecmascript:{rest}"))
    })
}

/// Whether a Script url entry is inline code rather than a reference to a file.
pub fn is_inline_code(url: &str) -> bool {
    strip_prefix_ignore_case(url, "ecmascript:").is_some()
        || SCRIPT_PROTOCOLS
            .iter()
            .any(|p| strip_prefix_ignore_case(url, p).is_some())
}

fn strip_prefix_ignore_case<'u>(s: &'u str, prefix: &str) -> Option<&'u str> {
    let head = s.get(..prefix.len())?;
    head.eq_ignore_ascii_case(prefix)
        .then(|| &s[prefix.len()..])
}

/// The type of field `field` of `node` for node types VRML97 does not have but X3D does, as far
/// as VRML97-era files use them (X3D-era tools write metadata into VRML97 files): what lets the
/// converter write their values as X3D readers expect (19775-1 7.4 Metadata nodes).
pub fn x3d_field_type(node: &str, field: &str) -> Option<FieldType> {
    let ty = match (node, field) {
        (_, "name" | "reference") if node.starts_with("Metadata") => FieldType::SFString,
        ("MetadataString", "value") => FieldType::MFString,
        ("MetadataDouble", "value") => FieldType::MFDouble,
        ("MetadataFloat", "value") => FieldType::MFFloat,
        ("MetadataInteger", "value") => FieldType::MFInt32,
        ("MetadataBoolean", "value") => FieldType::MFBool,
        ("MetadataSet", "value") => FieldType::MFNode,
        _ => return None,
    };
    Some(ty)
}

/// The name a PROTO is written under: its own, unless X3D has a built-in node of
/// that name (VRML97 files emulate X3D nodes such as CADFace or Polyline2D with PROTOs): X3D
/// browsers such as X_ITE do not let a prototype replace a built-in node, and its instances
/// would become the built-in. Then it is `{name}_PROTO`, and its instances too.
pub fn prototype(name: &str) -> std::borrow::Cow<'_, str> {
    if X3D_NODES.binary_search(&name).is_ok() {
        std::borrow::Cow::Owned(format!("{name}_PROTO"))
    } else {
        std::borrow::Cow::Borrowed(name)
    }
}

/// The node types of X3D 4.0 and its drafts (sorted), as X_ITE's type definitions list them
/// (`x_ite.d.ts`, "Concrete Node Types"), the 54 of VRML97 among them.
const X3D_NODES: &[&str] = &[
    "AcousticProperties",
    "Analyser",
    "Anchor",
    "AnisotropyMaterialExtension",
    "Appearance",
    "Arc2D",
    "ArcClose2D",
    "AudioClip",
    "AudioDestination",
    "Background",
    "BallJoint",
    "Billboard",
    "BiquadFilter",
    "BlendMode",
    "BlendedVolumeStyle",
    "BooleanFilter",
    "BooleanSequencer",
    "BooleanToggle",
    "BooleanTrigger",
    "BoundaryEnhancementVolumeStyle",
    "BoundedPhysicsModel",
    "Box",
    "BufferAudioSource",
    "CADAssembly",
    "CADFace",
    "CADLayer",
    "CADPart",
    "CartoonVolumeStyle",
    "ChannelMerger",
    "ChannelSelector",
    "ChannelSplitter",
    "Circle2D",
    "ClearcoatMaterialExtension",
    "ClipPlane",
    "CollidableOffset",
    "CollidableShape",
    "Collision",
    "CollisionCollection",
    "CollisionSensor",
    "CollisionSpace",
    "Color",
    "ColorChaser",
    "ColorDamper",
    "ColorInterpolator",
    "ColorRGBA",
    "ComposedCubeMapTexture",
    "ComposedShader",
    "ComposedTexture3D",
    "ComposedVolumeStyle",
    "Cone",
    "ConeEmitter",
    "Contact",
    "Contour2D",
    "ContourPolyline2D",
    "Convolver",
    "Coordinate",
    "CoordinateChaser",
    "CoordinateDamper",
    "CoordinateDouble",
    "CoordinateInterpolator",
    "CoordinateInterpolator2D",
    "Cylinder",
    "CylinderSensor",
    "DISEntityManager",
    "DISEntityTypeMapping",
    "Delay",
    "DepthMode",
    "DiffuseTransmissionMaterialExtension",
    "DirectionalLight",
    "Disk2D",
    "DispersionMaterialExtension",
    "DoubleAxisHingeJoint",
    "DynamicsCompressor",
    "EaseInEaseOut",
    "EdgeEnhancementVolumeStyle",
    "ElevationGrid",
    "EmissiveStrengthMaterialExtension",
    "EnvironmentLight",
    "EspduTransform",
    "ExplosionEmitter",
    "Extrusion",
    "FillProperties",
    "FloatVertexAttribute",
    "Fog",
    "FogCoordinate",
    "FontStyle",
    "ForcePhysicsModel",
    "Gain",
    "GeneratedCubeMapTexture",
    "GeoCoordinate",
    "GeoElevationGrid",
    "GeoLOD",
    "GeoLocation",
    "GeoMetadata",
    "GeoOrigin",
    "GeoPositionInterpolator",
    "GeoProximitySensor",
    "GeoTouchSensor",
    "GeoTransform",
    "GeoViewpoint",
    "Group",
    "HAnimDisplacer",
    "HAnimHumanoid",
    "HAnimJoint",
    "HAnimMotion",
    "HAnimSegment",
    "HAnimSite",
    "IORMaterialExtension",
    "ImageCubeMapTexture",
    "ImageTexture",
    "ImageTexture3D",
    "ImageTextureAtlas",
    "IndexedFaceSet",
    "IndexedLineSet",
    "IndexedQuadSet",
    "IndexedTriangleFanSet",
    "IndexedTriangleSet",
    "IndexedTriangleStripSet",
    "Inline",
    "InlineGeometry",
    "InstancedShape",
    "IntegerSequencer",
    "IntegerTrigger",
    "IridescenceMaterialExtension",
    "IsoSurfaceVolumeData",
    "KeySensor",
    "LOD",
    "Layer",
    "LayerSet",
    "Layout",
    "LayoutGroup",
    "LayoutLayer",
    "LinePickSensor",
    "LineProperties",
    "LineSet",
    "ListenerPointSource",
    "LoadSensor",
    "LocalFog",
    "Material",
    "Matrix3VertexAttribute",
    "Matrix4VertexAttribute",
    "MetadataBoolean",
    "MetadataDouble",
    "MetadataFloat",
    "MetadataInteger",
    "MetadataSet",
    "MetadataString",
    "MicrophoneSource",
    "MotorJoint",
    "MovieTexture",
    "MultiTexture",
    "MultiTextureCoordinate",
    "MultiTextureTransform",
    "NavigationInfo",
    "Normal",
    "NormalInterpolator",
    "NurbsCurve",
    "NurbsCurve2D",
    "NurbsOrientationInterpolator",
    "NurbsPatchSurface",
    "NurbsPositionInterpolator",
    "NurbsSet",
    "NurbsSurfaceInterpolator",
    "NurbsSweptSurface",
    "NurbsSwungSurface",
    "NurbsTextureCoordinate",
    "NurbsTrimmedSurface",
    "OpacityMapVolumeStyle",
    "OrientationChaser",
    "OrientationDamper",
    "OrientationInterpolator",
    "OrthoViewpoint",
    "OscillatorSource",
    "PackagedShader",
    "ParticleSystem",
    "PeriodicWave",
    "PhysicalMaterial",
    "PickableGroup",
    "PixelTexture",
    "PixelTexture3D",
    "PlaneSensor",
    "PointEmitter",
    "PointLight",
    "PointPickSensor",
    "PointProperties",
    "PointSet",
    "Polyline2D",
    "PolylineEmitter",
    "Polypoint2D",
    "PositionChaser",
    "PositionChaser2D",
    "PositionDamper",
    "PositionDamper2D",
    "PositionInterpolator",
    "PositionInterpolator2D",
    "PrimitivePickSensor",
    "ProgramShader",
    "ProjectionVolumeStyle",
    "ProximitySensor",
    "QuadSet",
    "ReceiverPdu",
    "Rectangle2D",
    "RenderedTexture",
    "RigidBody",
    "RigidBodyCollection",
    "ScalarChaser",
    "ScalarDamper",
    "ScalarInterpolator",
    "ScreenFontStyle",
    "ScreenGroup",
    "Script",
    "SegmentedVolumeData",
    "ShadedVolumeStyle",
    "ShaderPart",
    "ShaderProgram",
    "Shape",
    "SheenMaterialExtension",
    "SignalPdu",
    "SilhouetteEnhancementVolumeStyle",
    "SingleAxisHingeJoint",
    "SliderJoint",
    "Sound",
    "SpatialSound",
    "SpecularGlossinessMaterial",
    "SpecularMaterialExtension",
    "Sphere",
    "SphereSensor",
    "SplinePositionInterpolator",
    "SplinePositionInterpolator2D",
    "SplineScalarInterpolator",
    "SpotLight",
    "SquadOrientationInterpolator",
    "StaticGroup",
    "StreamAudioDestination",
    "StreamAudioSource",
    "StringSensor",
    "SurfaceEmitter",
    "Switch",
    "Tangent",
    "TexCoordChaser2D",
    "TexCoordDamper2D",
    "Text",
    "TextureBackground",
    "TextureCoordinate",
    "TextureCoordinate3D",
    "TextureCoordinate4D",
    "TextureCoordinateGenerator",
    "TextureProjector",
    "TextureProjectorParallel",
    "TextureProperties",
    "TextureTransform",
    "TextureTransform3D",
    "TextureTransformMatrix3D",
    "TimeSensor",
    "TimeTrigger",
    "ToneMappedVolumeStyle",
    "TouchSensor",
    "Transform",
    "TransformSensor",
    "TransmissionMaterialExtension",
    "TransmitterPdu",
    "TriangleFanSet",
    "TriangleSet",
    "TriangleSet2D",
    "TriangleStripSet",
    "TwoSidedMaterial",
    "UniversalJoint",
    "UnlitMaterial",
    "Viewpoint",
    "ViewpointGroup",
    "Viewport",
    "VisibilitySensor",
    "VolumeData",
    "VolumeEmitter",
    "VolumeMaterialExtension",
    "VolumePickSensor",
    "VolumeScatterMaterialExtension",
    "WaveShaper",
    "WindPhysicsModel",
    "WorldInfo",
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renamed_fields_and_their_events() {
        assert_eq!(field("Switch", "choice"), "children");
        assert_eq!(field("Switch", "set_choice"), "set_children");
        assert_eq!(field("Switch", "choice_changed"), "children_changed");
        assert_eq!(field("LOD", "level"), "children");
        assert_eq!(field("LOD", "level_changed"), "children_changed");
        assert_eq!(field("Collision", "collide"), "enabled");
        assert_eq!(field("Collision", "set_collide"), "set_enabled");
        assert_eq!(field("Switch", "whichChoice"), "whichChoice");
        assert_eq!(field("Group", "choice"), "choice");
        assert_eq!(field("Transform", "set_translation"), "set_translation");
    }

    #[test]
    fn script_protocols() {
        assert_eq!(script_url("javascript: f()").unwrap(), "ecmascript: f()");
        assert_eq!(script_url("JavaScript:f()").unwrap(), "ecmascript:f()");
        assert_eq!(script_url("vrmlscript:f()").unwrap(), "ecmascript:f()");
        assert_eq!(script_url("ecmascript:f()"), None);
        assert_eq!(script_url("foo.js"), None);
        assert!(is_inline_code("ecmascript: x"));
        assert!(is_inline_code("javascript: x"));
        assert!(!is_inline_code("x.js"));
    }

    #[test]
    fn containers() {
        assert_eq!(default_container("Box"), "geometry");
        assert_eq!(default_container("MovieTexture"), "texture");
        assert_eq!(default_container("Transform"), "children");
        assert_eq!(default_container("MetadataString"), "metadata");
        assert_eq!(default_container("SomePrototype"), "children");
    }
}

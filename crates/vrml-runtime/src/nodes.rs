//! The 54 built-in node interfaces of VRML97 (clause 6), as plain data, with the member naming
//! rules of 4.7 and the node-type contexts of 4.6.5 (Table 4.3).
//!
//! [`all`] is a transcription of `spec/nodes.txt`: the members of every box in the spec's
//! order, with their defaults in file syntax. A unit test parses `nodes.txt` and compares it with
//! this table member by member, so the two cannot drift apart silently.
//!
//! ```
//! use vrml_parser::AccessKind;
//! use vrml_runtime::nodes::{allowed_in, builtin, fits};
//!
//! let transform = builtin("Transform").unwrap();
//! // 4.7: exposedField `translation` is also eventIn `set_translation`.
//! let translation = transform.event_in("set_translation").unwrap();
//! assert_eq!(translation.access, AccessKind::ExposedField);
//! assert_eq!(translation.default_value(), Some(&vrml_runtime::FieldValue::SFVec3f([0.0; 3])));
//!
//! // Table 4.3: Shape.geometry takes geometry nodes, Group.children takes children nodes.
//! let sphere = builtin("Sphere").unwrap();
//! assert!(fits(sphere.class, allowed_in("Shape", "geometry").unwrap()));
//! assert!(!fits(sphere.class, allowed_in("Group", "children").unwrap()));
//! ```

use std::fmt;

use crate::value::{FieldValue, Image};
use DefaultValue::*;
use vrml_parser::{AccessKind, FieldType};
// The table below names types the way the boxes do; MFTime is the one type no built-in uses.
use FieldType::{
    MFColor, MFFloat, MFInt32, MFNode, MFRotation, MFString, MFVec2f, MFVec3f, SFBool, SFColor,
    SFFloat, SFImage, SFInt32, SFNode, SFRotation, SFString, SFTime, SFVec2f, SFVec3f,
};

/// The public interface of a built-in node type: one syntax box of clause 6.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeInterface {
    /// The node type name, e.g. `"IndexedFaceSet"` (case-sensitive, 4.3.1).
    pub name: &'static str,
    /// The members in the order of the box. By the convention of 6.1 that is eventIns,
    /// exposedFields, fields, eventOuts, each alphabetical; the spec prints Background, Cone,
    /// ElevationGrid, Fog, ProximitySensor and Text otherwise, and their order is kept.
    pub members: &'static [Member],
    /// The node-type contexts this node may stand in (4.6.5, 4.6.3). One class for every built-in
    /// except MovieTexture, which is both a texture (4.6.3.3) and a sound source (6.42).
    pub class: NodeClass,
}

/// One interface declaration of a built-in node: `exposedField SFVec3f translation 0 0 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Member {
    /// `field`, `exposedField`, `eventIn` or `eventOut`.
    pub access: AccessKind,
    /// The field type (clause 5).
    pub ty: FieldType,
    /// The member name, exactly as in the spec (`set_fraction`, `value_changed`, `isActive`).
    pub name: &'static str,
    /// The default value, as typed constant data transcribed from the box (`-1 -1 -1` is
    /// `Vec3f([-1.0, -1.0, -1.0])`; an MF default without brackets is a one-element list, 5.1);
    /// [`DefaultValue::Event`] for eventIn and eventOut, which have no value in a file.
    /// [`Member::default_value`] gives it as a [`FieldValue`].
    pub default: DefaultValue,
}

/// A default value as constant data: the table is `static`, built by the compiler, and typed
/// once (no text is parsed at run time). One variant per field type, plus [`DefaultValue::Event`].
#[allow(missing_docs)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DefaultValue {
    /// An eventIn or eventOut: no value.
    Event,
    Bool(bool),
    Float(f32),
    Int(i32),
    Time(f64),
    Vec2f([f32; 2]),
    Vec3f([f32; 3]),
    Color([f32; 3]),
    Rotation([f32; 4]),
    Str(&'static str),
    /// `0 0 0`, the only SFImage default.
    EmptyImage,
    /// `NULL`, the only SFNode default.
    Null,
    Floats(&'static [f32]),
    Ints(&'static [i32]),
    Vec2fs(&'static [[f32; 2]]),
    Vec3fs(&'static [[f32; 3]]),
    Colors(&'static [[f32; 3]]),
    Rotations(&'static [[f32; 4]]),
    Strs(&'static [&'static str]),
    /// `[]`, the only MFNode default.
    NoNodes,
}

impl DefaultValue {
    /// The value, or `None` for an event.
    pub fn to_value(self) -> Option<FieldValue> {
        use DefaultValue as D;
        use FieldValue as V;
        Some(match self {
            D::Event => return None,
            D::Bool(v) => V::SFBool(v),
            D::Float(v) => V::SFFloat(v),
            D::Int(v) => V::SFInt32(v),
            D::Time(v) => V::SFTime(v),
            D::Vec2f(v) => V::SFVec2f(v),
            D::Vec3f(v) => V::SFVec3f(v),
            D::Color(v) => V::SFColor(v),
            D::Rotation(v) => V::SFRotation(v),
            D::Str(v) => V::SFString(v.to_string()),
            D::EmptyImage => V::SFImage(Image::default()),
            D::Null => V::SFNode(None),
            D::Floats(v) => V::MFFloat(v.to_vec()),
            D::Ints(v) => V::MFInt32(v.to_vec()),
            D::Vec2fs(v) => V::MFVec2f(v.to_vec()),
            D::Vec3fs(v) => V::MFVec3f(v.to_vec()),
            D::Colors(v) => V::MFColor(v.to_vec()),
            D::Rotations(v) => V::MFRotation(v.to_vec()),
            D::Strs(v) => V::MFString(v.iter().map(|s| s.to_string()).collect()),
            D::NoNodes => V::MFNode(Vec::new()),
        })
    }
}

impl Member {
    /// The typed default of a field or exposedField (`None` for events), made once for the
    /// whole process: the same `&'static` value for every node that does not give the field.
    pub fn default_value(&'static self) -> Option<&'static FieldValue> {
        crate::defaults::of(self)
    }
}

/// A set of node-type classes, for the context checks of 4.6.5: "may a node of this type stand in
/// that SFNode/MFNode field?". A node type has a set (see [`NodeInterface::class`]), a field
/// accepts a set (see [`allowed_in`]), and the node fits when the two share a class ([`fits`]).
///
/// A set rather than an enum because one built-in, MovieTexture, belongs to two classes; a PROTO
/// instance takes the set of its first body node (4.8.3).
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct NodeClass(u32);

impl NodeClass {
    /// The empty set: no node fits.
    pub const NONE: NodeClass = NodeClass(0);
    /// Children nodes (4.6.5): what grouping nodes, `LOD.level`, `Switch.choice` and the top level
    /// of a file (4.4.1) accept.
    pub const CHILDREN: NodeClass = NodeClass(1 << 0);
    /// Geometry nodes (4.6.3.1): Box, Cone, Cylinder, ElevationGrid, Extrusion, IndexedFaceSet,
    /// IndexedLineSet, PointSet, Sphere, Text.
    pub const GEOMETRY: NodeClass = NodeClass(1 << 1);
    /// The Appearance node (4.6.3.3).
    pub const APPEARANCE: NodeClass = NodeClass(1 << 2);
    /// The Material node (4.6.3.3).
    pub const MATERIAL: NodeClass = NodeClass(1 << 3);
    /// Texture nodes (4.6.3.3): ImageTexture, MovieTexture, PixelTexture.
    pub const TEXTURE: NodeClass = NodeClass(1 << 4);
    /// The TextureTransform node (4.6.3.3).
    pub const TEXTURE_TRANSFORM: NodeClass = NodeClass(1 << 5);
    /// The Coordinate node (4.6.3.2).
    pub const COORDINATE: NodeClass = NodeClass(1 << 6);
    /// The Color node (4.6.3.2).
    pub const COLOR: NodeClass = NodeClass(1 << 7);
    /// The Normal node (4.6.3.2).
    pub const NORMAL: NodeClass = NodeClass(1 << 8);
    /// The TextureCoordinate node (4.6.3.2).
    pub const TEXTURE_COORDINATE: NodeClass = NodeClass(1 << 9);
    /// The FontStyle node (6.20).
    pub const FONT_STYLE: NodeClass = NodeClass(1 << 10);
    /// Sound sources (6.42): AudioClip and MovieTexture.
    pub const AUDIO_SOURCE: NodeClass = NodeClass(1 << 11);
    /// Every class: what a Script's SFNode/MFNode fields accept (6.40 sets no restriction).
    pub const ANY: NodeClass = NodeClass((1 << 12) - 1);

    /// Each single class with its name and the wording used by `Display`.
    const SINGLES: [(NodeClass, &'static str, &'static str); 12] = [
        (NodeClass::CHILDREN, "CHILDREN", "children node"),
        (NodeClass::GEOMETRY, "GEOMETRY", "geometry node"),
        (NodeClass::APPEARANCE, "APPEARANCE", "Appearance"),
        (NodeClass::MATERIAL, "MATERIAL", "Material"),
        (NodeClass::TEXTURE, "TEXTURE", "texture node"),
        (
            NodeClass::TEXTURE_TRANSFORM,
            "TEXTURE_TRANSFORM",
            "TextureTransform",
        ),
        (NodeClass::COORDINATE, "COORDINATE", "Coordinate"),
        (NodeClass::COLOR, "COLOR", "Color"),
        (NodeClass::NORMAL, "NORMAL", "Normal"),
        (
            NodeClass::TEXTURE_COORDINATE,
            "TEXTURE_COORDINATE",
            "TextureCoordinate",
        ),
        (NodeClass::FONT_STYLE, "FONT_STYLE", "FontStyle"),
        (NodeClass::AUDIO_SOURCE, "AUDIO_SOURCE", "sound source"),
    ];

    /// The classes in `self` or in `other`.
    pub const fn union(self, other: NodeClass) -> NodeClass {
        NodeClass(self.0 | other.0)
    }

    /// True when `self` and `other` share a class.
    pub const fn intersects(self, other: NodeClass) -> bool {
        self.0 & other.0 != 0
    }

    /// True when every class of `other` is in `self`.
    pub const fn contains(self, other: NodeClass) -> bool {
        self.0 & other.0 == other.0
    }

    /// True for the empty set.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

impl fmt::Debug for NodeClass {
    /// `NodeClass(TEXTURE | AUDIO_SOURCE)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("NodeClass(")?;
        let mut names = NodeClass::SINGLES
            .iter()
            .filter(|(class, _, _)| self.contains(*class))
            .map(|(_, name, _)| name);
        match names.next() {
            None => f.write_str("NONE")?,
            Some(first) => {
                f.write_str(first)?;
                for name in names {
                    write!(f, " | {name}")?;
                }
            }
        }
        f.write_str(")")
    }
}

impl fmt::Display for NodeClass {
    /// Spec wording for messages: `children node`, `texture node or sound source`, `any node`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if *self == NodeClass::ANY {
            return f.write_str("any node");
        }
        let mut words = NodeClass::SINGLES
            .iter()
            .filter(|(class, _, _)| self.contains(*class))
            .map(|(_, _, words)| words);
        match words.next() {
            None => f.write_str("no node"),
            Some(first) => {
                f.write_str(first)?;
                for w in words {
                    write!(f, " or {w}")?;
                }
                Ok(())
            }
        }
    }
}

impl NodeInterface {
    /// The member named exactly `name`, whatever its access kind.
    pub fn member(&self, name: &str) -> Option<&'static Member> {
        self.members.iter().find(|m| m.name == name)
    }

    /// The member that receives events sent to `name`: an eventIn or exposedField named exactly
    /// `name`, else, for `set_zzz`, the exposedField `zzz` (4.7: an exposedField `zzz` is also the
    /// eventIn `set_zzz`). A plain `field` never receives events.
    pub fn event_in(&self, name: &str) -> Option<&'static Member> {
        let exact = self
            .member(name)
            .filter(|m| matches!(m.access, AccessKind::EventIn | AccessKind::ExposedField));
        exact.or_else(|| {
            let zzz = name.strip_prefix("set_")?;
            self.member(zzz)
                .filter(|m| m.access == AccessKind::ExposedField)
        })
    }

    /// The member that sends the events named `name`: an eventOut or exposedField named exactly
    /// `name`, else, for `zzz_changed`, the exposedField `zzz` (4.7: an exposedField `zzz` is also
    /// the eventOut `zzz_changed`). A plain `field` never sends events.
    pub fn event_out(&self, name: &str) -> Option<&'static Member> {
        let exact = self
            .member(name)
            .filter(|m| matches!(m.access, AccessKind::EventOut | AccessKind::ExposedField));
        exact.or_else(|| {
            let zzz = name.strip_suffix("_changed")?;
            self.member(zzz)
                .filter(|m| m.access == AccessKind::ExposedField)
        })
    }

    /// The field or exposedField named exactly `name`: what a node statement may give a value
    /// (4.7; `set_zzz` and `zzz_changed` are event names and cannot be written in a node body).
    pub fn field(&self, name: &str) -> Option<&'static Member> {
        self.member(name).filter(|m| m.access.has_value())
    }

    /// The node types valid in the SFNode/MFNode member `field` of this node (Table 4.3,
    /// completed), or `None` when this node has no node-valued member of that name.
    ///
    /// `field` is an exact member name, so the MFNode eventIns `addChildren`/`removeChildren` are
    /// covered too. A Script's own members are not node-valued, but any other name is taken to be
    /// one of the fields the author declared, which accept any node (6.40); checking that such a
    /// field exists and is SFNode/MFNode is the caller's business.
    pub fn allowed(&self, field: &str) -> Option<NodeClass> {
        match self.member(field) {
            Some(m) if m.ty.is_node() => Some(valid_types(m.name)),
            Some(_) => None,
            None if self.name == "Script" => Some(NodeClass::ANY),
            None => None,
        }
    }
}

/// The node types valid in the node-valued member `name` of a built-in (Table 4.3).
///
/// Among the 54 built-ins the member name alone decides this: `color` is always a Color node,
/// `coord` always a Coordinate node, and so on (a test checks every SFNode/MFNode member of
/// [`all`]). Rows the table in 4.6.5 leaves out (digest A13) come from the node texts:
/// `Appearance.textureTransform` (4.6.3.3), `Collision.proxy` (6.8), `PointSet.color`/`coord`
/// (6.36).
fn valid_types(name: &str) -> NodeClass {
    match name {
        // 4.6.5: grouping nodes, LOD (6.26), Switch (6.46) and Collision.proxy (6.8) hold
        // children nodes.
        "children" | "addChildren" | "removeChildren" | "level" | "choice" | "proxy" => {
            NodeClass::CHILDREN
        }
        "appearance" => NodeClass::APPEARANCE,
        "geometry" => NodeClass::GEOMETRY,
        "material" => NodeClass::MATERIAL,
        "texture" => NodeClass::TEXTURE,
        "textureTransform" => NodeClass::TEXTURE_TRANSFORM,
        "coord" => NodeClass::COORDINATE,
        "color" => NodeClass::COLOR,
        "normal" => NodeClass::NORMAL,
        "texCoord" => NodeClass::TEXTURE_COORDINATE,
        "fontStyle" => NodeClass::FONT_STYLE,
        // 6.42: a Sound's source is an AudioClip or a MovieTexture.
        "source" => NodeClass::AUDIO_SOURCE,
        _ => NodeClass::NONE,
    }
}

/// The 54 built-in node interfaces, in clause order (6.2 Anchor to 6.55 WorldInfo), which is
/// alphabetical.
pub fn all() -> &'static [NodeInterface] {
    &NODES
}

/// The built-in node type named exactly `name` (case-sensitive, 4.3.1), or `None` for a PROTO,
/// EXTERNPROTO or unknown type.
pub fn builtin(name: &str) -> Option<&'static NodeInterface> {
    // Clause 6 orders the nodes alphabetically, which is also their byte order (tested), so the
    // table in spec order can be binary searched: six string comparisons at most.
    let index = NODES.binary_search_by(|node| node.name.cmp(name)).ok()?;
    Some(&NODES[index])
}

/// The node types valid in field `field` of the built-in node `node` (Table 4.3), or `None` when
/// `node` is not a built-in or `field` is not one of its SFNode/MFNode members. See
/// [`NodeInterface::allowed`].
pub fn allowed_in(node: &str, field: &str) -> Option<NodeClass> {
    builtin(node)?.allowed(field)
}

/// True when a node of class `class` may stand where `allowed` is expected (4.6.5).
pub fn fits(class: NodeClass, allowed: NodeClass) -> bool {
    class.intersects(allowed)
}

// One constructor per access kind, so that each row of the table reads like a line of the box.

const fn field(ty: FieldType, name: &'static str, default: DefaultValue) -> Member {
    Member {
        access: AccessKind::Field,
        ty,
        name,
        default,
    }
}

const fn exposed_field(ty: FieldType, name: &'static str, default: DefaultValue) -> Member {
    Member {
        access: AccessKind::ExposedField,
        ty,
        name,
        default,
    }
}

const fn event_in(ty: FieldType, name: &'static str) -> Member {
    Member {
        access: AccessKind::EventIn,
        ty,
        name,
        default: Event,
    }
}

const fn event_out(ty: FieldType, name: &'static str) -> Member {
    Member {
        access: AccessKind::EventOut,
        ty,
        name,
        default: Event,
    }
}

/// The 54 built-in node interfaces, in clause order (6.2 Anchor to 6.55 WorldInfo), each box's
/// members in the box's order. Range comments are the spec's: `(`/`)` exclusive, `[`/`]`
/// inclusive.
///
/// The Script box (6.40) holds only Script's own members; its "any number of" lines are
/// placeholders for the author's declarations, not members.
// The spec writes 0.785398 and 1.570796, not π/4 and π/2: the defaults are its numbers.
#[allow(clippy::approx_constant)]
static NODES: [NodeInterface; 54] = [
    // 6.2 Anchor
    NodeInterface {
        name: "Anchor",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(MFNode, "addChildren"),
            event_in(MFNode, "removeChildren"),
            exposed_field(MFNode, "children", NoNodes),
            exposed_field(SFString, "description", Str("")),
            exposed_field(MFString, "parameter", Strs(&[])),
            exposed_field(MFString, "url", Strs(&[])),
            field(SFVec3f, "bboxCenter", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            field(SFVec3f, "bboxSize", Vec3f([-1.0, -1.0, -1.0])), // (0,∞) or -1,-1,-1
        ],
    },
    // 6.3 Appearance
    NodeInterface {
        name: "Appearance",
        class: NodeClass::APPEARANCE,
        members: &[
            exposed_field(SFNode, "material", Null),
            exposed_field(SFNode, "texture", Null),
            exposed_field(SFNode, "textureTransform", Null),
        ],
    },
    // 6.4 AudioClip
    NodeInterface {
        name: "AudioClip",
        class: NodeClass::AUDIO_SOURCE,
        members: &[
            exposed_field(SFString, "description", Str("")),
            exposed_field(SFBool, "loop", Bool(false)),
            exposed_field(SFFloat, "pitch", Float(1.0)), // (0,∞)
            exposed_field(SFTime, "startTime", Time(0.0)), // (-∞,∞)
            exposed_field(SFTime, "stopTime", Time(0.0)), // (-∞,∞)
            exposed_field(MFString, "url", Strs(&[])),
            event_out(SFTime, "duration_changed"),
            event_out(SFBool, "isActive"),
        ],
    },
    // 6.5 Background
    NodeInterface {
        name: "Background",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFBool, "set_bind"),
            exposed_field(MFFloat, "groundAngle", Floats(&[])), // [0,π/2]
            exposed_field(MFColor, "groundColor", Colors(&[])), // [0,1]
            exposed_field(MFString, "backUrl", Strs(&[])),
            exposed_field(MFString, "bottomUrl", Strs(&[])),
            exposed_field(MFString, "frontUrl", Strs(&[])),
            exposed_field(MFString, "leftUrl", Strs(&[])),
            exposed_field(MFString, "rightUrl", Strs(&[])),
            exposed_field(MFString, "topUrl", Strs(&[])),
            exposed_field(MFFloat, "skyAngle", Floats(&[])), // [0,π]
            exposed_field(MFColor, "skyColor", Colors(&[[0.0, 0.0, 0.0]])), // [0,1]
            event_out(SFBool, "isBound"),
        ],
    },
    // 6.6 Billboard
    NodeInterface {
        name: "Billboard",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(MFNode, "addChildren"),
            event_in(MFNode, "removeChildren"),
            exposed_field(SFVec3f, "axisOfRotation", Vec3f([0.0, 1.0, 0.0])), // (-∞,∞)
            exposed_field(MFNode, "children", NoNodes),
            field(SFVec3f, "bboxCenter", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            field(SFVec3f, "bboxSize", Vec3f([-1.0, -1.0, -1.0])), // (0,∞) or -1,-1,-1
        ],
    },
    // 6.7 Box
    NodeInterface {
        name: "Box",
        class: NodeClass::GEOMETRY,
        members: &[
            field(SFVec3f, "size", Vec3f([2.0, 2.0, 2.0])), // (0,∞)
        ],
    },
    // 6.8 Collision
    NodeInterface {
        name: "Collision",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(MFNode, "addChildren"),
            event_in(MFNode, "removeChildren"),
            exposed_field(MFNode, "children", NoNodes),
            exposed_field(SFBool, "collide", Bool(true)),
            field(SFVec3f, "bboxCenter", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            field(SFVec3f, "bboxSize", Vec3f([-1.0, -1.0, -1.0])), // (0,∞) or -1,-1,-1
            field(SFNode, "proxy", Null),
            event_out(SFTime, "collideTime"),
        ],
    },
    // 6.9 Color
    NodeInterface {
        name: "Color",
        class: NodeClass::COLOR,
        members: &[
            exposed_field(MFColor, "color", Colors(&[])), // [0,1]
        ],
    },
    // 6.10 ColorInterpolator
    NodeInterface {
        name: "ColorInterpolator",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFFloat, "set_fraction"),               // (-∞,∞)
            exposed_field(MFFloat, "key", Floats(&[])),      // (-∞,∞)
            exposed_field(MFColor, "keyValue", Colors(&[])), // [0,1]
            event_out(SFColor, "value_changed"),
        ],
    },
    // 6.11 Cone
    NodeInterface {
        name: "Cone",
        class: NodeClass::GEOMETRY,
        members: &[
            field(SFFloat, "bottomRadius", Float(1.0)), // (0,∞)
            field(SFFloat, "height", Float(2.0)),       // (0,∞)
            field(SFBool, "side", Bool(true)),
            field(SFBool, "bottom", Bool(true)),
        ],
    },
    // 6.12 Coordinate
    NodeInterface {
        name: "Coordinate",
        class: NodeClass::COORDINATE,
        members: &[
            exposed_field(MFVec3f, "point", Vec3fs(&[])), // (-∞,∞)
        ],
    },
    // 6.13 CoordinateInterpolator
    NodeInterface {
        name: "CoordinateInterpolator",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFFloat, "set_fraction"),               // (-∞,∞)
            exposed_field(MFFloat, "key", Floats(&[])),      // (-∞,∞)
            exposed_field(MFVec3f, "keyValue", Vec3fs(&[])), // (-∞,∞)
            event_out(MFVec3f, "value_changed"),
        ],
    },
    // 6.14 Cylinder
    NodeInterface {
        name: "Cylinder",
        class: NodeClass::GEOMETRY,
        members: &[
            field(SFBool, "bottom", Bool(true)),
            field(SFFloat, "height", Float(2.0)), // (0,∞)
            field(SFFloat, "radius", Float(1.0)), // (0,∞)
            field(SFBool, "side", Bool(true)),
            field(SFBool, "top", Bool(true)),
        ],
    },
    // 6.15 CylinderSensor
    NodeInterface {
        name: "CylinderSensor",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFBool, "autoOffset", Bool(true)),
            exposed_field(SFFloat, "diskAngle", Float(0.262)), // (0,π/2)
            exposed_field(SFBool, "enabled", Bool(true)),
            exposed_field(SFFloat, "maxAngle", Float(-1.0)), // [-2π,2π]
            exposed_field(SFFloat, "minAngle", Float(0.0)),  // [-2π,2π]
            exposed_field(SFFloat, "offset", Float(0.0)),    // (-∞,∞)
            event_out(SFBool, "isActive"),
            event_out(SFRotation, "rotation_changed"),
            event_out(SFVec3f, "trackPoint_changed"),
        ],
    },
    // 6.16 DirectionalLight
    NodeInterface {
        name: "DirectionalLight",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFFloat, "ambientIntensity", Float(0.0)), // [0,1]
            exposed_field(SFColor, "color", Color([1.0, 1.0, 1.0])), // [0,1]
            exposed_field(SFVec3f, "direction", Vec3f([0.0, 0.0, -1.0])), // (-∞,∞)
            exposed_field(SFFloat, "intensity", Float(1.0)),        // [0,1]
            exposed_field(SFBool, "on", Bool(true)),
        ],
    },
    // 6.17 ElevationGrid
    NodeInterface {
        name: "ElevationGrid",
        class: NodeClass::GEOMETRY,
        members: &[
            event_in(MFFloat, "set_height"),
            exposed_field(SFNode, "color", Null),
            exposed_field(SFNode, "normal", Null),
            exposed_field(SFNode, "texCoord", Null),
            field(MFFloat, "height", Floats(&[])), // (-∞,∞)
            field(SFBool, "ccw", Bool(true)),
            field(SFBool, "colorPerVertex", Bool(true)),
            field(SFFloat, "creaseAngle", Float(0.0)), // [0,∞]
            field(SFBool, "normalPerVertex", Bool(true)),
            field(SFBool, "solid", Bool(true)),
            field(SFInt32, "xDimension", Int(0)),   // [0,∞)
            field(SFFloat, "xSpacing", Float(1.0)), // (0,∞)
            field(SFInt32, "zDimension", Int(0)),   // [0,∞)
            field(SFFloat, "zSpacing", Float(1.0)), // (0,∞)
        ],
    },
    // 6.18 Extrusion
    NodeInterface {
        name: "Extrusion",
        class: NodeClass::GEOMETRY,
        members: &[
            event_in(MFVec2f, "set_crossSection"),
            event_in(MFRotation, "set_orientation"),
            event_in(MFVec2f, "set_scale"),
            event_in(MFVec3f, "set_spine"),
            field(SFBool, "beginCap", Bool(true)),
            field(SFBool, "ccw", Bool(true)),
            field(SFBool, "convex", Bool(true)),
            field(SFFloat, "creaseAngle", Float(0.0)), // [0,∞)
            field(
                MFVec2f,
                "crossSection",
                Vec2fs(&[
                    [1.0, 1.0],
                    [1.0, -1.0],
                    [-1.0, -1.0],
                    [-1.0, 1.0],
                    [1.0, 1.0],
                ]),
            ), // (-∞,∞)
            field(SFBool, "endCap", Bool(true)),
            field(
                MFRotation,
                "orientation",
                Rotations(&[[0.0, 0.0, 1.0, 0.0]]),
            ), // [-1,1],(-∞,∞)
            field(MFVec2f, "scale", Vec2fs(&[[1.0, 1.0]])), // (0,∞)
            field(SFBool, "solid", Bool(true)),
            field(
                MFVec3f,
                "spine",
                Vec3fs(&[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
            ), // (-∞,∞)
        ],
    },
    // 6.19 Fog
    NodeInterface {
        name: "Fog",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFColor, "color", Color([1.0, 1.0, 1.0])), // [0,1]
            exposed_field(SFString, "fogType", Str("LINEAR")),
            exposed_field(SFFloat, "visibilityRange", Float(0.0)), // [0,∞)
            event_in(SFBool, "set_bind"),
            event_out(SFBool, "isBound"),
        ],
    },
    // 6.20 FontStyle
    NodeInterface {
        name: "FontStyle",
        class: NodeClass::FONT_STYLE,
        members: &[
            field(MFString, "family", Strs(&["SERIF"])),
            field(SFBool, "horizontal", Bool(true)),
            field(MFString, "justify", Strs(&["BEGIN"])),
            field(SFString, "language", Str("")),
            field(SFBool, "leftToRight", Bool(true)),
            field(SFFloat, "size", Float(1.0)),    // (0,∞)
            field(SFFloat, "spacing", Float(1.0)), // [0,∞)
            field(SFString, "style", Str("PLAIN")),
            field(SFBool, "topToBottom", Bool(true)),
        ],
    },
    // 6.21 Group
    NodeInterface {
        name: "Group",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(MFNode, "addChildren"),
            event_in(MFNode, "removeChildren"),
            exposed_field(MFNode, "children", NoNodes),
            field(SFVec3f, "bboxCenter", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            field(SFVec3f, "bboxSize", Vec3f([-1.0, -1.0, -1.0])), // (0,∞) or -1,-1,-1
        ],
    },
    // 6.22 ImageTexture
    NodeInterface {
        name: "ImageTexture",
        class: NodeClass::TEXTURE,
        members: &[
            exposed_field(MFString, "url", Strs(&[])),
            field(SFBool, "repeatS", Bool(true)),
            field(SFBool, "repeatT", Bool(true)),
        ],
    },
    // 6.23 IndexedFaceSet
    NodeInterface {
        name: "IndexedFaceSet",
        class: NodeClass::GEOMETRY,
        members: &[
            event_in(MFInt32, "set_colorIndex"),
            event_in(MFInt32, "set_coordIndex"),
            event_in(MFInt32, "set_normalIndex"),
            event_in(MFInt32, "set_texCoordIndex"),
            exposed_field(SFNode, "color", Null),
            exposed_field(SFNode, "coord", Null),
            exposed_field(SFNode, "normal", Null),
            exposed_field(SFNode, "texCoord", Null),
            field(SFBool, "ccw", Bool(true)),
            field(MFInt32, "colorIndex", Ints(&[])), // [-1,∞)
            field(SFBool, "colorPerVertex", Bool(true)),
            field(SFBool, "convex", Bool(true)),
            field(MFInt32, "coordIndex", Ints(&[])), // [-1,∞)
            field(SFFloat, "creaseAngle", Float(0.0)), // [0,∞)
            field(MFInt32, "normalIndex", Ints(&[])), // [-1,∞)
            field(SFBool, "normalPerVertex", Bool(true)),
            field(SFBool, "solid", Bool(true)),
            field(MFInt32, "texCoordIndex", Ints(&[])), // [-1,∞)
        ],
    },
    // 6.24 IndexedLineSet
    NodeInterface {
        name: "IndexedLineSet",
        class: NodeClass::GEOMETRY,
        members: &[
            event_in(MFInt32, "set_colorIndex"),
            event_in(MFInt32, "set_coordIndex"),
            exposed_field(SFNode, "color", Null),
            exposed_field(SFNode, "coord", Null),
            field(MFInt32, "colorIndex", Ints(&[])), // [-1,∞)
            field(SFBool, "colorPerVertex", Bool(true)),
            field(MFInt32, "coordIndex", Ints(&[])), // [-1,∞)
        ],
    },
    // 6.25 Inline
    NodeInterface {
        name: "Inline",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(MFString, "url", Strs(&[])),
            field(SFVec3f, "bboxCenter", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            field(SFVec3f, "bboxSize", Vec3f([-1.0, -1.0, -1.0])), // (0,∞) or -1,-1,-1
        ],
    },
    // 6.26 LOD
    NodeInterface {
        name: "LOD",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(MFNode, "level", NoNodes),
            field(SFVec3f, "center", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            field(MFFloat, "range", Floats(&[])),             // (0,∞)
        ],
    },
    // 6.27 Material
    NodeInterface {
        name: "Material",
        class: NodeClass::MATERIAL,
        members: &[
            exposed_field(SFFloat, "ambientIntensity", Float(0.2)), // [0,1]
            exposed_field(SFColor, "diffuseColor", Color([0.8, 0.8, 0.8])), // [0,1]
            exposed_field(SFColor, "emissiveColor", Color([0.0, 0.0, 0.0])), // [0,1]
            exposed_field(SFFloat, "shininess", Float(0.2)),        // [0,1]
            exposed_field(SFColor, "specularColor", Color([0.0, 0.0, 0.0])), // [0,1]
            exposed_field(SFFloat, "transparency", Float(0.0)),     // [0,1]
        ],
    },
    // 6.28 MovieTexture
    NodeInterface {
        name: "MovieTexture",
        class: NodeClass::TEXTURE.union(NodeClass::AUDIO_SOURCE),
        members: &[
            exposed_field(SFBool, "loop", Bool(false)),
            exposed_field(SFFloat, "speed", Float(1.0)), // (-∞,∞)
            exposed_field(SFTime, "startTime", Time(0.0)), // (-∞,∞)
            exposed_field(SFTime, "stopTime", Time(0.0)), // (-∞,∞)
            exposed_field(MFString, "url", Strs(&[])),
            field(SFBool, "repeatS", Bool(true)),
            field(SFBool, "repeatT", Bool(true)),
            event_out(SFTime, "duration_changed"),
            event_out(SFBool, "isActive"),
        ],
    },
    // 6.29 NavigationInfo
    NodeInterface {
        name: "NavigationInfo",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFBool, "set_bind"),
            exposed_field(MFFloat, "avatarSize", Floats(&[0.25, 1.6, 0.75])), // [0,∞)
            exposed_field(SFBool, "headlight", Bool(true)),
            exposed_field(SFFloat, "speed", Float(1.0)), // [0,∞)
            exposed_field(MFString, "type", Strs(&["WALK", "ANY"])),
            exposed_field(SFFloat, "visibilityLimit", Float(0.0)), // [0,∞)
            event_out(SFBool, "isBound"),
        ],
    },
    // 6.30 Normal
    NodeInterface {
        name: "Normal",
        class: NodeClass::NORMAL,
        members: &[
            exposed_field(MFVec3f, "vector", Vec3fs(&[])), // (-∞,∞)
        ],
    },
    // 6.31 NormalInterpolator
    NodeInterface {
        name: "NormalInterpolator",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFFloat, "set_fraction"),               // (-∞,∞)
            exposed_field(MFFloat, "key", Floats(&[])),      // (-∞,∞)
            exposed_field(MFVec3f, "keyValue", Vec3fs(&[])), // (-∞,∞)
            event_out(MFVec3f, "value_changed"),
        ],
    },
    // 6.32 OrientationInterpolator
    NodeInterface {
        name: "OrientationInterpolator",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFFloat, "set_fraction"),                     // (-∞,∞)
            exposed_field(MFFloat, "key", Floats(&[])),            // (-∞,∞)
            exposed_field(MFRotation, "keyValue", Rotations(&[])), // [-1,1],(-∞,∞)
            event_out(SFRotation, "value_changed"),
        ],
    },
    // 6.33 PixelTexture
    NodeInterface {
        name: "PixelTexture",
        class: NodeClass::TEXTURE,
        members: &[
            exposed_field(SFImage, "image", EmptyImage), // see 5.5, SFImage
            field(SFBool, "repeatS", Bool(true)),
            field(SFBool, "repeatT", Bool(true)),
        ],
    },
    // 6.34 PlaneSensor
    NodeInterface {
        name: "PlaneSensor",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFBool, "autoOffset", Bool(true)),
            exposed_field(SFBool, "enabled", Bool(true)),
            exposed_field(SFVec2f, "maxPosition", Vec2f([-1.0, -1.0])), // (-∞,∞)
            exposed_field(SFVec2f, "minPosition", Vec2f([0.0, 0.0])),   // (-∞,∞)
            exposed_field(SFVec3f, "offset", Vec3f([0.0, 0.0, 0.0])),   // (-∞,∞)
            event_out(SFBool, "isActive"),
            event_out(SFVec3f, "trackPoint_changed"),
            event_out(SFVec3f, "translation_changed"),
        ],
    },
    // 6.35 PointLight
    NodeInterface {
        name: "PointLight",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFFloat, "ambientIntensity", Float(0.0)), // [0,1]
            exposed_field(SFVec3f, "attenuation", Vec3f([1.0, 0.0, 0.0])), // [0,∞)
            exposed_field(SFColor, "color", Color([1.0, 1.0, 1.0])), // [0,1]
            exposed_field(SFFloat, "intensity", Float(1.0)),        // [0,1]
            exposed_field(SFVec3f, "location", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            exposed_field(SFBool, "on", Bool(true)),
            exposed_field(SFFloat, "radius", Float(100.0)), // [0,∞)
        ],
    },
    // 6.36 PointSet
    NodeInterface {
        name: "PointSet",
        class: NodeClass::GEOMETRY,
        members: &[
            exposed_field(SFNode, "color", Null),
            exposed_field(SFNode, "coord", Null),
        ],
    },
    // 6.37 PositionInterpolator
    NodeInterface {
        name: "PositionInterpolator",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFFloat, "set_fraction"),               // (-∞,∞)
            exposed_field(MFFloat, "key", Floats(&[])),      // (-∞,∞)
            exposed_field(MFVec3f, "keyValue", Vec3fs(&[])), // (-∞,∞)
            event_out(SFVec3f, "value_changed"),
        ],
    },
    // 6.38 ProximitySensor
    NodeInterface {
        name: "ProximitySensor",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFVec3f, "center", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            exposed_field(SFVec3f, "size", Vec3f([0.0, 0.0, 0.0])),   // [0,∞)
            exposed_field(SFBool, "enabled", Bool(true)),
            event_out(SFBool, "isActive"),
            event_out(SFVec3f, "position_changed"),
            event_out(SFRotation, "orientation_changed"),
            event_out(SFTime, "enterTime"),
            event_out(SFTime, "exitTime"),
        ],
    },
    // 6.39 ScalarInterpolator
    NodeInterface {
        name: "ScalarInterpolator",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFFloat, "set_fraction"),               // (-∞,∞)
            exposed_field(MFFloat, "key", Floats(&[])),      // (-∞,∞)
            exposed_field(MFFloat, "keyValue", Floats(&[])), // (-∞,∞)
            event_out(SFFloat, "value_changed"),
        ],
    },
    // 6.40 Script
    NodeInterface {
        name: "Script",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(MFString, "url", Strs(&[])),
            field(SFBool, "directOutput", Bool(false)),
            field(SFBool, "mustEvaluate", Bool(false)),
        ],
    },
    // 6.41 Shape
    NodeInterface {
        name: "Shape",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFNode, "appearance", Null),
            exposed_field(SFNode, "geometry", Null),
        ],
    },
    // 6.42 Sound
    NodeInterface {
        name: "Sound",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFVec3f, "direction", Vec3f([0.0, 0.0, 1.0])), // (-∞,∞)
            exposed_field(SFFloat, "intensity", Float(1.0)),             // [0,1]
            exposed_field(SFVec3f, "location", Vec3f([0.0, 0.0, 0.0])),  // (-∞,∞)
            exposed_field(SFFloat, "maxBack", Float(10.0)),              // [0,∞)
            exposed_field(SFFloat, "maxFront", Float(10.0)),             // [0,∞)
            exposed_field(SFFloat, "minBack", Float(1.0)),               // [0,∞)
            exposed_field(SFFloat, "minFront", Float(1.0)),              // [0,∞)
            exposed_field(SFFloat, "priority", Float(0.0)),              // [0,1]
            exposed_field(SFNode, "source", Null),
            field(SFBool, "spatialize", Bool(true)),
        ],
    },
    // 6.43 Sphere
    NodeInterface {
        name: "Sphere",
        class: NodeClass::GEOMETRY,
        members: &[
            field(SFFloat, "radius", Float(1.0)), // (0,∞)
        ],
    },
    // 6.44 SphereSensor
    NodeInterface {
        name: "SphereSensor",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFBool, "autoOffset", Bool(true)),
            exposed_field(SFBool, "enabled", Bool(true)),
            exposed_field(SFRotation, "offset", Rotation([0.0, 1.0, 0.0, 0.0])), // [-1,1],(-∞,∞)
            event_out(SFBool, "isActive"),
            event_out(SFRotation, "rotation_changed"),
            event_out(SFVec3f, "trackPoint_changed"),
        ],
    },
    // 6.45 SpotLight
    NodeInterface {
        name: "SpotLight",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFFloat, "ambientIntensity", Float(0.0)), // [0,1]
            exposed_field(SFVec3f, "attenuation", Vec3f([1.0, 0.0, 0.0])), // [0,∞)
            exposed_field(SFFloat, "beamWidth", Float(1.570796)),   // (0,π/2]
            exposed_field(SFColor, "color", Color([1.0, 1.0, 1.0])), // [0,1]
            exposed_field(SFFloat, "cutOffAngle", Float(0.785398)), // (0,π/2]
            exposed_field(SFVec3f, "direction", Vec3f([0.0, 0.0, -1.0])), // (-∞,∞)
            exposed_field(SFFloat, "intensity", Float(1.0)),        // [0,1]
            exposed_field(SFVec3f, "location", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            exposed_field(SFBool, "on", Bool(true)),
            exposed_field(SFFloat, "radius", Float(100.0)), // [0,∞)
        ],
    },
    // 6.46 Switch
    NodeInterface {
        name: "Switch",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(MFNode, "choice", NoNodes),
            exposed_field(SFInt32, "whichChoice", Int(-1)), // [-1,∞)
        ],
    },
    // 6.47 Text
    NodeInterface {
        name: "Text",
        class: NodeClass::GEOMETRY,
        members: &[
            exposed_field(MFString, "string", Strs(&[])),
            exposed_field(SFNode, "fontStyle", Null),
            exposed_field(MFFloat, "length", Floats(&[])), // [0,∞)
            exposed_field(SFFloat, "maxExtent", Float(0.0)), // [0,∞)
        ],
    },
    // 6.48 TextureCoordinate
    NodeInterface {
        name: "TextureCoordinate",
        class: NodeClass::TEXTURE_COORDINATE,
        members: &[
            exposed_field(MFVec2f, "point", Vec2fs(&[])), // (-∞,∞)
        ],
    },
    // 6.49 TextureTransform
    NodeInterface {
        name: "TextureTransform",
        class: NodeClass::TEXTURE_TRANSFORM,
        members: &[
            exposed_field(SFVec2f, "center", Vec2f([0.0, 0.0])), // (-∞,∞)
            exposed_field(SFFloat, "rotation", Float(0.0)),      // (-∞,∞)
            exposed_field(SFVec2f, "scale", Vec2f([1.0, 1.0])),  // (-∞,∞)
            exposed_field(SFVec2f, "translation", Vec2f([0.0, 0.0])), // (-∞,∞)
        ],
    },
    // 6.50 TimeSensor
    NodeInterface {
        name: "TimeSensor",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFTime, "cycleInterval", Time(1.0)), // (0,∞)
            exposed_field(SFBool, "enabled", Bool(true)),
            exposed_field(SFBool, "loop", Bool(false)),
            exposed_field(SFTime, "startTime", Time(0.0)), // (-∞,∞)
            exposed_field(SFTime, "stopTime", Time(0.0)),  // (-∞,∞)
            event_out(SFTime, "cycleTime"),
            event_out(SFFloat, "fraction_changed"),
            event_out(SFBool, "isActive"),
            event_out(SFTime, "time"),
        ],
    },
    // 6.51 TouchSensor
    NodeInterface {
        name: "TouchSensor",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFBool, "enabled", Bool(true)),
            event_out(SFVec3f, "hitNormal_changed"),
            event_out(SFVec3f, "hitPoint_changed"),
            event_out(SFVec2f, "hitTexCoord_changed"),
            event_out(SFBool, "isActive"),
            event_out(SFBool, "isOver"),
            event_out(SFTime, "touchTime"),
        ],
    },
    // 6.52 Transform
    NodeInterface {
        name: "Transform",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(MFNode, "addChildren"),
            event_in(MFNode, "removeChildren"),
            exposed_field(SFVec3f, "center", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            exposed_field(MFNode, "children", NoNodes),
            exposed_field(SFRotation, "rotation", Rotation([0.0, 0.0, 1.0, 0.0])), // [-1,1],(-∞,∞)
            exposed_field(SFVec3f, "scale", Vec3f([1.0, 1.0, 1.0])),               // (0,∞)
            exposed_field(
                SFRotation,
                "scaleOrientation",
                Rotation([0.0, 0.0, 1.0, 0.0]),
            ), // [-1,1],(-∞,∞)
            exposed_field(SFVec3f, "translation", Vec3f([0.0, 0.0, 0.0])),         // (-∞,∞)
            field(SFVec3f, "bboxCenter", Vec3f([0.0, 0.0, 0.0])),                  // (-∞,∞)
            field(SFVec3f, "bboxSize", Vec3f([-1.0, -1.0, -1.0])), // (0,∞) or -1,-1,-1
        ],
    },
    // 6.53 Viewpoint
    NodeInterface {
        name: "Viewpoint",
        class: NodeClass::CHILDREN,
        members: &[
            event_in(SFBool, "set_bind"),
            exposed_field(SFFloat, "fieldOfView", Float(0.785398)), // (0,∞)
            exposed_field(SFBool, "jump", Bool(true)),
            exposed_field(SFRotation, "orientation", Rotation([0.0, 0.0, 1.0, 0.0])), // [-1,1],(-∞,∞)
            exposed_field(SFVec3f, "position", Vec3f([0.0, 0.0, 10.0])),              // (-∞,∞)
            field(SFString, "description", Str("")),
            event_out(SFTime, "bindTime"),
            event_out(SFBool, "isBound"),
        ],
    },
    // 6.54 VisibilitySensor
    NodeInterface {
        name: "VisibilitySensor",
        class: NodeClass::CHILDREN,
        members: &[
            exposed_field(SFVec3f, "center", Vec3f([0.0, 0.0, 0.0])), // (-∞,∞)
            exposed_field(SFBool, "enabled", Bool(true)),
            exposed_field(SFVec3f, "size", Vec3f([0.0, 0.0, 0.0])), // [0,∞)
            event_out(SFTime, "enterTime"),
            event_out(SFTime, "exitTime"),
            event_out(SFBool, "isActive"),
        ],
    },
    // 6.55 WorldInfo
    NodeInterface {
        name: "WorldInfo",
        class: NodeClass::CHILDREN,
        members: &[
            field(MFString, "info", Strs(&[])),
            field(SFString, "title", Str("")),
        ],
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    fn node(name: &str) -> &'static NodeInterface {
        builtin(name).unwrap_or_else(|| panic!("{name} is a built-in"))
    }

    #[test]
    fn fifty_four_nodes_in_byte_order() {
        assert_eq!(NODES.len(), 54);
        assert_eq!(NODES[0].name, "Anchor");
        assert_eq!(NODES[53].name, "WorldInfo");
        // `builtin` binary searches, which needs the spec order to be strictly increasing bytes.
        for pair in NODES.windows(2) {
            assert!(
                pair[0].name < pair[1].name,
                "{} before {}",
                pair[0].name,
                pair[1].name
            );
        }
        for (i, n) in NODES.iter().enumerate() {
            assert!(std::ptr::eq(node(n.name), &NODES[i]));
        }
        assert_eq!(
            builtin("group"),
            None,
            "type names are case-sensitive (4.3.1)"
        );
        assert_eq!(builtin("TriangleGrid"), None);
        assert_eq!(builtin(""), None);
    }

    #[test]
    fn member_counts_match_digest() {
        // Digest section 5 counts 312 declarations: 31 eventIn, 158 exposedField, 80 field,
        // 43 eventOut. Those are the real members. nodes.txt has three more lines, the Script
        // box's placeholders `eventIn eventType eventName`, `field fieldType fieldName
        // initialValue` and `eventOut eventType eventName` (32/158/81/44 lines in all); they
        // declare nothing and are not in the table.
        let count = |access| {
            NODES
                .iter()
                .flat_map(|n| n.members)
                .filter(|m| m.access == access)
                .count()
        };
        assert_eq!(count(AccessKind::EventIn), 31);
        assert_eq!(count(AccessKind::ExposedField), 158);
        assert_eq!(count(AccessKind::Field), 80);
        assert_eq!(count(AccessKind::EventOut), 43);
        let names: Vec<_> = node("Script").members.iter().map(|m| m.name).collect();
        assert_eq!(names, ["url", "directOutput", "mustEvaluate"]);
    }

    #[test]
    fn members_are_well_formed() {
        for n in &NODES {
            for (i, m) in n.members.iter().enumerate() {
                // 4.7: names are unique within an interface.
                assert!(
                    n.members[..i].iter().all(|o| o.name != m.name),
                    "{}.{}",
                    n.name,
                    m.name
                );
                // Only members with a value have a default, every one of them has one, and
                // it has the member's type.
                assert_eq!(
                    m.access.has_value(),
                    m.default != DefaultValue::Event,
                    "{}.{}",
                    n.name,
                    m.name
                );
                if let Some(value) = m.default.to_value() {
                    assert_eq!(value.field_type(), m.ty, "{}.{}", n.name, m.name);
                }
            }
        }
    }

    #[test]
    fn spot_check_defaults() {
        use crate::value::FieldValue as V;
        let default = |n: &str, f: &str| node(n).field(f).unwrap().default_value().unwrap();
        assert_eq!(default("ElevationGrid", "xSpacing"), &V::SFFloat(1.0));
        assert_eq!(
            default("NavigationInfo", "type"),
            &V::MFString(vec!["WALK".into(), "ANY".into()])
        );
        assert_eq!(default("Transform", "scale"), &V::SFVec3f([1.0; 3]));
        #[allow(clippy::approx_constant)] // the spec writes 0.785398
        let quarter = 0.785398;
        assert_eq!(default("Viewpoint", "fieldOfView"), &V::SFFloat(quarter));
        assert_eq!(
            default("Extrusion", "crossSection"),
            &V::MFVec2f(vec![
                [1.0, 1.0],
                [1.0, -1.0],
                [-1.0, -1.0],
                [-1.0, 1.0],
                [1.0, 1.0]
            ])
        );
        assert_eq!(
            default("FontStyle", "justify"),
            &V::MFString(vec!["BEGIN".into()])
        );
        assert_eq!(default("Group", "bboxSize"), &V::SFVec3f([-1.0; 3]));
        assert_eq!(
            default("PixelTexture", "image"),
            &V::SFImage(Image::default())
        );
        let viewpoint = node("Viewpoint").field("fieldOfView").unwrap();
        assert_eq!(viewpoint.access, AccessKind::ExposedField);
        assert_eq!(viewpoint.ty, FieldType::SFFloat);
    }

    /// A default as `nodes.txt` writes it, typed as the resolver types a file's values.
    fn typed(ty: FieldType, text: &str) -> Option<crate::value::FieldValue> {
        use crate::value::FieldValue as V;
        match (ty, text.trim()) {
            (_, "") => return None,
            (FieldType::SFNode, "NULL") => return Some(V::SFNode(None)),
            (FieldType::MFNode, "[]") => return Some(V::MFNode(Vec::new())),
            _ => {}
        }
        let source = format!("#VRML V2.0 utf8\nX {{ f {text} }}\n");
        let document = vrml_parser::parse(&source).unwrap();
        let vrml_parser::Statement::Node(n) = &document.statements[0] else {
            panic!("{text}")
        };
        let Some(vrml_parser::BodyElement::Field { value, .. }) = n.node().unwrap().body.first()
        else {
            panic!("{text}")
        };
        Some(crate::typing::type_value(ty, value, 0).unwrap().value)
    }

    /// Collapses whitespace runs, so that a default split over two lines compares equal.
    fn normalise(text: &str) -> String {
        text.split_whitespace().collect::<Vec<_>>().join(" ")
    }

    /// The text before a `#` comment that is not inside a string.
    fn strip_comment(line: &str) -> &str {
        let mut in_string = false;
        for (i, c) in line.char_indices() {
            match c {
                '"' => in_string = !in_string,
                '#' if !in_string => return &line[..i],
                _ => {}
            }
        }
        line
    }

    /// The first whitespace-separated word of `text` and the rest after it, trimmed.
    fn next_word(text: &str) -> (&str, &str) {
        let text = text.trim_start();
        let end = text.find(char::is_whitespace).unwrap_or(text.len());
        (&text[..end], text[end..].trim())
    }

    /// One line of a box as read from nodes.txt: access, type, name, default text.
    type Declaration = (AccessKind, FieldType, String, String);

    /// A small reader for nodes.txt: `Name {`, one member per line (a default may continue on
    /// the next lines until its brackets balance), `}`. In the Script box it stops at the
    /// `# And any number of:` comment, after which come the placeholders.
    fn read_nodes_txt(text: &str) -> Vec<(String, Vec<Declaration>)> {
        let mut nodes = Vec::new();
        let mut current: Option<(String, Vec<Declaration>)> = None;
        let mut placeholders = false;
        let mut open_brackets = 0i32;
        for line in text.lines() {
            let trimmed = line.trim();
            let Some((_, members)) = current.as_mut() else {
                if let Some(name) = trimmed.strip_suffix('{') {
                    current = Some((name.trim().to_string(), Vec::new()));
                    placeholders = false;
                } else {
                    assert!(
                        trimmed.is_empty() || trimmed.starts_with('#'),
                        "stray line {line:?}"
                    );
                }
                continue;
            };
            if trimmed == "}" {
                assert_eq!(open_brackets, 0, "unbalanced default before {line:?}");
                nodes.push(current.take().unwrap());
                continue;
            }
            if trimmed.starts_with("# And any number of") {
                placeholders = true;
            }
            let code = strip_comment(line).trim();
            if placeholders || code.is_empty() {
                continue;
            }
            let brackets = code.matches('[').count() as i32 - code.matches(']').count() as i32;
            if open_brackets > 0 {
                let last: &mut (_, _, _, String) = members.last_mut().unwrap();
                last.3.push(' ');
                last.3.push_str(code);
                open_brackets += brackets;
                continue;
            }
            let (access, rest) = next_word(code);
            let access = AccessKind::from_keyword(access)
                .unwrap_or_else(|| panic!("access kind in {line:?}"));
            let (ty, rest) = next_word(rest);
            let ty = FieldType::from_name(ty).unwrap_or_else(|| panic!("field type in {line:?}"));
            let (name, default) = next_word(rest);
            assert!(!name.is_empty(), "name in {line:?}");
            members.push((access, ty, name.to_string(), default.to_string()));
            open_brackets = brackets;
        }
        assert!(current.is_none(), "unterminated box");
        nodes
    }

    #[test]
    fn table_matches_nodes_txt() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/spec/nodes.txt"
        );
        let Ok(text) = std::fs::read_to_string(path) else {
            println!("skipped: {path} not found");
            return;
        };
        let parsed = read_nodes_txt(&text);
        let names: Vec<_> = parsed.iter().map(|(name, _)| name.as_str()).collect();
        let table: Vec<_> = NODES.iter().map(|n| n.name).collect();
        assert_eq!(names, table, "node names and order");
        for ((name, members), interface) in parsed.iter().zip(&NODES) {
            let expected: Vec<_> = members
                .iter()
                .map(|(a, t, n, d)| (*a, *t, n.as_str(), typed(*t, &normalise(d))))
                .collect();
            let actual: Vec<_> = interface
                .members
                .iter()
                .map(|m| (m.access, m.ty, m.name, m.default.to_value()))
                .collect();
            assert_eq!(actual, expected, "members of {name}");
        }
    }

    #[test]
    fn exposed_field_naming() {
        let transform = node("Transform");
        let translation = transform.member("translation").unwrap();
        assert!(std::ptr::eq(
            transform.event_in("set_translation").unwrap(),
            translation
        ));
        assert!(std::ptr::eq(
            transform.event_out("translation_changed").unwrap(),
            translation
        ));
        assert!(std::ptr::eq(
            transform.event_in("translation").unwrap(),
            translation
        ));
        assert!(std::ptr::eq(
            transform.event_out("translation").unwrap(),
            translation
        ));
        assert!(std::ptr::eq(
            transform.field("translation").unwrap(),
            translation
        ));
        // The event names are not field names, and the prefix/suffix do not swap directions.
        assert_eq!(transform.field("set_translation"), None);
        assert_eq!(transform.member("set_translation"), None);
        assert_eq!(transform.event_out("set_translation"), None);
        assert_eq!(transform.event_in("translation_changed"), None);
        // A plain field is neither routable nor reachable through set_/_changed.
        assert_eq!(transform.event_in("bboxSize"), None);
        assert_eq!(transform.event_in("set_bboxSize"), None);
        assert_eq!(transform.event_out("bboxSize_changed"), None);
        assert_eq!(
            transform.field("bboxSize").unwrap().access,
            AccessKind::Field
        );
        // Plain events: only their exact names, and they are not fields.
        assert_eq!(
            transform.event_in("addChildren").unwrap().ty,
            FieldType::MFNode
        );
        assert_eq!(transform.event_out("addChildren"), None);
        assert_eq!(transform.field("addChildren"), None);
        let interpolator = node("PositionInterpolator");
        assert_eq!(
            interpolator.event_in("set_fraction").unwrap().access,
            AccessKind::EventIn
        );
        assert_eq!(interpolator.event_in("fraction"), None);
        assert_eq!(
            interpolator.event_out("value_changed").unwrap().ty,
            FieldType::SFVec3f
        );
        assert_eq!(interpolator.event_out("value"), None);
        assert_eq!(interpolator.event_in("set_key").unwrap().name, "key");
        assert_eq!(
            interpolator.event_out("keyValue_changed").unwrap().name,
            "keyValue"
        );
        let time_sensor = node("TimeSensor");
        assert_eq!(
            time_sensor.event_out("isActive").unwrap().ty,
            FieldType::SFBool
        );
        assert_eq!(time_sensor.field("isActive"), None);
        // ElevationGrid: eventIn set_height feeds the plain field height.
        let grid = node("ElevationGrid");
        assert_eq!(
            grid.event_in("set_height").unwrap().access,
            AccessKind::EventIn
        );
        assert_eq!(grid.field("height").unwrap().access, AccessKind::Field);
        assert_eq!(grid.event_in("height"), None);
    }

    #[test]
    fn context_checks() {
        let class = |n: &str| node(n).class;
        let allowed = |n: &str, f: &str| allowed_in(n, f).unwrap();
        assert!(fits(class("Box"), allowed("Shape", "geometry")));
        assert!(fits(class("Text"), allowed("Shape", "geometry")));
        assert!(!fits(class("Material"), allowed("Group", "children")));
        assert!(fits(class("Shape"), allowed("Group", "children")));
        assert!(fits(
            class("Transform"),
            allowed("Transform", "addChildren")
        ));
        assert!(fits(class("MovieTexture"), allowed("Sound", "source")));
        assert!(fits(
            class("MovieTexture"),
            allowed("Appearance", "texture")
        ));
        assert!(fits(class("AudioClip"), allowed("Sound", "source")));
        assert!(!fits(class("AudioClip"), allowed("Appearance", "texture")));
        assert!(!fits(class("ImageTexture"), allowed("Sound", "source")));
        assert!(fits(
            class("TextureTransform"),
            allowed("Appearance", "textureTransform")
        ));
        assert!(fits(class("Group"), allowed("Collision", "proxy")));
        assert!(fits(class("Coordinate"), allowed("PointSet", "coord")));
        assert!(!fits(class("Coordinate"), allowed("PointSet", "color")));
        assert!(fits(class("FontStyle"), allowed("Text", "fontStyle")));
        assert!(fits(class("Switch"), allowed("LOD", "level")));
        assert!(!fits(class("Sphere"), allowed("Switch", "choice")));
        assert!(!fits(class("Normal"), allowed("ElevationGrid", "texCoord")));
        // Script's author fields take any node; its own members are not node-valued.
        assert_eq!(allowed_in("Script", "target"), Some(NodeClass::ANY));
        assert!(fits(class("Material"), allowed("Script", "target")));
        assert_eq!(allowed_in("Script", "url"), None);
        // Inline has no node-valued field; value fields and unknown names have no context.
        assert!(node("Inline").members.iter().all(|m| !m.ty.is_node()));
        assert_eq!(allowed_in("Inline", "url"), None);
        assert_eq!(allowed_in("Group", "bboxSize"), None);
        assert_eq!(allowed_in("Group", "nothing"), None);
        assert_eq!(allowed_in("NoSuchNode", "children"), None);
        // `color` is a node only where it is SFNode.
        assert_eq!(allowed_in("DirectionalLight", "color"), None);
        assert_eq!(
            allowed_in("IndexedFaceSet", "color"),
            Some(NodeClass::COLOR)
        );
    }

    #[test]
    fn every_node_valued_member_has_a_context() {
        for n in &NODES {
            for m in n.members {
                let allowed = n.allowed(m.name);
                assert_eq!(allowed.is_some(), m.ty.is_node(), "{}.{}", n.name, m.name);
                assert_ne!(allowed, Some(NodeClass::NONE), "{}.{}", n.name, m.name);
            }
        }
    }

    #[test]
    fn classes_match_digest_section_6() {
        let of = |class| {
            NODES
                .iter()
                .filter(|n| n.class.intersects(class))
                .map(|n| n.name)
                .collect::<Vec<_>>()
        };
        assert_eq!(of(NodeClass::CHILDREN).len(), 32);
        let not_children: Vec<_> = NODES
            .iter()
            .filter(|n| !n.class.intersects(NodeClass::CHILDREN))
            .map(|n| n.name)
            .collect();
        assert_eq!(
            not_children,
            [
                "Appearance",
                "AudioClip",
                "Box",
                "Color",
                "Cone",
                "Coordinate",
                "Cylinder",
                "ElevationGrid",
                "Extrusion",
                "FontStyle",
                "ImageTexture",
                "IndexedFaceSet",
                "IndexedLineSet",
                "Material",
                "MovieTexture",
                "Normal",
                "PixelTexture",
                "PointSet",
                "Sphere",
                "Text",
                "TextureCoordinate",
                "TextureTransform",
            ]
        );
        assert_eq!(
            of(NodeClass::GEOMETRY),
            [
                "Box",
                "Cone",
                "Cylinder",
                "ElevationGrid",
                "Extrusion",
                "IndexedFaceSet",
                "IndexedLineSet",
                "PointSet",
                "Sphere",
                "Text",
            ]
        );
        assert_eq!(
            of(NodeClass::TEXTURE),
            ["ImageTexture", "MovieTexture", "PixelTexture"]
        );
        assert_eq!(of(NodeClass::AUDIO_SOURCE), ["AudioClip", "MovieTexture"]);
        // Every node is in exactly one class, but MovieTexture.
        for n in &NODES {
            let classes = NodeClass::SINGLES
                .iter()
                .filter(|(c, _, _)| n.class.contains(*c));
            let expected = if n.name == "MovieTexture" { 2 } else { 1 };
            assert_eq!(classes.count(), expected, "{}", n.name);
        }
    }

    #[test]
    fn class_sets() {
        let all = NodeClass::SINGLES
            .iter()
            .fold(NodeClass::NONE, |set, (c, _, _)| set.union(*c));
        assert_eq!(all, NodeClass::ANY);
        assert!(NodeClass::NONE.is_empty());
        assert!(!fits(NodeClass::NONE, NodeClass::ANY));
        let movie = node("MovieTexture").class;
        assert_eq!(format!("{movie:?}"), "NodeClass(TEXTURE | AUDIO_SOURCE)");
        assert_eq!(movie.to_string(), "texture node or sound source");
        assert_eq!(NodeClass::ANY.to_string(), "any node");
        assert_eq!(format!("{:?}", NodeClass::NONE), "NodeClass(NONE)");
    }
}

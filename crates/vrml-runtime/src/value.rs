//! Typed field values (clause 5), packed for big arrays: an MFVec3f is one `Vec<[f32; 3]>`.

use crate::scene::NodeId;
use vrml_parser::FieldType;

/// An SFImage (5.5): `width height components` and `width * height` pixels, each one integer
/// with its components packed from the high byte down (hex pixels above `i32::MAX` are read as
/// `u32` bits, ambiguity A6).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Image {
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Components per pixel, 0..=4 (0 only for the empty image `0 0 0`).
    pub components: u32,
    /// Left to right, bottom row first.
    pub pixels: Vec<u32>,
}

/// A value of one of the types X3D adds (ISO/IEC 19775-1 5.3), read only with
/// `Options::allow_x3d`: its numbers in order, as `f64` (which holds every X3D single and
/// double exactly as read, so an SFDouble prints back as written). MFBool holds 1 and 0;
/// MFImage each image's width, height, components and pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct X3dValue {
    /// The X3D type ([`FieldType::is_x3d`]).
    pub ty: FieldType,
    /// Its numbers; a multiple of [`FieldType::x3d_arity`] (exactly that for an SF type).
    pub numbers: Vec<f64>,
}

impl X3dValue {
    /// The value in the classic encoding (ISO/IEC 19776-2 5, the same as VRML97's syntax): an
    /// SF value's numbers, an MF value in brackets with a comma after each element.
    pub fn classic(&self) -> String {
        let mut out = String::new();
        let number = |out: &mut String, v: f64| {
            if self.ty == FieldType::MFBool {
                out.push_str(if v != 0.0 { "TRUE" } else { "FALSE" });
            } else {
                vrml_parser::write::push_f64(out, v);
            }
        };
        if !self.ty.is_mf() {
            for (i, v) in self.numbers.iter().enumerate() {
                if i > 0 {
                    out.push(' ');
                }
                number(&mut out, *v);
            }
            return out;
        }
        out.push('[');
        for (i, element) in self.elements().enumerate() {
            // Commas between tuples and images, as VRML97's printer has them; none between
            // the single numbers of MFDouble or the TRUE and FALSE of MFBool.
            let comma = i > 0 && self.ty.x3d_arity() != 1;
            out.push_str(if comma { ", " } else { " " });
            for (k, v) in element.iter().enumerate() {
                if k > 0 {
                    out.push(' ');
                }
                number(&mut out, *v);
            }
        }
        out.push_str(if self.numbers.is_empty() { "]" } else { " ]" });
        out
    }

    /// The elements of an MF value (the whole value for an SF one): tuples of
    /// [`FieldType::x3d_arity`] numbers, or whole images for MFImage.
    pub fn elements(&self) -> impl Iterator<Item = &[f64]> {
        let mut rest = self.numbers.as_slice();
        let arity = self.ty.x3d_arity();
        std::iter::from_fn(move || {
            if rest.is_empty() {
                return None;
            }
            let n = match arity {
                0 => match rest {
                    [w, h, _, ..] => (3 + (*w as usize) * (*h as usize)).min(rest.len()),
                    _ => rest.len(),
                },
                n => n.min(rest.len()),
            };
            let (element, tail) = rest.split_at(n);
            rest = tail;
            Some(element)
        })
    }
}

/// A typed value of one of the 20 field types, or of an X3D type ([`X3dValue`]).
#[allow(missing_docs)]
#[derive(Clone, Debug, PartialEq)]
pub enum FieldValue {
    SFBool(bool),
    SFColor([f32; 3]),
    SFFloat(f32),
    SFImage(Image),
    SFInt32(i32),
    /// `NULL` is `None`.
    SFNode(Option<NodeId>),
    SFRotation([f32; 4]),
    SFString(String),
    SFTime(f64),
    SFVec2f([f32; 2]),
    SFVec3f([f32; 3]),
    MFColor(Vec<[f32; 3]>),
    MFFloat(Vec<f32>),
    MFInt32(Vec<i32>),
    MFNode(Vec<NodeId>),
    MFRotation(Vec<[f32; 4]>),
    MFString(Vec<String>),
    MFTime(Vec<f64>),
    MFVec2f(Vec<[f32; 2]>),
    MFVec3f(Vec<[f32; 3]>),
    /// A value of an X3D type (`allow_x3d`).
    X3d(X3dValue),
}

impl FieldValue {
    /// The type of this value.
    pub fn field_type(&self) -> FieldType {
        match self {
            FieldValue::SFBool(_) => FieldType::SFBool,
            FieldValue::SFColor(_) => FieldType::SFColor,
            FieldValue::SFFloat(_) => FieldType::SFFloat,
            FieldValue::SFImage(_) => FieldType::SFImage,
            FieldValue::SFInt32(_) => FieldType::SFInt32,
            FieldValue::SFNode(_) => FieldType::SFNode,
            FieldValue::SFRotation(_) => FieldType::SFRotation,
            FieldValue::SFString(_) => FieldType::SFString,
            FieldValue::SFTime(_) => FieldType::SFTime,
            FieldValue::SFVec2f(_) => FieldType::SFVec2f,
            FieldValue::SFVec3f(_) => FieldType::SFVec3f,
            FieldValue::MFColor(_) => FieldType::MFColor,
            FieldValue::MFFloat(_) => FieldType::MFFloat,
            FieldValue::MFInt32(_) => FieldType::MFInt32,
            FieldValue::MFNode(_) => FieldType::MFNode,
            FieldValue::MFRotation(_) => FieldType::MFRotation,
            FieldValue::MFString(_) => FieldType::MFString,
            FieldValue::MFTime(_) => FieldType::MFTime,
            FieldValue::MFVec2f(_) => FieldType::MFVec2f,
            FieldValue::MFVec3f(_) => FieldType::MFVec3f,
            FieldValue::X3d(v) => v.ty,
        }
    }

    /// The initial value of a member of type `ty` that has no default (eventOuts, 5.x table):
    /// FALSE, 0, "", NULL, `0 0 1 0`, -1 for SFTime, empty lists.
    pub fn initial(ty: FieldType) -> FieldValue {
        crate::defaults::initial(ty).clone()
    }

    /// The nodes this value refers to (SFNode, MFNode), in order.
    pub fn nodes(&self) -> &[NodeId] {
        match self {
            FieldValue::SFNode(Some(id)) => std::slice::from_ref(id),
            FieldValue::MFNode(ids) => ids,
            _ => &[],
        }
    }
}

/// Typed access: each `as_*` gives the value when it has that exact type, `None` otherwise, so
/// that a caller states the type it expects once (`node.field("translation")?.as_vec3f()?`).
/// SFColor and SFVec3f are distinct types: `as_vec3f` does not read a colour.
impl FieldValue {
    /// An SFBool.
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            FieldValue::SFBool(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFFloat.
    pub fn as_f32(&self) -> Option<f32> {
        match self {
            FieldValue::SFFloat(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFInt32.
    pub fn as_i32(&self) -> Option<i32> {
        match self {
            FieldValue::SFInt32(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFTime.
    pub fn as_time(&self) -> Option<f64> {
        match self {
            FieldValue::SFTime(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFString.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            FieldValue::SFString(v) => Some(v),
            _ => None,
        }
    }

    /// An SFVec2f.
    pub fn as_vec2f(&self) -> Option<[f32; 2]> {
        match self {
            FieldValue::SFVec2f(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFVec3f.
    pub fn as_vec3f(&self) -> Option<[f32; 3]> {
        match self {
            FieldValue::SFVec3f(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFColor.
    pub fn as_color(&self) -> Option<[f32; 3]> {
        match self {
            FieldValue::SFColor(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFRotation: axis x, y, z and angle in radians.
    pub fn as_rotation(&self) -> Option<[f32; 4]> {
        match self {
            FieldValue::SFRotation(v) => Some(*v),
            _ => None,
        }
    }

    /// An SFImage.
    pub fn as_image(&self) -> Option<&Image> {
        match self {
            FieldValue::SFImage(v) => Some(v),
            _ => None,
        }
    }

    /// An SFNode that is not NULL. (`as_nodes` reads NULL as the empty slice.)
    pub fn as_node(&self) -> Option<NodeId> {
        match self {
            FieldValue::SFNode(v) => *v,
            _ => None,
        }
    }

    /// The nodes of an SFNode (none for NULL, one otherwise) or an MFNode.
    pub fn as_nodes(&self) -> Option<&[NodeId]> {
        match self {
            FieldValue::SFNode(_) | FieldValue::MFNode(_) => Some(self.nodes()),
            _ => None,
        }
    }

    /// An MFFloat.
    pub fn as_f32_slice(&self) -> Option<&[f32]> {
        match self {
            FieldValue::MFFloat(v) => Some(v),
            _ => None,
        }
    }

    /// An MFInt32.
    pub fn as_i32_slice(&self) -> Option<&[i32]> {
        match self {
            FieldValue::MFInt32(v) => Some(v),
            _ => None,
        }
    }

    /// An MFTime.
    pub fn as_time_slice(&self) -> Option<&[f64]> {
        match self {
            FieldValue::MFTime(v) => Some(v),
            _ => None,
        }
    }

    /// An MFString.
    pub fn as_str_slice(&self) -> Option<&[String]> {
        match self {
            FieldValue::MFString(v) => Some(v),
            _ => None,
        }
    }

    /// An MFVec2f.
    pub fn as_vec2f_slice(&self) -> Option<&[[f32; 2]]> {
        match self {
            FieldValue::MFVec2f(v) => Some(v),
            _ => None,
        }
    }

    /// An MFVec3f.
    pub fn as_vec3f_slice(&self) -> Option<&[[f32; 3]]> {
        match self {
            FieldValue::MFVec3f(v) => Some(v),
            _ => None,
        }
    }

    /// An MFColor.
    pub fn as_color_slice(&self) -> Option<&[[f32; 3]]> {
        match self {
            FieldValue::MFColor(v) => Some(v),
            _ => None,
        }
    }

    /// An MFRotation.
    pub fn as_rotation_slice(&self) -> Option<&[[f32; 4]]> {
        match self {
            FieldValue::MFRotation(v) => Some(v),
            _ => None,
        }
    }

    /// Whether every float in the value is finite (VRML has no spelling for NaN or infinity).
    pub fn is_finite(&self) -> bool {
        fn all(v: &[f32]) -> bool {
            v.iter().all(|x| x.is_finite())
        }
        match self {
            FieldValue::SFColor(v) | FieldValue::SFVec3f(v) => all(v),
            FieldValue::SFFloat(v) => v.is_finite(),
            FieldValue::SFRotation(v) => all(v),
            FieldValue::SFTime(v) => v.is_finite(),
            FieldValue::SFVec2f(v) => all(v),
            FieldValue::MFColor(v) | FieldValue::MFVec3f(v) => v.iter().all(|t| all(t)),
            FieldValue::MFFloat(v) => all(v),
            FieldValue::MFRotation(v) => v.iter().all(|t| all(t)),
            FieldValue::MFTime(v) => v.iter().all(|x| x.is_finite()),
            FieldValue::MFVec2f(v) => v.iter().all(|t| all(t)),
            FieldValue::X3d(v) => v.numbers.iter().all(|x| x.is_finite()),
            FieldValue::SFBool(_)
            | FieldValue::SFImage(_)
            | FieldValue::SFInt32(_)
            | FieldValue::SFNode(_)
            | FieldValue::SFString(_)
            | FieldValue::MFInt32(_)
            | FieldValue::MFNode(_)
            | FieldValue::MFString(_) => true,
        }
    }
}

impl Image {
    /// Why this image cannot be written as an SFImage (5.5), if it cannot: at most 4
    /// components, `width * height` pixels, each within its components' bits, and no
    /// components only for the empty image.
    pub fn problem(&self) -> Option<String> {
        let count = u64::from(self.width) * u64::from(self.height);
        if self.components > 4 {
            return Some(format!("{} components (at most 4)", self.components));
        }
        if count != self.pixels.len() as u64 {
            return Some(format!(
                "{} pixels for {} x {}",
                self.pixels.len(),
                self.width,
                self.height
            ));
        }
        if self.components == 0 && count != 0 {
            return Some("0 components for a non-empty image".into());
        }
        let bits = 8 * self.components;
        if bits < 32 && self.pixels.iter().any(|&p| p >> bits != 0) {
            return Some(format!(
                "a pixel with more bits than {} components hold",
                self.components
            ));
        }
        None
    }
}

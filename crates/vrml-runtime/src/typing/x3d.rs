//! Values of the types X3D adds (ISO/IEC 19775-1 5.3; the classic encoding, 19776-2 5, writes
//! them as VRML97 writes its own): read only with `allow_x3d`, with the same number reader as
//! every other type, into [`X3dValue`]'s `f64`s.
//!
//! Errors as for VRML97 types: an SF value needs exactly its count of numbers (1 for SFDouble,
//! 4 for SFColorRGBA, 16 for SFMatrix4d), an MF value a multiple of it; MFBool holds TRUE and
//! FALSE only; each MFImage element is `width height components` and `width * height` pixels.

use super::{TypeError, describe, mf_numbers, mismatch, parse_f64, parse_int, run};
use crate::value::{FieldValue, X3dValue};
use vrml_parser::{FieldType, Value};

/// Read `value` as a value of the X3D type `ty`; warnings as [`super::type_value`]'s. On one
/// thread: X3D values in VRML97 files are small (declarations, not meshes).
pub(super) fn type_x3d(
    ty: FieldType,
    value: &Value<'_>,
    warnings: &mut Vec<(String, vrml_parser::Span)>,
) -> Result<FieldValue, TypeError> {
    let arity = ty.x3d_arity();
    let mut numbers = Vec::new();
    match ty {
        FieldType::MFBool => {
            let bool_of = |v: &Value<'_>| match v {
                Value::Bool(t) => Ok(if t.text == "TRUE" { 1.0 } else { 0.0 }),
                other => Err(TypeError::new(
                    format!("expected TRUE or FALSE, found {}", describe(other)),
                    other.first().span(),
                )),
            };
            match value {
                Value::List(list) => {
                    for item in &list.items {
                        numbers.push(bool_of(item)?);
                    }
                }
                Value::Bool(_) => numbers.push(bool_of(value)?),
                other => return Err(mismatch(ty, other)),
            }
        }
        FieldType::MFImage => {
            // Pixels may be hex (5.5); every number is an integer.
            let int = |s: &[u8]| parse_int(s).map(|(v, _, n)| (v as f64, n));
            mf_numbers(ty, value, 1, &int, &mut |v| numbers.push(v))?;
            let mut rest = numbers.as_slice();
            while let [w, h, c, tail @ ..] = rest {
                let pixels = (*w as usize).saturating_mul(*h as usize);
                if *w < 0.0 || *h < 0.0 || !(0.0..=4.0).contains(c) || tail.len() < pixels {
                    return Err(TypeError::new(
                        format!(
                            "expected {}, found an image of {w} x {h} x {c} with {} pixel(s) left",
                            expected(ty),
                            tail.len()
                        ),
                        value.first().span(),
                    ));
                }
                rest = &tail[pixels..];
            }
            if !rest.is_empty() {
                return Err(TypeError::new(
                    format!(
                        "expected {}, found {} number(s) after the last image",
                        expected(ty),
                        rest.len()
                    ),
                    value.first().span(),
                ));
            }
        }
        _ if !ty.is_mf() => {
            let Value::Numbers(token) = value else {
                return Err(mismatch(ty, value));
            };
            let count = run(ty, token, 1, &parse_f64, &mut |v| numbers.push(v))?;
            if count != arity {
                return Err(TypeError::new(
                    format!("expected {}, found {count}", expected(ty)),
                    token.span(),
                ));
            }
        }
        _ => {
            let (count, bare) = mf_numbers(ty, value, 1, &parse_f64, &mut |v| numbers.push(v))?;
            if count % arity != 0 {
                return Err(TypeError::new(
                    format!("expected {}, found {count}", expected(ty)),
                    value.first().span(),
                ));
            }
            if bare && count > arity {
                warnings.push(super::unbracketed(ty, count / arity, value));
            }
        }
    }
    Ok(FieldValue::X3d(X3dValue { ty, numbers }))
}

/// What a value of the X3D type `ty` looks like, for "expected …" messages.
pub(super) fn expected(ty: FieldType) -> &'static str {
    use FieldType as T;
    match ty {
        T::SFDouble => "SFDouble (a number)",
        T::MFDouble => "MFDouble (numbers)",
        T::SFColorRGBA => "SFColorRGBA (4 numbers)",
        T::MFColorRGBA => "MFColorRGBA (a multiple of 4 numbers)",
        T::SFVec2d => "SFVec2d (2 numbers)",
        T::MFVec2d => "MFVec2d (a multiple of 2 numbers)",
        T::SFVec3d => "SFVec3d (3 numbers)",
        T::MFVec3d => "MFVec3d (a multiple of 3 numbers)",
        T::SFVec4f => "SFVec4f (4 numbers)",
        T::MFVec4f => "MFVec4f (a multiple of 4 numbers)",
        T::SFVec4d => "SFVec4d (4 numbers)",
        T::MFVec4d => "MFVec4d (a multiple of 4 numbers)",
        T::SFMatrix3f => "SFMatrix3f (9 numbers)",
        T::MFMatrix3f => "MFMatrix3f (a multiple of 9 numbers)",
        T::SFMatrix3d => "SFMatrix3d (9 numbers)",
        T::MFMatrix3d => "MFMatrix3d (a multiple of 9 numbers)",
        T::SFMatrix4f => "SFMatrix4f (16 numbers)",
        T::MFMatrix4f => "MFMatrix4f (a multiple of 16 numbers)",
        T::SFMatrix4d => "SFMatrix4d (16 numbers)",
        T::MFMatrix4d => "MFMatrix4d (a multiple of 16 numbers)",
        T::MFBool => "MFBool (TRUE or FALSE values)",
        T::MFImage => "MFImage (images: width, height, components, then pixels)",
        _ => "a value",
    }
}

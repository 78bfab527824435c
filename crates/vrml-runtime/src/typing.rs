//! Typing syntax values into field values (clause 5, A.4).
//!
//! The parser keeps a field value as the atoms it is written with ([`Value`]); once the resolver
//! knows a field's type, [`type_value`] reads those atoms as one of the 18 types that are not
//! node-valued (SFNode and MFNode hold node statements, which only the resolver can bind).
//!
//! A run of numbers is converted in one pass straight into the packed vector of its type
//! (`Vec<[f32; 3]>` for MFVec3f, `Vec<i32>` for MFInt32): capacity is reserved once from a count
//! in a sample of the run, no number allocates, and spans are computed only on the error path.
//! Every float is the `f32` nearest to its decimal text, which is what "parse to f64, store
//! f32" (digest 1.5) aims at, without its double rounding: short decimals (at most 7 digits, no
//! exponent: nearly every coordinate in real files) take an exact fast path, and everything else
//! goes to `fast-float2`, whose `f32` parse is correctly rounded too.
//!
//! Hard errors and warnings, decided per case:
//! * Errors: a wrong count of numbers (`SFVec3f` needs exactly 3, `MFVec3f` a multiple of 3); a
//!   float where an integer is required (A.4: "a float is never valid where an int32 is
//!   expected"); a hex number where a float is required (A.4's `float` has no hex); a number
//!   out of range of its type (`1e400`, or `1e39` for an `f32` type, or a decimal int32 beyond
//!   32 bits); `NULL`, TRUE/FALSE, strings, bare words or nodes where numbers are required; a
//!   list where an SF value is required; SFImage pixels that do not fit its component count.
//! * Warnings: several MF elements without brackets (`point 1 2 3 4 5 6`; 5.1 allows omitting
//!   them only for one element), and backslash escapes other than `\"` and `\\` in strings
//!   (5.9, ambiguity A7: the backslash is dropped and the next character kept).
//! * Hex int32 above `i32::MAX` (`0xFFFFFFFF`) is read as `u32` bits (ambiguity A6), so it is
//!   `-1` in SFInt32/MFInt32; decimal int32 must fit `i32`. SFImage pixels are "read as a single
//!   unsigned number" (5.5), so a pixel may be any int32 token or a decimal up to `u32::MAX`.
//! * Underflow is not an error: `1e-50` is `0` in an `f32` type. `-0` keeps its sign bit.

use vrml_parser::numbers::{self, Numbers, number_end};
use vrml_parser::{FieldType, NodeStatement, Span, Token, Value};

mod x3d;

use crate::value::{FieldValue, Image};

/// A typed value with the lenient readings it took: one `(message, span)` per warning.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Typed {
    /// The value.
    pub(crate) value: FieldValue,
    /// Warnings about the value, each with the bytes it is about (see the module docs).
    pub(crate) warnings: Vec<(String, Span)>,
}

/// A value that is not of the expected type. The message is one line saying what was expected
/// and what was found; the span points at the offending number when one number is bad, and at
/// the value's first token when the count or the kind of value is wrong.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub(crate) struct TypeError {
    /// What was expected and what was found.
    pub(crate) message: String,
    /// The bytes it is about, in the source the value was parsed from.
    pub(crate) span: Span,
}

impl TypeError {
    fn new(message: String, span: Span) -> TypeError {
        TypeError { message, span }
    }
}

/// Read `value` as a value of type `ty` (clause 5). Every type but SFNode and MFNode, which are
/// an error here (the resolver binds node statements itself).
///
/// This is also the function to benchmark: a `Value::Numbers(Token { pre: "", text, offset: 0 })`
/// over a large run types it without parsing a document.
///
/// `threads` is [`Options::threads`](crate::Options::threads): a big array may be converted on
/// two threads unless it is 1.
pub(crate) fn type_value(
    ty: FieldType,
    value: &Value<'_>,
    threads: usize,
) -> Result<Typed, TypeError> {
    use FieldType as T;
    let mut warnings = Vec::new();
    let value = match ty {
        T::SFBool => FieldValue::SFBool(sf_bool(value)?),
        T::SFColor => FieldValue::SFColor(sf_numbers(ty, value, parse_f32)?),
        T::SFFloat => {
            let [v] = sf_numbers(ty, value, parse_f32)?;
            FieldValue::SFFloat(v)
        }
        T::SFImage => FieldValue::SFImage(sf_image(value)?),
        T::SFInt32 => {
            let [v] = sf_numbers(ty, value, parse_i32)?;
            FieldValue::SFInt32(v)
        }
        T::SFRotation => FieldValue::SFRotation(sf_numbers(ty, value, parse_f32)?),
        T::SFString => FieldValue::SFString(sf_string(value, &mut warnings)?),
        T::SFTime => {
            let [v] = sf_numbers(ty, value, parse_f64)?;
            FieldValue::SFTime(v)
        }
        T::SFVec2f => FieldValue::SFVec2f(sf_numbers(ty, value, parse_f32)?),
        T::SFVec3f => FieldValue::SFVec3f(sf_numbers(ty, value, parse_f32)?),
        T::MFColor => FieldValue::MFColor(mf_tuples(ty, value, threads, &mut warnings)?),
        T::MFFloat => {
            FieldValue::MFFloat(mf_scalars(ty, value, threads, parse_f32, &mut warnings)?)
        }
        T::MFInt32 => {
            FieldValue::MFInt32(mf_scalars(ty, value, threads, parse_i32, &mut warnings)?)
        }
        T::MFRotation => FieldValue::MFRotation(mf_tuples(ty, value, threads, &mut warnings)?),
        T::MFString => FieldValue::MFString(mf_strings(value, &mut warnings)?),
        T::MFTime => FieldValue::MFTime(mf_scalars(ty, value, threads, parse_f64, &mut warnings)?),
        T::MFVec2f => FieldValue::MFVec2f(mf_tuples(ty, value, threads, &mut warnings)?),
        T::MFVec3f => FieldValue::MFVec3f(mf_tuples(ty, value, threads, &mut warnings)?),
        T::SFNode | T::MFNode => {
            return Err(TypeError::new(
                format!("{ty} values are node statements, which the resolver binds"),
                value.first().span(),
            ));
        }
        // The types X3D adds (read only with `allow_x3d`, which the resolver checks).
        _ => x3d::type_x3d(ty, value, &mut warnings)?,
    };
    Ok(Typed { value, warnings })
}

// ---------------------------------------------------------------------------------------------
// SF values

/// TRUE or FALSE, upper case only (5.2, digest 1.7).
fn sf_bool(value: &Value<'_>) -> Result<bool, TypeError> {
    match value {
        Value::Bool(t) if t.text == "TRUE" => Ok(true),
        Value::Bool(t) if t.text == "FALSE" => Ok(false),
        other => Err(mismatch(FieldType::SFBool, other)),
    }
}

/// Exactly `N` numbers in one run: SFVec3f, SFColor, SFRotation, SFFloat, SFTime, SFInt32.
fn sf_numbers<T: Copy + Default + Send, const N: usize>(
    ty: FieldType,
    value: &Value<'_>,
    parse: impl Fn(&[u8]) -> Option<(T, usize)> + Sync,
) -> Result<[T; N], TypeError> {
    let Value::Numbers(token) = value else {
        return Err(mismatch(ty, value));
    };
    let mut out = [T::default(); N];
    let mut k = 0;
    // A few numbers: never worth a thread.
    let count = run(ty, token, 1, &parse, &mut |v| {
        if let Some(slot) = out.get_mut(k) {
            *slot = v;
        }
        k += 1;
    })?;
    if count != N {
        return Err(TypeError::new(
            format!("expected {}, found {count}", expected(ty)),
            token.span(),
        ));
    }
    Ok(out)
}

/// One string, unescaped (5.9).
fn sf_string(value: &Value<'_>, warnings: &mut Vec<(String, Span)>) -> Result<String, TypeError> {
    match value {
        Value::String(token) => Ok(string(token, warnings)),
        other => Err(mismatch(FieldType::SFString, other)),
    }
}

/// `width height components` and then exactly `width * height` pixels (5.5).
fn sf_image(value: &Value<'_>) -> Result<Image, TypeError> {
    const TY: FieldType = FieldType::SFImage;
    let Value::Numbers(token) = value else {
        return Err(mismatch(TY, value));
    };
    let span = |at: usize, text: &str| Span::new(token.offset + at, token.offset + at + text.len());
    let mut numbers = Numbers::new(token.text);
    let mut header = [0u32; 3];
    let mut component_span = token.span();
    for (k, (slot, what)) in header
        .iter_mut()
        .zip(["width", "height", "components"])
        .enumerate()
    {
        let Some((at, text)) = numbers.next() else {
            return Err(TypeError::new(
                format!("expected {}, found {k}", expected(TY)),
                token.span(),
            ));
        };
        let v = match parse_whole(text, parse_i32) {
            Some(v) => v,
            None => return Err(bad_number(TY, token, at)),
        };
        let bad = if k == 2 { !(0..=4).contains(&v) } else { v < 0 };
        if bad {
            let range = if k == 2 { "0 to 4" } else { "at least 0" };
            return Err(TypeError::new(
                format!("SFImage {what} must be {range}, found `{}`", shorten(text)),
                span(at, text),
            ));
        }
        *slot = v.unsigned_abs();
        component_span = span(at, text);
    }
    let [width, height, components] = header;
    let wanted = u64::from(width) * u64::from(height);
    if components == 0 && wanted > 0 {
        return Err(TypeError::new(
            format!("a {width}×{height} SFImage needs 1 to 4 components, found `0`"),
            component_span,
        ));
    }
    // 5.5: each pixel packs `components` bytes, high byte first.
    let max = match components {
        0 => 0,
        1 => 0xFF,
        2 => 0xFFFF,
        3 => 0xFF_FFFF,
        _ => u32::MAX,
    };
    // Never trust `width * height` for the allocation: a pixel takes at least two bytes of text.
    let capacity = wanted.min(token.text.len() as u64 / 2 + 1);
    let mut pixels = Vec::with_capacity(usize::try_from(capacity).unwrap_or(0));
    let mut found: u64 = 0;
    for (at, text) in numbers {
        let Some(pixel) = parse_whole(text, parse_pixel) else {
            return Err(bad_number(TY, token, at));
        };
        if pixel > max {
            let plural = if components == 1 { "" } else { "s" };
            return Err(TypeError::new(
                format!(
                    "pixel `{}` does not fit in {components} component{plural} (0 to {max:#X})",
                    shorten(text)
                ),
                span(at, text),
            ));
        }
        if found < wanted {
            pixels.push(pixel);
        }
        found += 1;
    }
    if found != wanted {
        return Err(TypeError::new(
            format!("expected SFImage of {width}×{height} = {wanted} pixels, found {found}"),
            token.span(),
        ));
    }
    Ok(Image {
        width,
        height,
        components,
        pixels,
    })
}

// ---------------------------------------------------------------------------------------------
// MF values

/// MFFloat, MFTime, MFInt32: one number per element.
fn mf_scalars<T: Send>(
    ty: FieldType,
    value: &Value<'_>,
    threads: usize,
    parse: impl Fn(&[u8]) -> Option<(T, usize)> + Sync,
    warnings: &mut Vec<(String, Span)>,
) -> Result<Vec<T>, TypeError> {
    let mut out = Vec::with_capacity(estimate(value));
    let (count, bare) = mf_numbers(ty, value, threads, &parse, &mut |v| out.push(v))?;
    if bare && count > 1 {
        warnings.push(unbracketed(ty, count, value));
    }
    Ok(out)
}

/// MFVec2f, MFVec3f, MFColor, MFRotation: `N` floats per element.
fn mf_tuples<const N: usize>(
    ty: FieldType,
    value: &Value<'_>,
    threads: usize,
    warnings: &mut Vec<(String, Span)>,
) -> Result<Vec<[f32; N]>, TypeError> {
    let mut out = Vec::with_capacity(estimate(value) / N + 1);
    let mut tuple = [0.0f32; N];
    let mut k = 0;
    let (count, bare) = mf_numbers(ty, value, threads, &parse_f32, &mut |v| {
        if let Some(slot) = tuple.get_mut(k) {
            *slot = v;
        }
        k += 1;
        if k == N {
            out.push(tuple);
            k = 0;
        }
    })?;
    if count % N != 0 {
        return Err(TypeError::new(
            format!("expected {}, found {count}", expected(ty)),
            value.first().span(),
        ));
    }
    if bare && count > N {
        warnings.push(unbracketed(ty, count / N, value));
    }
    Ok(out)
}

/// Feed every number of an MF value to `push`: a bare run (5.1: one element may omit the
/// brackets) or the runs of a list. Returns the count and whether the value was bare.
#[inline(always)]
fn mf_numbers<T: Send>(
    ty: FieldType,
    value: &Value<'_>,
    threads: usize,
    parse: &(impl Fn(&[u8]) -> Option<(T, usize)> + Sync),
    push: &mut impl FnMut(T),
) -> Result<(usize, bool), TypeError> {
    match value {
        Value::Numbers(token) => Ok((run(ty, token, threads, parse, push)?, true)),
        Value::List(list) => {
            let mut count = 0;
            for item in &list.items {
                match item {
                    Value::Numbers(token) => count += run(ty, token, threads, parse, push)?,
                    other => {
                        return Err(TypeError::new(
                            format!("expected a number, found {}", describe(other)),
                            other.first().span(),
                        ));
                    }
                }
            }
            Ok((count, false))
        }
        other => Err(mismatch(ty, other)),
    }
}

/// One string without brackets, or a list of strings.
fn mf_strings(
    value: &Value<'_>,
    warnings: &mut Vec<(String, Span)>,
) -> Result<Vec<String>, TypeError> {
    match value {
        Value::String(token) => Ok(vec![string(token, warnings)]),
        Value::List(list) => list
            .items
            .iter()
            .map(|item| match item {
                Value::String(token) => Ok(string(token, warnings)),
                other => Err(TypeError::new(
                    format!("expected a string, found {}", describe(other)),
                    other.first().span(),
                )),
            })
            .collect(),
        other => Err(mismatch(FieldType::MFString, other)),
    }
}

/// The warning for several MF elements without brackets (5.1 allows one).
fn unbracketed(ty: FieldType, elements: usize, value: &Value<'_>) -> (String, Span) {
    (
        format!(
            "{elements} {ty} values without brackets: only a single value may omit `[ ]` (5.1)"
        ),
        value.first().span(),
    )
}

// ---------------------------------------------------------------------------------------------
// Strings

/// The text of a string token, unescaped, with one warning for its undefined escapes (5.9:
/// only `\"` and `\\` are defined; ambiguity A7: keep the next character).
fn string(token: &Token<'_>, warnings: &mut Vec<(String, Span)>) -> String {
    if token.text.as_bytes().contains(&b'\\') {
        let mut first = None;
        let mut more = 0usize;
        let mut chars = token.text.char_indices();
        while let Some((i, c)) = chars.next() {
            if c != '\\' {
                continue;
            }
            if let Some((j, next)) = chars.next()
                && next != '"'
                && next != '\\'
            {
                if first.is_none() {
                    first = Some((i, j + next.len_utf8(), next));
                } else {
                    more += 1;
                }
            }
        }
        if let Some((start, end, next)) = first {
            let also = if more > 0 {
                format!(" (and {more} more)")
            } else {
                String::new()
            };
            let shown = next.escape_debug();
            warnings.push((
                format!(
                    "undefined escape `\\{shown}` in a string{also}: read as `{shown}` (5.9, A7)"
                ),
                Span::new(token.offset + start, token.offset + end),
            ));
        }
    }
    vrml_parser::write::unquote(token.text)
}

// ---------------------------------------------------------------------------------------------
// Number runs: the hot path

/// The numbers of a token through the parser's number-run reader ([`numbers::read`]), with
/// the error described. A big run (a coordinate array) is converted in two halves on two
/// threads when `threads` allows it (see [`split_point`]): conversion is the cost of a big
/// file, and it splits cleanly at a line break.
#[inline(always)]
fn run<T: Send>(
    ty: FieldType,
    token: &Token<'_>,
    threads: usize,
    parse: &(impl Fn(&[u8]) -> Option<(T, usize)> + Sync),
    push: &mut impl FnMut(T),
) -> Result<usize, TypeError> {
    let bytes = token.text.as_bytes();
    let error = |at| bad_number(ty, token, at);
    let Some(mid) = split_point(bytes, threads) else {
        return numbers::read(bytes, parse, push).map_err(error);
    };
    // The second half is converted on another thread into a vector while this one converts
    // the first half straight into the value; then the second half follows.
    let (first, second) = bytes.split_at(mid);
    let (a, b) = std::thread::scope(|s| {
        let later = crate::workers::spawn(s, "wrl-typing", || {
            let mut values = Vec::with_capacity(second.len() / 4);
            numbers::read(second, parse, |v| values.push(v)).map(|_| values)
        });
        let a = numbers::read(first, parse, &mut *push);
        (a, later.map(|later| later.join()))
    });
    let count = a.map_err(error)?;
    let b = match b {
        Some(Ok(b)) => b,
        // No thread could be made (the system refused one): convert the half here.
        None => {
            let mut values = Vec::new();
            numbers::read(second, parse, |v| values.push(v)).map(|_| values)
        }
        // The conversion of a half panicked: a bug of this crate, not of the file. It becomes
        // an error that says so, never a value with numbers missing.
        Some(Err(_)) => {
            return Err(TypeError::new(
                format!(
                    "internal error: the thread converting the second half of this {} value panicked (a bug of vrml-runtime, not of the file)",
                    ty.name()
                ),
                token.span(),
            ));
        }
    };
    let b = b.map_err(|at| error(mid + at))?;
    let total = count + b.len();
    b.into_iter().for_each(push);
    Ok(total)
}

/// Below this many bytes a run is converted on one thread.
const PARALLEL_MIN: usize = 1 << 20;

/// Where to split a big run for two threads ([`numbers::cut_near`] its middle). `None` for
/// small runs, `threads == 1`, one core when `threads == 0` (automatic), or no good place.
fn split_point(bytes: &[u8], threads: usize) -> Option<usize> {
    if bytes.len() < PARALLEL_MIN || crate::workers::threads(threads) < 2 {
        return None;
    }
    numbers::cut_near(bytes, bytes.len() / 2)
}

/// An `f32` (A.4 `float`), correctly rounded; `None` when it is out of range. fast-float2 also
/// reads `inf` and `nan`, which VRML does not have: they are not finite, so they are refused too.
#[inline(always)]
fn parse_f32(s: &[u8]) -> Option<(f32, usize)> {
    if let Some(short) = parse_short_f32(s) {
        return Some(short);
    }
    match fast_float2::parse_partial::<f32, _>(s) {
        Ok((v, n)) if v.is_finite() => Some((v, n)),
        _ => None,
    }
}

/// Powers of ten that are exact in `f32` (5^k fits 24 bits up to k = 10).
const POW10_F32: [f32; 8] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7];

/// The common case of real files, `-9.975` or `12`: at most 7 digits and no exponent. The
/// digits make an integer below 2^24 and the scale a power of ten of at most 10^7, both exact in
/// `f32`, so one IEEE division gives the correctly rounded result (Clinger's fast path), the same
/// value fast-float2 gives, with less work per number. `None` sends anything else there.
#[inline(always)]
fn parse_short_f32(s: &[u8]) -> Option<(f32, usize)> {
    let (negative, mut i) = match s.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let mut m: u32 = 0;
    let int_start = i;
    while let Some(&b) = s.get(i) {
        let d = b.wrapping_sub(b'0');
        if d > 9 {
            break;
        }
        m = m * 10 + u32::from(d);
        i += 1;
        // Leave long numbers to fast-float2 early, before `m` could overflow.
        if i - int_start > 7 {
            return None;
        }
    }
    let mut digits = i - int_start;
    let mut scale = 0;
    if s.get(i) == Some(&b'.') {
        i += 1;
        let frac_start = i;
        while let Some(&b) = s.get(i) {
            let d = b.wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            m = m * 10 + u32::from(d);
            i += 1;
            if digits + (i - frac_start) > 7 {
                return None;
            }
        }
        scale = i - frac_start;
        digits += scale;
    }
    if digits == 0 || matches!(s.get(i), Some(b'e' | b'E')) {
        return None;
    }
    let v = m as f32 / *POW10_F32.get(scale)?;
    Some((if negative { -v } else { v }, i))
}

/// An `f64` (A.4 `double`, SFTime).
#[inline(always)]
fn parse_f64(s: &[u8]) -> Option<(f64, usize)> {
    match fast_float2::parse_partial::<f64, _>(s) {
        Ok((v, n)) if v.is_finite() => Some((v, n)),
        _ => None,
    }
}

/// Larger than any 32-bit magnitude; accumulation saturates here so long digit runs cannot
/// overflow.
const INT_CAP: u64 = 1 << 33;

/// An A.4 `int32` token's value: `[+-]?(digits|0[xX]hex)`, its magnitude saturated at
/// [`INT_CAP`], whether it was hex, and its length. Leading zeros are decimal (digest 1.5).
#[inline(always)]
fn parse_int(s: &[u8]) -> Option<(i64, bool, usize)> {
    let (negative, mut i) = match s.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let hex = s.get(i) == Some(&b'0') && matches!(s.get(i + 1), Some(b'x' | b'X'));
    let mut v: u64 = 0;
    let digits_start;
    if hex {
        i += 2;
        digits_start = i;
        while let Some(&b) = s.get(i) {
            let d = match b {
                b'0'..=b'9' => b - b'0',
                b'a'..=b'f' => b - b'a' + 10,
                b'A'..=b'F' => b - b'A' + 10,
                _ => break,
            };
            v = ((v << 4) | u64::from(d)).min(INT_CAP);
            i += 1;
        }
    } else {
        digits_start = i;
        while let Some(&b) = s.get(i) {
            let d = b.wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            v = (v * 10 + u64::from(d)).min(INT_CAP);
            i += 1;
        }
    }
    if i == digits_start {
        return None;
    }
    // v <= INT_CAP, so it fits i64 and so does its negation.
    let v = v as i64;
    Some((if negative { -v } else { v }, hex, i))
}

/// An SFInt32/MFInt32 number: decimal within `i32`, or hex up to `0xFFFFFFFF` read as `u32`
/// bits (ambiguity A6: `0xFFFFFFFF` is `-1`); `-0x80000000` is the most negative hex.
#[inline(always)]
fn parse_i32(s: &[u8]) -> Option<(i32, usize)> {
    let (v, hex, n) = parse_int(s)?;
    let v = if hex && v > i64::from(i32::MAX) {
        u32::try_from(v).ok()? as i32
    } else {
        i32::try_from(v).ok()?
    };
    Some((v, n))
}

/// An SFImage pixel, "read as a single unsigned number" (5.5): a negative int32 is its `u32`
/// bits, and hex or decimal up to `u32::MAX` is taken as it is.
fn parse_pixel(s: &[u8]) -> Option<(u32, usize)> {
    let (v, _, n) = parse_int(s)?;
    let v = if v < 0 {
        i32::try_from(v).ok()? as u32
    } else {
        u32::try_from(v).ok()?
    };
    Some((v, n))
}

/// `text` read whole by `parse`.
fn parse_whole<T>(text: &str, parse: impl Fn(&[u8]) -> Option<(T, usize)> + Sync) -> Option<T> {
    parse(text.as_bytes())
        .filter(|&(_, n)| n == text.len())
        .map(|(v, _)| v)
}

/// An upper bound of the numbers in a value ([`numbers::count_bound`] of each run), to reserve
/// capacity once.
fn estimate(value: &Value<'_>) -> usize {
    match value {
        Value::Numbers(token) => numbers::count_bound(token.text.as_bytes()),
        Value::List(list) => list
            .items
            .iter()
            .map(|item| match item {
                Value::Numbers(token) => numbers::count_bound(token.text.as_bytes()),
                _ => 0,
            })
            .sum(),
        _ => 0,
    }
}

// ---------------------------------------------------------------------------------------------
// Messages

/// What a value of type `ty` looks like, for "expected …" messages.
fn expected(ty: FieldType) -> &'static str {
    use FieldType as T;
    match ty {
        T::SFBool => "SFBool (TRUE or FALSE)",
        T::SFColor => "SFColor (3 numbers)",
        T::SFFloat => "SFFloat (a number)",
        T::SFImage => "SFImage (width, height, components, then pixels)",
        T::SFInt32 => "SFInt32 (an integer)",
        T::SFNode => "SFNode (a node or NULL)",
        T::SFRotation => "SFRotation (4 numbers)",
        T::SFString => "SFString (a string)",
        T::SFTime => "SFTime (a number)",
        T::SFVec2f => "SFVec2f (2 numbers)",
        T::SFVec3f => "SFVec3f (3 numbers)",
        T::MFColor => "MFColor (a multiple of 3 numbers)",
        T::MFFloat => "MFFloat (numbers)",
        T::MFInt32 => "MFInt32 (integers)",
        T::MFNode => "MFNode (nodes)",
        T::MFRotation => "MFRotation (a multiple of 4 numbers)",
        T::MFString => "MFString (strings)",
        T::MFTime => "MFTime (numbers)",
        T::MFVec2f => "MFVec2f (a multiple of 2 numbers)",
        T::MFVec3f => "MFVec3f (a multiple of 3 numbers)",
        _ => x3d::expected(ty),
    }
}

/// "expected T (…), found X" at the value's first token.
fn mismatch(ty: FieldType, value: &Value<'_>) -> TypeError {
    TypeError::new(
        format!("expected {}, found {}", expected(ty), describe(value)),
        value.first().span(),
    )
}

/// What a value is, for "found …" messages.
fn describe(value: &Value<'_>) -> String {
    match value {
        Value::Numbers(token) => {
            let mut numbers = Numbers::new(token.text);
            match (numbers.next(), numbers.next()) {
                (Some((_, text)), None) => format!("`{}`", shorten(text)),
                _ => format!("{} numbers", Numbers::new(token.text).count()),
            }
        }
        Value::String(_) => "a string".to_string(),
        Value::Bool(t) | Value::Null(t) | Value::Word(t) => format!("`{}`", shorten(t.text)),
        Value::Node(statement) => match &**statement {
            NodeStatement::Use { name, .. } => format!("`USE {}`", shorten(name.text)),
            NodeStatement::Node(node) | NodeStatement::Def { node, .. } => {
                format!("a `{}` node", shorten(node.type_name()))
            }
        },
        Value::List(_) => "a list".to_string(),
    }
}

/// The error for the number at `at` in `token`, which the hot loop refused. Decides why, from
/// its text, only now.
#[cold]
#[inline(never)]
fn bad_number(ty: FieldType, token: &Token<'_>, at: usize) -> TypeError {
    let bytes = token.text.as_bytes();
    let end = number_end(bytes, at.min(bytes.len()));
    let text = token.text.get(at..end).unwrap_or("");
    let span = Span::new(token.offset + at, token.offset + end);
    let shown = shorten(text);
    let is_int = parse_whole(text, |s| parse_int(s).map(|(v, _, n)| (v, n))).is_some();
    let is_float = text.bytes().any(|b| b.is_ascii_digit())
        && fast_float2::parse_partial::<f64, _>(text).is_ok_and(|(_, n)| n == text.len());
    let integer = matches!(
        ty,
        FieldType::SFInt32 | FieldType::MFInt32 | FieldType::SFImage
    );
    let message = if integer {
        if is_int {
            format!("number `{shown}` is out of range for {ty}")
        } else if is_float {
            match ty {
                FieldType::SFImage => format!("expected an integer in SFImage, found `{shown}`"),
                _ => format!("expected {}, found `{shown}`", expected(ty)),
            }
        } else {
            format!("expected a number, found `{shown}`")
        }
    } else if is_float {
        // It reads as a float, so the hot loop refused it for not being finite in `ty`.
        format!("number `{shown}` is out of range for {ty}")
    } else if is_int {
        format!(
            "expected {}, found `{shown}` (hex is only for integers, A.4)",
            expected(ty)
        )
    } else {
        format!("expected a number, found `{shown}`")
    };
    TypeError::new(message, span)
}

/// At most 40 characters of `s`, for messages.
fn shorten(s: &str) -> &str {
    match s.char_indices().nth(40) {
        Some((i, _)) => &s[..i],
        None => s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use vrml_parser::{BodyElement, Statement};

    const PREFIX: &str = "#VRML V2.0 utf8\nX { f ";

    /// Parse `X { f <text> }` and call `f` with the field value.
    fn with_value<R>(text: &str, f: impl FnOnce(&Value<'_>) -> R) -> R {
        let source = format!("{PREFIX}{text} }}\n");
        let document = vrml_parser::parse(&source).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        let Some(Statement::Node(NodeStatement::Node(node))) = document.statements.first() else {
            panic!("{text:?}: no node");
        };
        let Some(BodyElement::Field { value, .. }) = node.body.first() else {
            panic!("{text:?}: no field");
        };
        f(value)
    }

    fn typed(ty: FieldType, text: &str) -> Typed {
        with_value(text, |v| type_value(ty, v, 0)).unwrap_or_else(|e| panic!("{text:?}: {e}"))
    }

    fn ok(ty: FieldType, text: &str) -> FieldValue {
        let t = typed(ty, text);
        assert_eq!(t.warnings, [], "{text:?}");
        t.value
    }

    /// The message, and the text under the span with its offset in `text`.
    fn err(ty: FieldType, text: &str) -> (String, String, usize) {
        let e = with_value(text, |v| type_value(ty, v, 0))
            .expect_err(&format!("{text:?} should not type as {ty}"));
        let source = format!("{PREFIX}{text} }}\n");
        let spanned = source[e.span.start..e.span.end].to_string();
        (e.message, spanned, e.span.start - PREFIX.len())
    }

    fn message(ty: FieldType, text: &str) -> String {
        err(ty, text).0
    }

    use FieldType as T;
    use FieldValue as V;

    #[test]
    fn sf_floats() {
        assert_eq!(ok(T::SFVec3f, "1 2.5 -3"), V::SFVec3f([1.0, 2.5, -3.0]));
        assert_eq!(ok(T::SFVec2f, ".5, 1."), V::SFVec2f([0.5, 1.0]));
        assert_eq!(
            ok(T::SFRotation, "0 1 0 1.57"),
            V::SFRotation([0.0, 1.0, 0.0, 1.57])
        );
        assert_eq!(
            ok(T::SFColor, "+1 -2.5e-3 1E1"),
            V::SFColor([1.0, -0.0025, 10.0])
        );
        assert_eq!(ok(T::SFFloat, "0.1"), V::SFFloat(0.1));
        assert_eq!(ok(T::SFFloat, "1e-50"), V::SFFloat(0.0));
        assert_eq!(ok(T::SFTime, "1e39"), V::SFTime(1e39));
        assert_eq!(ok(T::SFTime, "0.1"), V::SFTime(0.1));
        assert_eq!(ok(T::SFFloat, "3"), V::SFFloat(3.0));
    }

    #[test]
    fn f32_is_correctly_rounded() {
        // The nearest f32, not the f32 nearest to the nearest f64.
        for text in [
            "0.1",
            "16777217",
            "3.4028235e38",
            "1.00000017881393432617187499",
        ] {
            let V::SFFloat(v) = ok(T::SFFloat, text) else {
                panic!()
            };
            assert_eq!(v, text.parse::<f32>().unwrap(), "{text}");
        }
    }

    /// The short-decimal fast path gives the correctly rounded `f32` (std's parse is), and
    /// leaves to fast-float2 what it does not take.
    #[test]
    fn short_floats_are_correctly_rounded() {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..200_000 {
            let digits = 1 + (next() % 9) as usize;
            let mut text: String = (0..digits)
                .map(|_| char::from(b'0' + (next() % 10) as u8))
                .collect();
            let dot = (next() % (digits as u64 + 2)) as usize;
            if dot <= digits {
                text.insert(dot, '.');
            }
            if next() % 2 == 0 {
                text.insert(0, '-');
            }
            let expected = text.parse::<f32>().ok();
            let short = parse_short_f32(text.as_bytes());
            if let Some((v, n)) = short {
                assert_eq!(n, text.len(), "{text}");
                assert_eq!(Some(v.to_bits()), expected.map(f32::to_bits), "{text}");
            }
            let full = parse_f32(text.as_bytes()).filter(|&(_, n)| n == text.len());
            assert_eq!(
                full.map(|(v, _)| v.to_bits()),
                expected.map(f32::to_bits),
                "{text}"
            );
        }
        assert_eq!(parse_short_f32(b"12345678"), None);
        assert_eq!(parse_short_f32(b"1.2345678"), None);
        assert_eq!(parse_short_f32(b"1e5"), None);
        assert_eq!(parse_short_f32(b"."), None);
        assert_eq!(parse_short_f32(b"-.5,"), Some((-0.5, 3)));
        assert_eq!(parse_short_f32(b"1.x"), Some((1.0, 2)));
    }

    #[test]
    fn minus_zero_keeps_its_sign() {
        let V::SFFloat(v) = ok(T::SFFloat, "-0") else {
            panic!()
        };
        assert_eq!(v.to_bits(), (-0.0f32).to_bits());
        let V::MFVec3f(v) = ok(T::MFVec3f, "[ -0 0 -0.0 ]") else {
            panic!()
        };
        assert!(v[0][0].is_sign_negative() && v[0][1].is_sign_positive());
        assert!(v[0][2].is_sign_negative());
        assert_eq!(ok(T::SFInt32, "-0"), V::SFInt32(0));
    }

    #[test]
    fn sf_counts() {
        assert_eq!(
            err(T::SFVec3f, "1 2"),
            (
                "expected SFVec3f (3 numbers), found 2".into(),
                "1 2".into(),
                0
            )
        );
        assert_eq!(
            message(T::SFRotation, "0 1 0"),
            "expected SFRotation (4 numbers), found 3"
        );
        assert_eq!(
            message(T::SFFloat, "1 2"),
            "expected SFFloat (a number), found 2"
        );
        assert_eq!(
            message(T::SFVec2f, "1 2 3"),
            "expected SFVec2f (2 numbers), found 3"
        );
        assert_eq!(
            message(T::SFColor, "[ 1 0 0 ]"),
            "expected SFColor (3 numbers), found a list"
        );
        assert_eq!(
            message(T::SFVec3f, "\"1 2 3\""),
            "expected SFVec3f (3 numbers), found a string"
        );
        assert_eq!(
            message(T::SFTime, "TRUE"),
            "expected SFTime (a number), found `TRUE`"
        );
    }

    #[test]
    fn out_of_range_floats() {
        assert_eq!(
            err(T::SFFloat, "1e400"),
            (
                "number `1e400` is out of range for SFFloat".into(),
                "1e400".into(),
                0
            )
        );
        // Fits f64 but not f32: an error too, not infinity.
        assert_eq!(
            message(T::SFFloat, "1e39"),
            "number `1e39` is out of range for SFFloat"
        );
        assert_eq!(
            message(T::SFTime, "-1e400"),
            "number `-1e400` is out of range for SFTime"
        );
        // The span points at the bad number inside the run.
        assert_eq!(
            err(T::MFVec3f, "[ 1 2 3, 4 1e99 6 ]"),
            (
                "number `1e99` is out of range for MFVec3f".into(),
                "1e99".into(),
                11
            )
        );
    }

    #[test]
    fn hex_is_not_a_float() {
        assert_eq!(
            err(T::SFVec3f, "0 0xFF 0"),
            (
                "expected SFVec3f (3 numbers), found `0xFF` (hex is only for integers, A.4)".into(),
                "0xFF".into(),
                2
            )
        );
    }

    #[test]
    fn int32() {
        assert_eq!(ok(T::SFInt32, "42"), V::SFInt32(42));
        assert_eq!(ok(T::SFInt32, "+7"), V::SFInt32(7));
        assert_eq!(ok(T::SFInt32, "007"), V::SFInt32(7));
        assert_eq!(ok(T::SFInt32, "0xFF"), V::SFInt32(255));
        assert_eq!(ok(T::SFInt32, "0Xff"), V::SFInt32(255));
        assert_eq!(ok(T::SFInt32, "-0xE20"), V::SFInt32(-0xE20));
        assert_eq!(ok(T::SFInt32, "0xFFFFFFFF"), V::SFInt32(-1));
        assert_eq!(ok(T::SFInt32, "0x80000000"), V::SFInt32(i32::MIN));
        assert_eq!(ok(T::SFInt32, "-0x80000000"), V::SFInt32(i32::MIN));
        assert_eq!(ok(T::SFInt32, "0x00000000000000FF"), V::SFInt32(255));
        assert_eq!(ok(T::SFInt32, "2147483647"), V::SFInt32(i32::MAX));
        assert_eq!(ok(T::SFInt32, "-2147483648"), V::SFInt32(i32::MIN));
        for bad in [
            "2147483648",
            "-2147483649",
            "0x100000000",
            "-0x80000001",
            "99999999999999999999999",
        ] {
            assert_eq!(
                err(T::SFInt32, bad),
                (
                    format!("number `{bad}` is out of range for SFInt32"),
                    bad.to_string(),
                    0
                )
            );
        }
        assert_eq!(
            err(T::SFInt32, "1.5"),
            (
                "expected SFInt32 (an integer), found `1.5`".into(),
                "1.5".into(),
                0
            )
        );
        assert_eq!(
            message(T::SFInt32, "1e3"),
            "expected SFInt32 (an integer), found `1e3`"
        );
        assert_eq!(
            err(T::MFInt32, "[ 0 1 2 -1, 3 4.0 ]"),
            (
                "expected MFInt32 (integers), found `4.0`".into(),
                "4.0".into(),
                14
            )
        );
        assert_eq!(
            ok(T::MFInt32, "[ 0, 1, 2, -1, 0x10, ]"),
            V::MFInt32(vec![0, 1, 2, -1, 16])
        );
        assert_eq!(
            message(T::SFInt32, "1 2"),
            "expected SFInt32 (an integer), found 2"
        );
    }

    #[test]
    fn bools() {
        assert_eq!(ok(T::SFBool, "TRUE"), V::SFBool(true));
        assert_eq!(ok(T::SFBool, "FALSE"), V::SFBool(false));
        assert_eq!(
            err(T::SFBool, "\"TRUE\""),
            (
                "expected SFBool (TRUE or FALSE), found a string".into(),
                "\"TRUE\"".into(),
                0
            )
        );
        assert_eq!(
            message(T::SFBool, "1"),
            "expected SFBool (TRUE or FALSE), found `1`"
        );
        assert_eq!(
            message(T::SFBool, "NULL"),
            "expected SFBool (TRUE or FALSE), found `NULL`"
        );
        assert_eq!(
            message(T::SFBool, "Box {}"),
            "expected SFBool (TRUE or FALSE), found a `Box` node"
        );
    }

    #[test]
    fn strings() {
        assert_eq!(ok(T::SFString, r#""""#), V::SFString(String::new()));
        assert_eq!(
            ok(T::SFString, r#""a\"b\\c""#),
            V::SFString("a\"b\\c".into())
        );
        // 5.9: any character, newlines and `#` included.
        assert_eq!(
            ok(T::SFString, "\"line 1\n# not a comment\r\nline 3\""),
            V::SFString("line 1\n# not a comment\r\nline 3".into())
        );
        assert_eq!(ok(T::SFString, "\"é ✓\""), V::SFString("é ✓".into()));
        assert_eq!(
            message(T::SFString, "[ \"a\" ]"),
            "expected SFString (a string), found a list"
        );
        assert_eq!(
            message(T::SFString, "1 2"),
            "expected SFString (a string), found 2 numbers"
        );
    }

    #[test]
    fn undefined_escapes_warn_once_per_string() {
        let source_text = r#""a\nb\tc\"d""#;
        let t = typed(T::SFString, source_text);
        assert_eq!(t.value, V::SFString("anbtc\"d".into()));
        assert_eq!(t.warnings.len(), 1);
        let (message, span) = &t.warnings[0];
        assert_eq!(
            message,
            "undefined escape `\\n` in a string (and 1 more): read as `n` (5.9, A7)"
        );
        assert_eq!(span.start - PREFIX.len(), 2);
        assert_eq!(span.end - span.start, 2);
    }

    #[test]
    fn mf_strings() {
        assert_eq!(ok(T::MFString, "\"a\""), V::MFString(vec!["a".into()]));
        assert_eq!(
            ok(T::MFString, "[ \"WALK\", \"ANY\" ]"),
            V::MFString(vec!["WALK".into(), "ANY".into()])
        );
        assert_eq!(ok(T::MFString, "[ ]"), V::MFString(vec![]));
        assert_eq!(
            err(T::MFString, "[ \"a\" 1 ]"),
            ("expected a string, found `1`".into(), "1".into(), 6)
        );
        assert_eq!(
            message(T::MFString, "TRUE"),
            "expected MFString (strings), found `TRUE`"
        );
    }

    #[test]
    fn mf_tuples_and_lists() {
        let cube = "[ 1 1 1, 1 1 -1 # a comment, with a comma\n -1 1 1,]";
        assert_eq!(
            ok(T::MFVec3f, cube),
            V::MFVec3f(vec![[1.0, 1.0, 1.0], [1.0, 1.0, -1.0], [-1.0, 1.0, 1.0]])
        );
        // A comment right after a number, and CR line ends.
        assert_eq!(
            ok(T::MFVec2f, "[ 0 0#c\r1 1,\r\n2 2 ]"),
            V::MFVec2f(vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])
        );
        assert_eq!(ok(T::MFColor, "1 0 0"), V::MFColor(vec![[1.0, 0.0, 0.0]]));
        assert_eq!(
            ok(T::MFRotation, "[0 1 0 2.5]"),
            V::MFRotation(vec![[0.0, 1.0, 0.0, 2.5]])
        );
        assert_eq!(ok(T::MFFloat, "1.5"), V::MFFloat(vec![1.5]));
        assert_eq!(ok(T::MFTime, "[ 1 2 ]"), V::MFTime(vec![1.0, 2.0]));
        assert_eq!(ok(T::MFInt32, "-1"), V::MFInt32(vec![-1]));
        assert_eq!(
            err(T::MFVec3f, "[ 1 2 3 4 5 6 7 ]"),
            (
                "expected MFVec3f (a multiple of 3 numbers), found 7".into(),
                "[".into(),
                0
            )
        );
        assert_eq!(
            err(T::MFVec2f, "1 2 3"),
            (
                "expected MFVec2f (a multiple of 2 numbers), found 3".into(),
                "1 2 3".into(),
                0
            )
        );
    }

    #[test]
    fn empty_lists() {
        for ty in [
            T::MFColor,
            T::MFFloat,
            T::MFInt32,
            T::MFRotation,
            T::MFString,
            T::MFTime,
            T::MFVec2f,
            T::MFVec3f,
        ] {
            let v = ok(ty, "[]");
            assert_eq!(v, FieldValue::initial(ty), "{ty}");
            assert_eq!(ok(ty, "[ # nothing\n , ]"), v, "{ty}");
        }
    }

    #[test]
    fn several_values_without_brackets_warn() {
        let t = typed(T::MFVec3f, "1 2 3 4 5 6");
        assert_eq!(t.value, V::MFVec3f(vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]));
        assert_eq!(
            t.warnings,
            [(
                "2 MFVec3f values without brackets: only a single value may omit `[ ]` (5.1)"
                    .to_string(),
                Span::new(PREFIX.len(), PREFIX.len() + 11)
            )]
        );
        let t = typed(T::MFInt32, "0 1 2 -1");
        assert_eq!(t.value, V::MFInt32(vec![0, 1, 2, -1]));
        assert_eq!(t.warnings.len(), 1);
    }

    #[test]
    fn wrong_items_in_lists() {
        assert_eq!(
            err(T::MFFloat, "[ 0 HERMITE ]"),
            (
                "expected a number, found `HERMITE`".into(),
                "HERMITE".into(),
                4
            )
        );
        assert_eq!(
            message(T::MFVec3f, "[ 1 2 3 \"x\" ]"),
            "expected a number, found a string"
        );
        assert_eq!(
            message(T::MFInt32, "[ TRUE ]"),
            "expected a number, found `TRUE`"
        );
        assert_eq!(
            message(T::MFFloat, "[ Box {} ]"),
            "expected a number, found a `Box` node"
        );
    }

    #[test]
    fn null_is_only_for_nodes() {
        assert_eq!(
            err(T::MFVec3f, "NULL"),
            (
                "expected MFVec3f (a multiple of 3 numbers), found `NULL`".into(),
                "NULL".into(),
                0
            )
        );
        assert_eq!(
            message(T::SFString, "NULL"),
            "expected SFString (a string), found `NULL`"
        );
        assert!(with_value("NULL", |v| type_value(T::SFNode, v, 0)).is_err());
        assert!(with_value("[]", |v| type_value(T::MFNode, v, 0)).is_err());
    }

    #[test]
    fn images() {
        let V::SFImage(image) = ok(
            T::SFImage,
            "2 4 3 0xFF0000 0xFF00 0 0 0 0 0xFFFFFF 0xFFFF00",
        ) else {
            panic!()
        };
        assert_eq!((image.width, image.height, image.components), (2, 4, 3));
        assert_eq!(
            image.pixels,
            [0xFF0000, 0xFF00, 0, 0, 0, 0, 0xFFFFFF, 0xFFFF00]
        );
        assert_eq!(ok(T::SFImage, "0 0 0"), V::SFImage(Image::default()));
        let V::SFImage(image) = ok(T::SFImage, "1 2 4 0xFF0000FF -1") else {
            panic!()
        };
        assert_eq!(image.pixels, [0xFF0000FF, 0xFFFFFFFF]);
        let V::SFImage(image) = ok(T::SFImage, "1 1 4 4278190335") else {
            panic!()
        };
        assert_eq!(image.pixels, [0xFF0000FF]);
        let V::SFImage(image) = ok(T::SFImage, "2 1 1 0xFF 255") else {
            panic!()
        };
        assert_eq!(image.pixels, [255, 255]);
    }

    #[test]
    fn bad_images() {
        assert_eq!(
            err(T::SFImage, "2 2 1 0 0 0"),
            (
                "expected SFImage of 2×2 = 4 pixels, found 3".into(),
                "2 2 1 0 0 0".into(),
                0
            )
        );
        assert_eq!(
            message(T::SFImage, "1 1 1 0 0"),
            "expected SFImage of 1×1 = 1 pixels, found 2"
        );
        // A huge size is refused without allocating for it.
        assert_eq!(
            message(T::SFImage, "2147483647 2147483647 1 0"),
            "expected SFImage of 2147483647×2147483647 = 4611686014132420609 pixels, found 1"
        );
        assert_eq!(
            message(T::SFImage, "1 1"),
            "expected SFImage (width, height, components, then pixels), found 2"
        );
        assert_eq!(
            err(T::SFImage, "1 1 1 0x1FF"),
            (
                "pixel `0x1FF` does not fit in 1 component (0 to 0xFF)".into(),
                "0x1FF".into(),
                6
            )
        );
        assert_eq!(
            message(T::SFImage, "1 1 3 -1"),
            "pixel `-1` does not fit in 3 components (0 to 0xFFFFFF)"
        );
        assert_eq!(
            err(T::SFImage, "-1 1 1 0"),
            (
                "SFImage width must be at least 0, found `-1`".into(),
                "-1".into(),
                0
            )
        );
        assert_eq!(
            message(T::SFImage, "1 1 5 0"),
            "SFImage components must be 0 to 4, found `5`"
        );
        assert_eq!(
            err(T::SFImage, "1 1 0 0"),
            (
                "a 1×1 SFImage needs 1 to 4 components, found `0`".into(),
                "0".into(),
                4
            )
        );
        assert_eq!(
            err(T::SFImage, "1 1 1 0.5"),
            (
                "expected an integer in SFImage, found `0.5`".into(),
                "0.5".into(),
                6
            )
        );
        assert_eq!(
            message(T::SFImage, "1 1 1 0x100000000"),
            "number `0x100000000` is out of range for SFImage"
        );
        assert_eq!(
            message(T::SFImage, "[ 0 0 0 ]"),
            "expected SFImage (width, height, components, then pixels), found a list"
        );
    }

    /// Runs built by hand, as the resolver's benchmark would: junk the parser never produces
    /// must still give an error, never a panic.
    #[test]
    fn hand_made_runs_never_panic() {
        for text in [
            "",
            " ",
            "#",
            "1 #",
            "inf",
            "nan",
            "-",
            "+",
            ".",
            "1e",
            "0x",
            "1-2",
            "1..2",
            "é",
            "1 é",
            "0xé",
            "1,,2",
            "\u{0}",
            "1e400 1e400",
        ] {
            let value = Value::Numbers(Token {
                pre: "",
                text,
                offset: 100,
            });
            for ty in FieldType::ALL {
                let _ = type_value(ty, &value, 0);
            }
        }
        let value = Value::Numbers(Token {
            pre: "",
            text: "1 2 inf",
            offset: 100,
        });
        let e = type_value(T::MFVec3f, &value, 0).unwrap_err();
        assert_eq!(e.message, "expected a number, found `inf`");
        assert_eq!(e.span, Span::new(104, 107));
    }

    #[test]
    fn estimate_is_an_upper_bound_for_short_runs() {
        for text in [
            "1",
            "1 2 3",
            "1,2,3",
            "1 , 2 ,\n 3",
            "1 # a b c\n 2",
            "-1e5 .5",
        ] {
            let value = Value::Numbers(Token {
                pre: "",
                text,
                offset: 0,
            });
            let count = Numbers::new(text).count();
            let e = estimate(&value);
            assert!(e >= count, "{text:?}: {e} < {count}");
            assert!(e <= text.len() / 2 + 1, "{text:?}");
        }
    }
}

#[cfg(test)]
mod parallel_tests {
    use super::*;

    /// A run big enough to be split converts to exactly what the sequential path gives, error
    /// positions included.
    #[test]
    fn split_runs_convert_like_one_run() {
        let line = "0.125 -1.5 3, 4 5e-1 6,\n";
        let text = line.repeat(2 * PARALLEL_MIN / line.len());
        let token = Token {
            pre: "",
            text: &text,
            offset: 0,
        };
        let typed = type_value(FieldType::MFVec3f, &Value::Numbers(token), 0).unwrap();
        let FieldValue::MFVec3f(v) = &typed.value else {
            panic!()
        };
        assert_eq!(v.len(), text.len() / line.len() * 2);
        assert!(v.iter().step_by(2).all(|t| *t == [0.125, -1.5, 3.0]));
        assert!(v.iter().skip(1).step_by(2).all(|t| *t == [4.0, 0.5, 6.0]));
        // A bad number in the second half is reported at its place in the whole run.
        let mut bad = text.clone();
        let at = bad.len() - line.len() + 2;
        bad.replace_range(at..at + 1, "x");
        let token = Token {
            pre: "",
            text: &bad,
            offset: 10,
        };
        let e = type_value(FieldType::MFVec3f, &Value::Numbers(token), 0).unwrap_err();
        assert_eq!(e.span.start, 10 + bad.len() - line.len());
        // With `threads: 1` nothing is spawned, and the value and the error are the same.
        let token = Token {
            pre: "",
            text: &text,
            offset: 0,
        };
        let before = crate::workers::spawned();
        let alone = type_value(FieldType::MFVec3f, &Value::Numbers(token), 1).unwrap();
        assert_eq!(alone, typed);
        let token = Token {
            pre: "",
            text: &bad,
            offset: 10,
        };
        let e1 = type_value(FieldType::MFVec3f, &Value::Numbers(token), 1).unwrap_err();
        assert_eq!(e1, e);
        assert_eq!(crate::workers::spawned(), before);
        if crate::workers::threads(0) > 1 {
            let token = Token {
                pre: "",
                text: &text,
                offset: 0,
            };
            let _ = type_value(FieldType::MFVec3f, &Value::Numbers(token), 2).unwrap();
            assert_eq!(crate::workers::spawned(), before + 1);
        }
    }

    /// End to end: `Options::threads: 1` resolves and writes a big mesh with no thread spawned
    /// from the caller's, and the scene and its text are those of the automatic setting.
    #[test]
    fn resolve_and_write_with_one_thread_spawn_none() {
        let line = "0.125 -1.5 3, 4 5e-1 6,\n";
        let points = line.repeat(2 * PARALLEL_MIN / line.len());
        let source = format!(
            "#VRML V2.0 utf8\nShape {{ geometry PointSet {{ coord Coordinate {{ point [ {points} ] }} }} }}\n"
        );
        let document = vrml_parser::parse(&source).unwrap();
        let one = crate::Options {
            threads: 1,
            ..Default::default()
        };
        let before = crate::workers::spawned();
        let alone = crate::resolve(&document, &one).unwrap();
        let write_one = crate::WriteOptions {
            threads: 1,
            ..Default::default()
        };
        let text = crate::write(&alone.scene, &write_one);
        assert_eq!(
            crate::workers::spawned(),
            before,
            "threads: 1 spawned a thread"
        );
        let two = crate::Options {
            threads: 2,
            ..Default::default()
        };
        let both = crate::resolve(&document, &two).unwrap();
        assert!(crate::workers::spawned() > before);
        assert_eq!(crate::write(&both.scene, &Default::default()), text);
    }

    /// A worker that panics while converting half of a big run: the field is an error that
    /// says so, never a value with numbers missing.
    #[test]
    fn a_panicking_worker_is_an_error() {
        let line = "0.125 -1.5 3, 4 5e-1 6,\n";
        let points = line.repeat(2 * PARALLEL_MIN / line.len());
        let source = format!(
            "#VRML V2.0 utf8\nShape {{ geometry PointSet {{ coord Coordinate {{ point [ {points} ] }} }} }}\n"
        );
        let document = vrml_parser::parse(&source).unwrap();
        let two = crate::Options {
            threads: 2,
            ..Default::default()
        };
        crate::workers::PANIC.with(|p| p.set(true));
        let result = crate::resolve(&document, &two);
        crate::workers::PANIC.with(|p| p.set(false));
        let errors = result.expect_err("the panic is an error").errors;
        assert!(
            errors
                .iter()
                .any(|e| e.message.contains("internal error") && e.message.contains("panicked")),
            "{errors:?}"
        );
    }
}

//! Recursive descent over Annex A. Each function parses one production and returns its tree;
//! the first token that does not fit stops the parse with "expected X, found Y" (VRML has no
//! statement separators to resynchronise on, so one precise error beats a cascade).
//!
//! Recursion happens only through nodes (a node inside a field value) and nested PROTO bodies;
//! both go through [`Parser::enter`], which enforces `Options::max_depth`, so no input can
//! overflow the stack.

use crate::code::Code;
use crate::error::{ErrorKind, Label, ParseError, Warning};
use crate::lexer::{Kind, Lexer};
use crate::tree::*;
use crate::{AccessKind, FieldType, Options};

/// The reserved words of 4.3.1.
pub(crate) const KEYWORDS: [&str; 14] = [
    "DEF",
    "EXTERNPROTO",
    "FALSE",
    "IS",
    "NULL",
    "PROTO",
    "ROUTE",
    "TO",
    "TRUE",
    "USE",
    "eventIn",
    "eventOut",
    "exposedField",
    "field",
];

/// X3D classic-encoding statements that X3D-era tools write under a VRML97 header.
const X3D_STATEMENTS: [&str; 6] = ["PROFILE", "COMPONENT", "UNIT", "META", "IMPORT", "EXPORT"];

/// A word like `HERMITE`: what extension nodes use as enumeration values in lists. Anything
/// else bare in a list (`*`) is junk and stays an error.
fn is_enum_word(word: &str) -> bool {
    !is_keyword(word)
        && word.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
        && word.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

pub(crate) fn is_keyword(word: &str) -> bool {
    KEYWORDS.contains(&word)
}

type PResult<T> = Result<T, ParseError>;

/// Stack left below which a recursive step continues on a new segment.
const RED_ZONE: usize = 64 * 1024;
/// Size of each new stack segment.
const STACK_SEGMENT: usize = 1024 * 1024;

/// Where an interface declaration stands, which decides what may follow its name.
#[derive(Clone, Copy, PartialEq, Eq)]
enum DeclContext {
    /// PROTO interface: fields and exposedFields take a value.
    Proto,
    /// EXTERNPROTO interface: no values.
    ExternProto,
    /// Script body: a value or `IS name`.
    Script,
}

pub(crate) struct Parser<'s, 'o> {
    lx: Lexer<'s>,
    options: &'o Options,
    depth: usize,
    pub(crate) warnings: Vec<Warning>,
}

impl<'s, 'o> Parser<'s, 'o> {
    pub(crate) fn new(src: &'s str, pos: usize, options: &'o Options) -> Parser<'s, 'o> {
        Parser {
            lx: Lexer::new(src, pos),
            options,
            depth: 0,
            warnings: Vec::new(),
        }
    }

    fn expected<T>(&mut self, expected: &str) -> PResult<T> {
        Err(self.error_expected(expected))
    }

    /// Kept out of line: error paths must not grow the frames of the recursive functions.
    #[cold]
    #[inline(never)]
    fn error_expected(&mut self, expected: &str) -> ParseError {
        let found = self.lx.found();
        ParseError::new(
            ErrorKind::Expected {
                expected: expected.to_string(),
                found,
            },
            self.lx.next_span(),
        )
    }

    #[cold]
    #[inline(never)]
    fn error_no_brace(&mut self, type_name: &str) -> ParseError {
        self.error_expected(&format!("`{{` after node type `{type_name}`"))
    }

    /// `expected`, found at a token that shows an opening bracket was never closed (the end of
    /// the file, or a closing bracket of the other kind): the error points there too.
    #[cold]
    #[inline(never)]
    fn error_unclosed(&mut self, expected: &str, open: Span, what: String) -> ParseError {
        let mut e = self.error_expected(expected);
        e.labels.push(Label {
            span: open,
            message: what,
        });
        e
    }

    /// At a word that cannot start a value: a capitalised one reads as a node type whose `{`
    /// is missing (`geometry Box '`), and the error names what stands where the `{` should be.
    #[cold]
    #[inline(never)]
    fn error_not_a_value(&mut self, expected: &str) -> ParseError {
        if self.lx.peek() == Kind::Word {
            let word = self.lx.word();
            if !is_keyword(word) && word.starts_with(|c: char| c.is_ascii_uppercase()) {
                let type_name = self.lx.bump();
                return self.error_no_brace(type_name.text);
            }
        }
        self.error_expected(expected)
    }

    /// Take the next token if it is `kind`, else fail with `expected`.
    fn expect(&mut self, kind: Kind, expected: &str) -> PResult<Token<'s>> {
        if self.lx.peek() == kind {
            Ok(self.lx.bump())
        } else {
            self.expected(expected)
        }
    }

    /// Take the next token if it is the keyword `word`.
    fn expect_word(&mut self, word: &str) -> PResult<Token<'s>> {
        if self.lx.peek() == Kind::Word && self.lx.word() == word {
            Ok(self.lx.bump())
        } else {
            self.expected(&format!("`{word}`"))
        }
    }

    /// Take an identifier that is not a reserved word (`what` says which kind of name).
    fn name(&mut self, what: &str) -> PResult<Token<'s>> {
        if self.lx.peek() != Kind::Word {
            return self.expected(what);
        }
        let word = self.lx.word();
        if is_keyword(word) {
            return Err(ParseError::new(
                ErrorKind::ReservedWord(word.to_string()),
                self.lx.next_span(),
            ));
        }
        let token = self.lx.bump();
        self.limit_name(&token)?;
        Ok(token)
    }

    /// Names longer than `Options::max_name_bytes` are refused: no real file has them, and a
    /// hostile one should not travel through every map and message of the resolver.
    fn limit_name(&self, token: &Token<'s>) -> PResult<()> {
        let limit = self.options.max_name_bytes;
        limit_token(token, limit, "a name", "Options::max_name_bytes")
    }

    /// A string, within `Options::max_string_bytes`.
    fn string(&mut self) -> PResult<Token<'s>> {
        let token = self.lx.string()?;
        let limit = self.options.max_string_bytes;
        limit_token(&token, limit, "a string", "Options::max_string_bytes")?;
        Ok(token)
    }

    /// A node name (after DEF, USE, in a ROUTE). A reserved word here is unambiguous, and real
    /// files do it (`DEF IS IntegerSequencer`), so it is accepted with a warning.
    fn node_name(&mut self, what: &str) -> PResult<Token<'s>> {
        if self.lx.peek() != Kind::Word {
            return self.expected(what);
        }
        let token = self.lx.bump();
        self.limit_name(&token)?;
        if is_keyword(token.text) {
            self.warnings.push(Warning {
                code: Code::ReservedWord,
                message: format!(
                    "`{}` is a reserved word (4.3.1) used as a node name",
                    token.text
                ),
                span: token.span(),
            });
        }
        Ok(token)
    }

    fn at_word(&mut self, word: &str) -> bool {
        self.lx.peek() == Kind::Word && self.lx.word() == word
    }

    fn enter(&mut self, at: Span) -> PResult<()> {
        self.depth += 1;
        if self.depth > self.options.max_depth {
            return Err(ParseError::new(
                ErrorKind::TooDeep(self.options.max_depth),
                at,
            ));
        }
        Ok(())
    }

    fn leave(&mut self) {
        self.depth -= 1;
    }

    /// Statements up to the end of the file (`close == Eof`) or a PROTO body's `}`.
    pub(crate) fn statements(&mut self, close: Kind) -> PResult<Vec<Statement<'s>>> {
        let mut statements = Vec::new();
        loop {
            let kind = self.lx.peek();
            if kind == close {
                statements.shrink_to_fit();
                return Ok(statements);
            }
            if kind == Kind::Word {
                match self.lx.word() {
                    "PROTO" => {
                        statements.push(Statement::Proto(Box::new(self.proto()?)));
                        continue;
                    }
                    "EXTERNPROTO" => {
                        statements.push(Statement::ExternProto(Box::new(self.externproto()?)));
                        continue;
                    }
                    "ROUTE" => {
                        statements.push(Statement::Route(Box::new(self.route()?)));
                        continue;
                    }
                    "DEF" | "USE" => {
                        statements.push(Statement::Node(self.node_statement()?));
                        continue;
                    }
                    w if X3D_STATEMENTS.contains(&w) && !self.lx.word_then_brace() => {
                        statements.push(Statement::X3d(self.x3d_statement()?));
                        continue;
                    }
                    w if !is_keyword(w) => {
                        statements.push(Statement::Node(NodeStatement::Node(self.node()?)));
                        continue;
                    }
                    _ => {}
                }
            }
            let expected = if close == Kind::Eof {
                "a node, PROTO, EXTERNPROTO or ROUTE"
            } else {
                "a node, PROTO, EXTERNPROTO, ROUTE or `}`"
            };
            return self.expected(expected);
        }
    }

    /// `node | DEF name node | USE name`.
    fn node_statement(&mut self) -> PResult<NodeStatement<'s>> {
        if self.at_word("DEF") {
            let def = self.lx.bump();
            let name = self.node_name("a node name after DEF")?;
            let node = self.node()?;
            Ok(NodeStatement::Def { def, name, node })
        } else if self.at_word("USE") {
            let use_ = self.lx.bump();
            let name = self.node_name("a node name after USE")?;
            Ok(NodeStatement::Use { use_, name })
        } else {
            Ok(NodeStatement::Node(self.node()?))
        }
    }

    /// `Type { body }`.
    ///
    /// Nodes are where the parser recurses (a node in a field value of a node), so this is where
    /// the stack is guarded: `stacker` continues on a fresh heap-allocated segment when little is
    /// left, so even a debug build on a small thread reaches `max_depth` safely.
    fn node(&mut self) -> PResult<Node<'s>> {
        stacker::maybe_grow(RED_ZONE, STACK_SEGMENT, || self.node_here())
    }

    fn node_here(&mut self) -> PResult<Node<'s>> {
        let type_name = self.name("a node type")?;
        self.enter(type_name.span())?;
        if self.lx.peek() != Kind::LBrace {
            return Err(self.error_no_brace(type_name.text));
        }
        let open = self.lx.bump();
        let mut body = Vec::new();
        let close = loop {
            match self.lx.peek() {
                Kind::RBrace => break self.lx.bump(),
                Kind::Word => {
                    let element = self.body_element(body.last())?;
                    body.push(element);
                }
                Kind::Eof | Kind::RBracket => {
                    let what = format!("the body of this `{}` is not closed", type_name.text);
                    return Err(self.error_unclosed("a field name or `}`", open.span(), what));
                }
                _ => return self.expected("a field name or `}`"),
            }
        };
        // Most bodies hold one or two elements: the growth reserve (four, of a big enum) would
        // be most of the tree's memory in PROTO-heavy files.
        body.shrink_to_fit();
        self.leave();
        Ok(Node {
            type_name,
            open,
            body,
            close,
        })
    }

    /// One field, IS, ROUTE, PROTO or declaration of a node body; `previous` is the element
    /// before it, which an error about a missing value may be about.
    fn body_element(&mut self, previous: Option<&BodyElement<'s>>) -> PResult<BodyElement<'s>> {
        match self.lx.word() {
            "ROUTE" => return Ok(BodyElement::Route(Box::new(self.route()?))),
            "PROTO" => return Ok(BodyElement::Proto(Box::new(self.proto()?))),
            "EXTERNPROTO" => return Ok(BodyElement::ExternProto(Box::new(self.externproto()?))),
            "eventIn" | "eventOut" | "field" | "exposedField" => {
                return Ok(BodyElement::Declaration(Box::new(
                    self.declaration(DeclContext::Script)?,
                )));
            }
            // X3D's access keywords are not reserved in VRML97: a declaration only when a field
            // type follows (`inputOnly 3` stays a field of an unknown node).
            w if AccessKind::from_x3d_keyword(w).is_some() && self.lx.word_then_field_type() => {
                return Ok(BodyElement::Declaration(Box::new(
                    self.declaration(DeclContext::Script)?,
                )));
            }
            w if is_keyword(w) => return self.expected("a field name or `}`"),
            _ => {}
        }
        let name = self.lx.bump();
        self.limit_name(&name)?;
        if self.at_word("IS") {
            let is = self.lx.bump();
            let target = self.name("an interface name after IS")?;
            return Ok(BodyElement::Is { name, is, target });
        }
        self.lx.peek();
        let value_start = self.lx.offset();
        let value = self.value(name.text).map_err(|mut e| {
            // `size 8 8 asd }`: when nothing after a name can start a value, the name itself is
            // the culprit (a stray word, or a field whose value is missing).
            if matches!(e.kind, ErrorKind::Expected { .. }) && e.span.start == value_start {
                e.labels.push(Label {
                    span: e.span,
                    message: "found here".into(),
                });
                e.span = name.span();
                if let Some(BodyElement::Field {
                    name: field,
                    value: Value::Numbers(numbers),
                }) = previous
                {
                    let end = numbers.offset + numbers.text.len();
                    e.labels.push(Label {
                        span: Span::new(end.saturating_sub(1), end),
                        message: format!(
                            "the numbers of `{}` end here: `{}` is not a number",
                            field.text, name.text
                        ),
                    });
                }
            }
            e
        })?;
        Ok(BodyElement::Field { name, value })
    }

    /// One field value: a number run, a string, TRUE/FALSE/NULL, a node statement or a list.
    fn value(&mut self, field: &str) -> PResult<Value<'s>> {
        match self.lx.peek() {
            Kind::LBracket => {
                let open = self.lx.bump();
                self.enter(open.span())?;
                let mut items = Vec::new();
                let close = loop {
                    match self.lx.peek() {
                        Kind::RBracket => {
                            items.shrink_to_fit();
                            break self.lx.bump();
                        }
                        Kind::Eof | Kind::RBrace => {
                            let what = "this `[` is not closed".to_string();
                            return Err(self.error_unclosed("a value or `]`", open.span(), what));
                        }
                        _ => match self.atom()? {
                            Some(item) => items.push(item),
                            None if self.lx.peek() == Kind::Word
                                && is_enum_word(self.lx.word()) =>
                            {
                                let word = self.lx.bump();
                                self.warnings.push(Warning {
                                    code: Code::BareWord,
                                    message: format!(
                                        "bare word `{}` in a list is not a VRML97 value",
                                        word.text
                                    ),
                                    span: word.span(),
                                });
                                items.push(Value::Word(word));
                            }
                            None => return Err(self.error_not_a_value("a value or `]`")),
                        },
                    }
                };
                self.leave();
                Ok(Value::List(List { open, items, close }))
            }
            _ => match self.atom()? {
                Some(value) => Ok(value),
                None => Err(self.error_not_a_value(&format!("a value for `{field}`"))),
            },
        }
    }

    /// A value that is not a list, or `None` when the next token cannot start one.
    fn atom(&mut self) -> PResult<Option<Value<'s>>> {
        Ok(Some(match self.lx.peek() {
            Kind::Number => Value::Numbers(self.lx.numbers()?),
            Kind::String => Value::String(self.string()?),
            Kind::Word => match self.lx.word() {
                "TRUE" | "FALSE" => Value::Bool(self.lx.bump()),
                "NULL" => Value::Null(self.lx.bump()),
                "DEF" | "USE" => Value::Node(Box::new(self.node_statement()?)),
                w if !is_keyword(w) && self.lx.word_then_brace() => {
                    Value::Node(Box::new(NodeStatement::Node(self.node()?)))
                }
                _ => return Ok(None),
            },
            _ => return Ok(None),
        }))
    }

    /// `access type name [value | IS name]`.
    fn declaration(&mut self, context: DeclContext) -> PResult<Declaration<'s>> {
        let access_token = self.lx.bump();
        let access = match AccessKind::from_keyword(access_token.text) {
            Some(access) => access,
            // X3D's keywords (and types, below) are kept; the resolver reports them (an error
            // unless X3D content is allowed), so the parser does not warn twice.
            None => {
                AccessKind::from_x3d_keyword(access_token.text).expect("caller checked the keyword")
            }
        };
        if self.lx.peek() != Kind::Word {
            return self.expected("a field type");
        }
        let type_word = self.lx.word();
        let Some(field_type) = FieldType::from_any_name(type_word) else {
            return Err(ParseError::new(
                ErrorKind::UnknownFieldType(type_word.to_string()),
                self.lx.next_span(),
            ));
        };
        let type_token = self.lx.bump();
        self.limit_name(&type_token)?;
        let name = self.name("a member name")?;
        let init = match context {
            DeclContext::ExternProto => DeclarationInit::None,
            _ if self.at_word("IS") && context == DeclContext::Script => {
                let is = self.lx.bump();
                let target = self.name("an interface name after IS")?;
                DeclarationInit::Is { is, target }
            }
            _ if access.has_value() => DeclarationInit::Value(self.value(name.text)?),
            _ => DeclarationInit::None,
        };
        Ok(Declaration {
            access_token,
            access,
            type_token,
            field_type,
            name,
            init,
        })
    }

    /// `[ declarations ]` of a PROTO or EXTERNPROTO.
    fn interface(
        &mut self,
        context: DeclContext,
    ) -> PResult<(Token<'s>, Vec<Declaration<'s>>, Token<'s>)> {
        let open = self.expect(Kind::LBracket, "`[` to open the interface")?;
        let mut decls = Vec::new();
        loop {
            match self.lx.peek() {
                Kind::RBracket => {
                    decls.shrink_to_fit();
                    return Ok((open, decls, self.lx.bump()));
                }
                Kind::Word
                    if AccessKind::from_keyword(self.lx.word())
                        .or(AccessKind::from_x3d_keyword(self.lx.word()))
                        .is_some() =>
                {
                    decls.push(self.declaration(context)?);
                }
                Kind::Eof | Kind::LBrace => {
                    let expected = "`eventIn`, `eventOut`, `field`, `exposedField` or `]`";
                    let what = "this interface `[` is not closed".to_string();
                    return Err(self.error_unclosed(expected, open.span(), what));
                }
                _ => return self.expected("`eventIn`, `eventOut`, `field`, `exposedField` or `]`"),
            }
        }
    }

    /// `PROTO Name [ interface ] { body }`, with the stack guarded as in [`Parser::node`].
    fn proto(&mut self) -> PResult<Proto<'s>> {
        stacker::maybe_grow(RED_ZONE, STACK_SEGMENT, || self.proto_here())
    }

    fn proto_here(&mut self) -> PResult<Proto<'s>> {
        let keyword = self.lx.bump();
        let name = self.name("a name for the PROTO")?;
        self.enter(keyword.span())?;
        let (open_interface, interface, close_interface) = self.interface(DeclContext::Proto)?;
        let open_body = self.expect(Kind::LBrace, "`{` to open the PROTO body")?;
        let body = self.statements(Kind::RBrace).map_err(|mut e| {
            if e.span.start == e.span.end && e.span.start == self.lx.offset() {
                // The end of the file inside the body.
                e.labels.push(Label {
                    span: open_body.span(),
                    message: format!("the body of PROTO `{}` is not closed", name.text),
                });
            }
            e
        })?;
        let close_body = self.lx.bump();
        self.leave();
        // 4.8.3: the body holds at least one node, and (IS grammar) its first node is not a USE.
        match body.iter().find_map(|s| match s {
            Statement::Node(n) => Some(n),
            _ => None,
        }) {
            None => self.warnings.push(Warning {
                code: Code::ProtoEmpty,
                message: format!(
                    "PROTO `{}` has no node in its body; its instances are empty",
                    name.text
                ),
                span: name.span(),
            }),
            Some(NodeStatement::Use { use_, .. }) => self.warnings.push(Warning {
                code: Code::ProtoEmpty,
                message: format!(
                    "the first node of PROTO `{}` is a USE (the grammar wants a node)",
                    name.text
                ),
                span: use_.span(),
            }),
            Some(_) => {}
        }
        Ok(Proto {
            keyword,
            name,
            open_interface,
            interface,
            close_interface,
            open_body,
            body,
            close_body,
        })
    }

    /// `EXTERNPROTO Name [ interface ] urls`.
    fn externproto(&mut self) -> PResult<ExternProto<'s>> {
        let keyword = self.lx.bump();
        let name = self.name("a name for the EXTERNPROTO")?;
        let (open_interface, interface, close_interface) =
            self.interface(DeclContext::ExternProto)?;
        let urls = match self.lx.peek() {
            Kind::String | Kind::LBracket => self.value("url")?,
            _ => return self.expected("a URL string or a list of URLs"),
        };
        if let Value::List(list) = &urls
            && let Some(bad) = list.items.iter().find(|v| !matches!(v, Value::String(_)))
        {
            return Err(ParseError::new(
                ErrorKind::Expected {
                    expected: "a URL string".into(),
                    found: describe(bad),
                },
                bad.first().span(),
            ));
        }
        Ok(ExternProto {
            keyword,
            name,
            open_interface,
            interface,
            close_interface,
            urls,
        })
    }

    /// `ROUTE a.b TO c.d`.
    fn route(&mut self) -> PResult<Route<'s>> {
        let keyword = self.lx.bump();
        let from_node = self.node_name("a node name after ROUTE")?;
        let from_dot = self.expect(Kind::Dot, "`.` between node and eventOut")?;
        let from_field = self.name("an eventOut name")?;
        let to = self.expect_word("TO")?;
        let to_node = self.node_name("a node name after TO")?;
        let to_dot = self.expect(Kind::Dot, "`.` between node and eventIn")?;
        let to_field = self.name("an eventIn name")?;
        Ok(Route {
            keyword,
            from_node,
            from_dot,
            from_field,
            to,
            to_node,
            to_dot,
            to_field,
        })
    }

    /// `PROFILE name`, `COMPONENT name[:level]`, `UNIT category name factor`,
    /// `META "key" "value"`, `IMPORT inline.exported [AS name]`, `EXPORT name [AS name]`.
    fn x3d_statement(&mut self) -> PResult<X3dStatement<'s>> {
        let keyword = self.lx.bump();
        self.warnings.push(Warning {
            code: Code::X3d,
            message: format!(
                "`{}` is an X3D statement, not VRML97; kept as written",
                keyword.text
            ),
            span: keyword.span(),
        });
        let mut tokens = Vec::new();
        match keyword.text {
            "META" => {
                for _ in 0..2 {
                    if self.lx.peek() != Kind::String {
                        return self.expected("a string after META");
                    }
                    tokens.push(self.string()?);
                }
            }
            "UNIT" => {
                tokens.push(self.node_name("a unit category")?);
                tokens.push(self.node_name("a unit name")?);
                if self.lx.peek() != Kind::Number {
                    return self.expected("a conversion factor");
                }
                tokens.push(self.lx.numbers()?);
            }
            "COMPONENT" => {
                tokens.push(self.node_name("a component name")?);
                // `Core : 1`, `Core :1`, `Core:1`: `:` is an identifier character in VRML.
                if self.lx.peek() == Kind::Word && self.lx.word().starts_with(':') {
                    let colon = self.lx.bump();
                    tokens.push(colon);
                    if colon.text == ":" && self.lx.peek() == Kind::Number {
                        tokens.push(self.lx.numbers()?);
                    }
                }
            }
            "IMPORT" => {
                tokens.push(self.node_name("an Inline name after IMPORT")?);
                tokens.push(self.expect(Kind::Dot, "`.` after the Inline name")?);
                tokens.push(self.node_name("an exported name")?);
            }
            _ => tokens.push(self.node_name(&format!("a name after {}", keyword.text))?),
        }
        if matches!(keyword.text, "IMPORT" | "EXPORT") && self.at_word("AS") {
            tokens.push(self.lx.bump());
            tokens.push(self.node_name("a name after AS")?);
        }
        Ok(X3dStatement { keyword, tokens })
    }

    /// One field value and nothing after it but trivia: the text of an edit
    /// ([`crate::parse_value`]).
    pub(crate) fn value_alone(&mut self) -> PResult<Value<'s>> {
        let value = self.value("the field")?;
        if self.lx.peek() != Kind::Eof {
            return self.expected("the end of the value (one value: a list needs its `[ ]`)");
        }
        Ok(value)
    }

    /// The trivia after the last statement.
    pub(crate) fn rest(&mut self) -> &'s str {
        self.lx.rest()
    }
}

/// A token longer than `limit` bytes is an error pointing at its start.
#[inline]
fn limit_token(
    token: &Token<'_>,
    limit: usize,
    what: &'static str,
    option: &'static str,
) -> PResult<()> {
    if token.text.len() <= limit {
        return Ok(());
    }
    let span = Span::new(token.offset, token.offset + 1);
    Err(ParseError::too_large(
        token.text.len() as u64,
        limit as u64,
        what,
        option,
        span,
    ))
}

fn describe(value: &Value<'_>) -> String {
    match value {
        Value::Numbers(t) => format!(
            "number `{}`",
            t.text
                .split(|c: char| c.is_ascii_whitespace())
                .next()
                .unwrap_or("")
        ),
        Value::String(_) => "a string".into(),
        Value::Bool(t) | Value::Null(t) | Value::Word(t) => format!("`{}`", t.text),
        Value::Node(_) => "a node".into(),
        Value::List(_) => "`[`".into(),
    }
}

#[cfg(test)]
mod tests {
    use crate::{ErrorKind, Options, parse, parse_with};

    /// 100,000 levels of anything stop at the depth limit with a typed error, not a stack
    /// overflow (the test thread has the default 2 MiB stack, in a debug build).
    #[test]
    fn deep_nesting_is_a_typed_error() {
        let n = 100_000;
        let nodes = format!(
            "#VRML V2.0 utf8\n{}{}",
            "Group { children ".repeat(n),
            "}".repeat(n)
        );
        let sfnodes = format!(
            "#VRML V2.0 utf8\n{}{}",
            "Shape { geometry ".repeat(n),
            "}".repeat(n)
        );
        let protos = format!("#VRML V2.0 utf8\n{}", "PROTO P [] { ".repeat(n));
        for text in [&nodes, &sfnodes, &protos] {
            let e = parse(text).unwrap_err();
            assert_eq!(e.kind, ErrorKind::TooDeep(512), "{e}");
        }
        let brackets = format!("#VRML V2.0 utf8\nGroup {{ children {} }}", "[".repeat(n));
        let e = parse(&brackets).unwrap_err();
        assert!(matches!(e.kind, ErrorKind::Expected { .. }), "{e}");
        assert_eq!(e.span.start, 34, "the second `[` is the error");
    }

    #[test]
    fn nesting_up_to_the_limit_parses() {
        let options = Options {
            max_depth: 64,
            ..Options::default()
        };
        let ok = format!(
            "#VRML V2.0 utf8\n{}{}",
            "Group { children ".repeat(63),
            "Group {}".to_string() + &"}".repeat(63)
        );
        assert!(parse_with(&ok, &options).is_ok());
        let deep = format!(
            "#VRML V2.0 utf8\n{}{}",
            "Group { children ".repeat(64),
            "Group {}".to_string() + &"}".repeat(64)
        );
        assert_eq!(
            parse_with(&deep, &options).unwrap_err().kind,
            ErrorKind::TooDeep(64)
        );
    }

    #[test]
    fn a_number_run_is_one_token() {
        let text = format!(
            "#VRML V2.0 utf8\nCoordinate {{ point [ {} ] }}",
            "1.5 -2 3e2, ".repeat(10_000)
        );
        let doc = parse(&text).unwrap();
        let crate::Statement::Node(n) = &doc.statements[0] else {
            panic!()
        };
        let crate::BodyElement::Field {
            value: crate::Value::List(list),
            ..
        } = &n.node().unwrap().body[0]
        else {
            panic!()
        };
        assert_eq!(list.items.len(), 1);
    }

    #[test]
    fn keywords_are_case_sensitive() {
        // `def` is a node type name here, not DEF.
        let e = parse("#VRML V2.0 utf8\ndef X Group {}").unwrap_err();
        assert!(
            e.to_string().contains("expected `{` after node type `def`"),
            "{e}"
        );
        assert!(parse("#VRML V2.0 utf8\nShape { geometry Box {} }").is_ok());
    }
}

//! Per-element attributes from a formula (PyMesh's `add_element_attribute.py`,
//! without Python's `eval`): a small recursive-descent parser builds a tree once,
//! which is then evaluated for every element in parallel.
//!
//! Grammar (`^` binds tighter than unary minus and is right-associative, so
//! `-2^2 = -4` and `2^3^2 = 512`):
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*
//! unary   := ('-' | '+') unary | power
//! power   := primary ('^' unary)?
//! primary := number | name '(' expr (',' expr)* ')' | name '[' integer ']' | name | '(' expr ')'
//! ```
//! Numbers: `12`, `1.5`, `.5`, `1e-3`. Functions: sin cos tan asin acos atan sqrt
//! abs exp log floor ceil (1 argument), atan2 pow (2), min max (1 or more).
//! Names: the constants `pi` and `e`; `x`, `y`, `z` (the vertex position, or the
//! face / voxel centroid; z = 0 in 2D); `index` (the element's index); any
//! attribute of the same domain, stored in the mesh or predefined (computed on
//! demand), by name when it is scalar and as `name[k]` for component k. The
//! built-in names win over attributes of the same name.

use pymesh_core::{Attribute, Domain, Mesh};

use super::compute_attribute;
use super::par::rows;
use super::registry;
use crate::AlgoError;

/// Evaluates `formula` for every element of `domain`; the result has width 1.
///
/// Values the formula makes non-finite (`log(0)`, `1/0`, `sqrt(-1)`) are kept
/// as the IEEE result: the formula is the user's, and so is its domain.
///
/// # Errors
/// [`AlgoError::Formula`] with the 1-based column and what was expected
/// (`formula:5: expected ')'`), an unknown name or function, a wrong number of
/// arguments, an attribute of another domain, a vector attribute without `[k]`,
/// a component out of range; the error of a predefined attribute that is not
/// defined on this mesh; [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn formula_attribute(
    mesh: &Mesh,
    domain: Domain,
    formula: &str,
) -> Result<Attribute, AlgoError> {
    let tree = Parser::new(formula).parse()?;
    let mut env = Env {
        mesh,
        domain,
        slots: Vec::new(),
        xyz: None,
    };
    let tree = env.resolve(tree)?;
    let n = mesh.count(domain);
    let (values, _) = rows(n, 1, |i, out| {
        out[0] = eval(&tree, i, &env);
        false
    });
    Ok(Attribute::new(domain, 1, values))
}

fn err(column: usize, why: impl Into<String>) -> AlgoError {
    AlgoError::Formula {
        column,
        why: why.into(),
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Func {
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sqrt,
    Abs,
    Exp,
    Log,
    Min,
    Max,
    Floor,
    Ceil,
    Pow,
}

impl Func {
    fn named(name: &str) -> Option<Func> {
        Some(match name {
            "sin" => Func::Sin,
            "cos" => Func::Cos,
            "tan" => Func::Tan,
            "asin" => Func::Asin,
            "acos" => Func::Acos,
            "atan" => Func::Atan,
            "atan2" => Func::Atan2,
            "sqrt" => Func::Sqrt,
            "abs" => Func::Abs,
            "exp" => Func::Exp,
            "log" => Func::Log,
            "min" => Func::Min,
            "max" => Func::Max,
            "floor" => Func::Floor,
            "ceil" => Func::Ceil,
            "pow" => Func::Pow,
            _ => return None,
        })
    }

    /// (least, most) arguments.
    fn arity(self) -> (usize, usize) {
        match self {
            Func::Atan2 | Func::Pow => (2, 2),
            Func::Min | Func::Max => (1, usize::MAX),
            _ => (1, 1),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

/// A built-in variable, or an attribute component (slot in [`Env::slots`]).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Var {
    Coord(usize),
    Index,
    Slot(usize),
}

#[derive(Debug, Clone, PartialEq)]
enum Node {
    Num(f64),
    /// A name as written, with its component and column; replaced by `Var`.
    Name(String, Option<usize>, usize),
    Var(Var),
    Neg(Box<Node>),
    Bin(Op, Box<Node>, Box<Node>),
    Call(Func, Vec<Node>),
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(f64),
    Name(String),
    Sym(char),
    End,
}

/// Deepest nesting accepted, so that no input can exhaust the stack.
const MAX_DEPTH: usize = 200;

struct Parser {
    toks: Vec<(Tok, usize)>,
    pos: usize,
    depth: usize,
    lex_error: Option<AlgoError>,
}

impl Parser {
    fn new(src: &str) -> Self {
        let mut p = Parser {
            toks: Vec::new(),
            pos: 0,
            depth: 0,
            lex_error: None,
        };
        let chars: Vec<char> = src.chars().collect();
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            let col = i + 1;
            if c.is_whitespace() {
                i += 1;
            } else if c.is_ascii_digit()
                || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
            {
                let start = i;
                while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                    i += 1;
                }
                if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                    let mut j = i + 1;
                    if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                        j += 1;
                    }
                    if j < chars.len() && chars[j].is_ascii_digit() {
                        i = j;
                        while i < chars.len() && chars[i].is_ascii_digit() {
                            i += 1;
                        }
                    }
                }
                let text: String = chars[start..i].iter().collect();
                match text.parse::<f64>() {
                    Ok(x) => p.toks.push((Tok::Num(x), col)),
                    Err(_) => {
                        p.lex_error = Some(err(col, format!("malformed number '{text}'")));
                        break;
                    }
                }
            } else if c.is_alphabetic() || c == '_' {
                let start = i;
                while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                    i += 1;
                }
                p.toks
                    .push((Tok::Name(chars[start..i].iter().collect()), col));
            } else if "+-*/^(),[]".contains(c) {
                p.toks.push((Tok::Sym(c), col));
                i += 1;
            } else {
                p.lex_error = Some(err(col, format!("unexpected character '{c}'")));
                break;
            }
        }
        p.toks.push((Tok::End, chars.len() + 1));
        p
    }

    fn peek(&self) -> &Tok {
        &self.toks[self.pos].0
    }

    fn col(&self) -> usize {
        self.toks[self.pos].1
    }

    fn bump(&mut self) -> (Tok, usize) {
        let t = self.toks[self.pos].clone();
        if self.pos + 1 < self.toks.len() {
            self.pos += 1;
        }
        t
    }

    fn eat(&mut self, c: char) -> bool {
        if *self.peek() == Tok::Sym(c) {
            self.bump();
            true
        } else {
            false
        }
    }

    fn expect(&mut self, c: char) -> Result<(), AlgoError> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(err(self.col(), format!("expected '{c}'")))
        }
    }

    fn parse(mut self) -> Result<Node, AlgoError> {
        if let Some(e) = self.lex_error.take() {
            return Err(e);
        }
        let node = self.expr()?;
        if *self.peek() != Tok::End {
            return Err(err(
                self.col(),
                "expected an operator or the end of the formula",
            ));
        }
        Ok(node)
    }

    fn expr(&mut self) -> Result<Node, AlgoError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(err(self.col(), "formula nests too deeply"));
        }
        let mut lhs = self.term()?;
        loop {
            let op = if self.eat('+') {
                Op::Add
            } else if self.eat('-') {
                Op::Sub
            } else {
                break;
            };
            lhs = Node::Bin(op, Box::new(lhs), Box::new(self.term()?));
        }
        self.depth -= 1;
        Ok(lhs)
    }

    fn term(&mut self) -> Result<Node, AlgoError> {
        let mut lhs = self.unary()?;
        loop {
            let op = if self.eat('*') {
                Op::Mul
            } else if self.eat('/') {
                Op::Div
            } else {
                break;
            };
            lhs = Node::Bin(op, Box::new(lhs), Box::new(self.unary()?));
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Node, AlgoError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(err(self.col(), "formula nests too deeply"));
        }
        let node = if self.eat('-') {
            Node::Neg(Box::new(self.unary()?))
        } else if self.eat('+') {
            self.unary()?
        } else {
            let base = self.primary()?;
            if self.eat('^') {
                Node::Bin(Op::Pow, Box::new(base), Box::new(self.unary()?))
            } else {
                base
            }
        };
        self.depth -= 1;
        Ok(node)
    }

    fn primary(&mut self) -> Result<Node, AlgoError> {
        let (tok, col) = self.bump();
        match tok {
            Tok::Num(x) => Ok(Node::Num(x)),
            Tok::Sym('(') => {
                let e = self.expr()?;
                self.expect(')')?;
                Ok(e)
            }
            Tok::Name(name) => {
                if self.eat('(') {
                    let f = Func::named(&name)
                        .ok_or_else(|| err(col, format!("unknown function '{name}'")))?;
                    let mut args = vec![self.expr()?];
                    while self.eat(',') {
                        args.push(self.expr()?);
                    }
                    self.expect(')')?;
                    let (lo, hi) = f.arity();
                    if args.len() < lo || args.len() > hi {
                        let want = if lo == hi {
                            format!("{lo} argument{}", if lo == 1 { "" } else { "s" })
                        } else {
                            format!("at least {lo} argument")
                        };
                        return Err(err(col, format!("{name} takes {want}, got {}", args.len())));
                    }
                    Ok(Node::Call(f, args))
                } else if self.eat('[') {
                    let (tok, c) = self.bump();
                    let k = match tok {
                        Tok::Num(x) if x >= 0.0 && x.fract() == 0.0 && x < 1e9 => x as usize,
                        _ => return Err(err(c, "expected a component index (0, 1, ...)")),
                    };
                    self.expect(']')?;
                    Ok(Node::Name(name, Some(k), col))
                } else {
                    Ok(Node::Name(name, None, col))
                }
            }
            Tok::End => Err(err(col, "expected a number, a name or '(' before the end")),
            Tok::Sym(c) => Err(err(
                col,
                format!("expected a number, a name or '(', found '{c}'"),
            )),
        }
    }
}

/// What the names of a formula refer to.
struct Env<'a> {
    mesh: &'a Mesh,
    domain: Domain,
    /// Attribute components: (values, width, component).
    slots: Vec<(Vec<f64>, usize, usize)>,
    /// Element positions (#elements × 3), made when x, y or z is used.
    xyz: Option<Vec<f64>>,
}

impl Env<'_> {
    fn resolve(&mut self, node: Node) -> Result<Node, AlgoError> {
        Ok(match node {
            Node::Name(name, comp, col) => self.name(&name, comp, col)?,
            Node::Neg(a) => Node::Neg(Box::new(self.resolve(*a)?)),
            Node::Bin(op, a, b) => {
                Node::Bin(op, Box::new(self.resolve(*a)?), Box::new(self.resolve(*b)?))
            }
            Node::Call(f, args) => Node::Call(
                f,
                args.into_iter()
                    .map(|a| self.resolve(a))
                    .collect::<Result<_, _>>()?,
            ),
            other => other,
        })
    }

    fn name(&mut self, name: &str, comp: Option<usize>, col: usize) -> Result<Node, AlgoError> {
        let builtin = matches!(name, "pi" | "e" | "x" | "y" | "z" | "index");
        if builtin && comp.is_some() {
            return Err(err(col, format!("'{name}' is a scalar and takes no [k]")));
        }
        match name {
            "pi" => return Ok(Node::Num(std::f64::consts::PI)),
            "e" => return Ok(Node::Num(std::f64::consts::E)),
            "x" | "y" | "z" => {
                self.positions()?;
                return Ok(Node::Var(Var::Coord((name.as_bytes()[0] - b'x') as usize)));
            }
            "index" => return Ok(Node::Var(Var::Index)),
            _ => {}
        }
        let attr = match self.mesh.attribute(name) {
            Some(a) => a.clone(),
            None if registry::index_of(name).is_some() => {
                compute_attribute(self.mesh, name)?.attribute
            }
            None => {
                return Err(err(
                    col,
                    format!("unknown name '{name}' (not x, y, z, index, pi, e or an attribute)"),
                ));
            }
        };
        if attr.domain != self.domain {
            return Err(err(
                col,
                format!(
                    "attribute '{name}' is per {}, not per {}",
                    attr.domain.name(),
                    self.domain.name()
                ),
            ));
        }
        let n = self.mesh.count(self.domain);
        if attr.width == 0 || attr.values.len() != n * attr.width {
            return Err(AlgoError::InvalidMesh(format!(
                "attribute '{name}' has {} values for {n} elements of width {}",
                attr.values.len(),
                attr.width
            )));
        }
        let k = match comp {
            None if attr.width == 1 => 0,
            None => {
                return Err(err(
                    col,
                    format!(
                        "attribute '{name}' has {} components; write {name}[k]",
                        attr.width
                    ),
                ));
            }
            Some(k) if k < attr.width => k,
            Some(k) => {
                return Err(err(
                    col,
                    format!(
                        "attribute '{name}' has {} components, so [{k}] is out of range",
                        attr.width
                    ),
                ));
            }
        };
        self.slots.push((attr.values, attr.width, k));
        Ok(Node::Var(Var::Slot(self.slots.len() - 1)))
    }

    /// Element positions as #elements × 3: vertex positions or the element centroids.
    fn positions(&mut self) -> Result<(), AlgoError> {
        if self.xyz.is_some() {
            return Ok(());
        }
        let (values, width) = match self.domain {
            _ if self.mesh.count(self.domain) == 0 => (Vec::new(), 3),
            Domain::Vertex => (self.mesh.vertices.clone(), self.mesh.dim),
            Domain::Face => {
                let a = compute_attribute(self.mesh, "face_centroid")?.attribute;
                (a.values, a.width)
            }
            Domain::Voxel => {
                let a = compute_attribute(self.mesh, "voxel_centroid")?.attribute;
                (a.values, a.width)
            }
        };
        let mut xyz = vec![0.0; values.len() / width * 3];
        for (out, p) in xyz.chunks_exact_mut(3).zip(values.chunks_exact(width)) {
            out[..width].copy_from_slice(p);
        }
        self.xyz = Some(xyz);
        Ok(())
    }
}

fn eval(node: &Node, i: usize, env: &Env) -> f64 {
    match node {
        Node::Num(x) => *x,
        Node::Var(Var::Index) => i as f64,
        Node::Var(Var::Coord(c)) => env.xyz.as_ref().map_or(0.0, |x| x[3 * i + c]),
        Node::Var(Var::Slot(s)) => {
            let (values, width, k) = &env.slots[*s];
            values[i * width + k]
        }
        Node::Neg(a) => -eval(a, i, env),
        Node::Bin(op, a, b) => {
            let (a, b) = (eval(a, i, env), eval(b, i, env));
            match op {
                Op::Add => a + b,
                Op::Sub => a - b,
                Op::Mul => a * b,
                Op::Div => a / b,
                Op::Pow => a.powf(b),
            }
        }
        Node::Call(f, args) => {
            let x = eval(&args[0], i, env);
            let y = || eval(&args[1], i, env);
            match f {
                Func::Sin => x.sin(),
                Func::Cos => x.cos(),
                Func::Tan => x.tan(),
                Func::Asin => x.asin(),
                Func::Acos => x.acos(),
                Func::Atan => x.atan(),
                Func::Atan2 => x.atan2(y()),
                Func::Sqrt => x.sqrt(),
                Func::Abs => x.abs(),
                Func::Exp => x.exp(),
                Func::Log => x.ln(),
                Func::Floor => x.floor(),
                Func::Ceil => x.ceil(),
                Func::Pow => x.powf(y()),
                Func::Min => args[1..].iter().fold(x, |m, a| m.min(eval(a, i, env))),
                Func::Max => args[1..].iter().fold(x, |m, a| m.max(eval(a, i, env))),
            }
        }
        Node::Name(..) => f64::NAN, // resolved before evaluation
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(src: &str) -> Result<f64, AlgoError> {
        let mesh = Mesh {
            vertices: vec![1.0, 2.0, 3.0],
            ..Mesh::empty(3)
        };
        formula_attribute(&mesh, Domain::Vertex, src).map(|a| a.values[0])
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(value("1 + 2 * 3").unwrap(), 7.0);
        assert_eq!(value("-2^2").unwrap(), -4.0);
        assert_eq!(value("2^3^2").unwrap(), 512.0);
        assert_eq!(value("2^-1").unwrap(), 0.5);
        assert_eq!(value("8 / 4 / 2").unwrap(), 1.0);
        assert_eq!(value("1e-3 * 1E3 + .5").unwrap(), 1.5);
        assert_eq!(value("x + 10*y + 100*z + index").unwrap(), 321.0);
    }

    #[test]
    fn errors_carry_columns() {
        assert_eq!(
            value("(1+2").unwrap_err().to_string(),
            "formula:5: expected ')'"
        );
        assert_eq!(
            value("").unwrap_err().to_string(),
            "formula:1: expected a number, a name or '(' before the end"
        );
        assert!(
            value("1 2")
                .unwrap_err()
                .to_string()
                .starts_with("formula:3:")
        );
        assert!(
            value("foo(1)")
                .unwrap_err()
                .to_string()
                .contains("unknown function 'foo'")
        );
        assert!(
            value("sin(1, 2)")
                .unwrap_err()
                .to_string()
                .contains("sin takes 1 argument, got 2")
        );
        assert!(
            value("1 $ 2")
                .unwrap_err()
                .to_string()
                .starts_with("formula:3: unexpected character")
        );
        assert!(
            value(&"(".repeat(10_000))
                .unwrap_err()
                .to_string()
                .contains("too deeply")
        );
        assert!(
            value(&"-".repeat(10_000))
                .unwrap_err()
                .to_string()
                .contains("too deeply")
        );
    }
}

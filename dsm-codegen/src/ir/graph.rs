//! The expression DAG. Every node is hash-consed: building an expression that already exists
//! returns the existing node, so equal subexpressions are one node by construction (the
//! basis of common-subexpression elimination). Constructors fold constants and canonicalise
//! sums and products (flattened, sorted, like terms collected), so specialisation by
//! substitution simplifies as it goes.

use std::collections::HashMap;

/// Index of a node in a [`Graph`].
pub type Id = u32;

/// The transcendental and algebraic functions the kernels may call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    Sqrt,
    Exp,
    Expm1,
    Sin,
    Cos,
    Sinh,
    Cosh,
    Abs,
    /// Real part (the identity on real values); for branch choices in complex kernels.
    Re,
    /// Complex conjugate (the identity on real values).
    Conj,
    /// The identity, bound to its own `let`: sums and products are not flattened through it,
    /// so a factor shared by several entries (`F s1`, `1/den`) is computed once, in the
    /// order the plan chose (LLVM does not reassociate).
    Bind,
}

impl Func {
    /// The function's name, as in the formula source and in Rust (`x.sqrt()`).
    pub fn name(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt",
            Func::Exp => "exp",
            Func::Expm1 => "exp_m1",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Abs => "abs",
            Func::Re => "re",
            Func::Conj => "conj",
            Func::Bind => "bind",
        }
    }

    /// Parses a formula-source function name.
    pub fn from_name(name: &str) -> Option<Func> {
        Some(match name {
            "sqrt" => Func::Sqrt,
            "exp" => Func::Exp,
            "exp_m1" | "expm1" => Func::Expm1,
            "sin" => Func::Sin,
            "cos" => Func::Cos,
            "sinh" => Func::Sinh,
            "cosh" => Func::Cosh,
            "abs" => Func::Abs,
            "re" => Func::Re,
            "conj" => Func::Conj,
            _ => return None,
        })
    }

    /// Whether a call costs a libm transcendental (for the cost report in headers).
    pub fn is_transcendental(self) -> bool {
        !matches!(
            self,
            Func::Abs | Func::Sqrt | Func::Re | Func::Conj | Func::Bind
        )
    }

    pub fn eval(self, x: f64) -> f64 {
        match self {
            Func::Sqrt => x.sqrt(),
            Func::Exp => x.exp(),
            Func::Expm1 => x.exp_m1(),
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Sinh => x.sinh(),
            Func::Cosh => x.cosh(),
            Func::Abs => x.abs(),
            Func::Re | Func::Conj | Func::Bind => x,
        }
    }
}

/// A node of the DAG.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, stored by its bits so that nodes can be hashed.
    Const(u64),
    /// A named input or intermediate symbol.
    Sym(String),
    /// A sum of at least two terms, sorted.
    Add(Vec<Id>),
    /// A product of at least two factors, sorted; at most one constant, first.
    Mul(Vec<Id>),
    /// An integer power (negative for division), never 0 or 1.
    Pow(Id, i32),
    /// A function call.
    Call(Func, Id),
    /// `if lhs >= rhs { then } else { otherwise }`: a branch-free select.
    SelectGe(Id, Id, Id, Id),
    /// `x.copysign(sign)`.
    CopySign(Id, Id),
}

/// The hash-consed DAG.
#[derive(Debug, Default, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, Id>,
}

impl Graph {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn node(&self, id: Id) -> &Node {
        &self.nodes[id as usize]
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    fn intern(&mut self, n: Node) -> Id {
        if let Some(&id) = self.index.get(&n) {
            return id;
        }
        let id = self.nodes.len() as Id;
        self.nodes.push(n.clone());
        self.index.insert(n, id);
        id
    }

    pub fn constant(&mut self, v: f64) -> Id {
        // -0.0 and 0.0 are one constant.
        let v = if v == 0.0 { 0.0 } else { v };
        self.intern(Node::Const(v.to_bits()))
    }

    pub fn sym(&mut self, name: &str) -> Id {
        self.intern(Node::Sym(name.to_string()))
    }

    pub fn const_value(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(b) => Some(f64::from_bits(*b)),
            _ => None,
        }
    }

    /// Splits a term into its constant coefficient and the rest (`None` for a pure constant).
    fn split_coefficient(&self, id: Id) -> (f64, Option<Id>) {
        match self.node(id) {
            Node::Const(b) => (f64::from_bits(*b), None),
            Node::Mul(fs) => match self.const_value(fs[0]) {
                Some(c) => {
                    let rest = fs[1..].to_vec();
                    (c, Some(self.lookup_mul(rest)))
                }
                None => (1.0, Some(id)),
            },
            _ => (1.0, Some(id)),
        }
    }

    /// The id of a product that must already exist (the rest of an existing product).
    fn lookup_mul(&self, fs: Vec<Id>) -> Id {
        if fs.len() == 1 {
            return fs[0];
        }
        // The tail of a canonical product is itself canonical; it was interned when the
        // product was built (see `mul`).
        self.index[&Node::Mul(fs)]
    }

    pub fn add(&mut self, terms: &[Id]) -> Id {
        let mut flat = Vec::new();
        for &t in terms {
            match self.node(t) {
                Node::Add(ts) => flat.extend_from_slice(ts),
                _ => flat.push(t),
            }
        }
        // Collect like terms: coefficient * rest.
        let mut constant = 0.0;
        let mut order: Vec<Id> = Vec::new();
        let mut coef: HashMap<Id, f64> = HashMap::new();
        for t in flat {
            match self.split_coefficient(t) {
                (c, None) => constant += c,
                (c, Some(rest)) => {
                    let e = coef.entry(rest).or_insert_with(|| {
                        order.push(rest);
                        0.0
                    });
                    *e += c;
                }
            }
        }
        let mut out = Vec::new();
        for rest in order {
            let c = coef[&rest];
            if c != 0.0 {
                let k = self.constant(c);
                out.push(self.mul(&[k, rest]));
            }
        }
        if constant != 0.0 {
            out.push(self.constant(constant));
        }
        match out.len() {
            0 => self.constant(0.0),
            1 => out[0],
            _ => {
                out.sort_unstable();
                self.intern(Node::Add(out))
            }
        }
    }

    pub fn mul(&mut self, factors: &[Id]) -> Id {
        let mut constant = 1.0;
        let mut powers: Vec<(Id, i32)> = Vec::new();
        let mut stack: Vec<(Id, i32)> = factors.iter().map(|&f| (f, 1)).collect();
        while let Some((f, e)) = stack.pop() {
            match self.node(f).clone() {
                Node::Const(b) => constant *= f64::from_bits(b).powi(e),
                Node::Mul(fs) => stack.extend(fs.into_iter().map(|g| (g, e))),
                Node::Pow(base, k) => stack.push((base, k * e)),
                _ => match powers.iter_mut().find(|(b, _)| *b == f) {
                    Some(p) => p.1 += e,
                    None => powers.push((f, e)),
                },
            }
        }
        if constant == 0.0 {
            return self.constant(0.0);
        }
        let mut out: Vec<Id> = powers
            .into_iter()
            .filter(|&(_, e)| e != 0)
            .map(|(b, e)| self.pow_raw(b, e))
            .collect();
        out.sort_unstable();
        if out.is_empty() {
            return self.constant(constant);
        }
        if constant != 1.0 {
            // Intern the non-constant tail so that `split_coefficient` can find it.
            let tail = if out.len() == 1 {
                out[0]
            } else {
                self.intern(Node::Mul(out.clone()))
            };
            let _ = tail;
            let k = self.constant(constant);
            out.insert(0, k);
            return self.intern(Node::Mul(out));
        }
        if out.len() == 1 {
            out[0]
        } else {
            self.intern(Node::Mul(out))
        }
    }

    fn pow_raw(&mut self, base: Id, e: i32) -> Id {
        if e == 1 {
            base
        } else {
            self.intern(Node::Pow(base, e))
        }
    }

    pub fn pow(&mut self, base: Id, e: i32) -> Id {
        if e == 0 {
            return self.constant(1.0);
        }
        self.mul_pow(base, e)
    }

    fn mul_pow(&mut self, base: Id, e: i32) -> Id {
        if let Some(c) = self.const_value(base) {
            return self.constant(c.powi(e));
        }
        match self.node(base).clone() {
            Node::Pow(b, k) => self.pow(b, k * e),
            Node::Mul(fs) => {
                let parts: Vec<Id> = fs.iter().map(|&f| self.pow(f, e)).collect();
                self.mul(&parts)
            }
            _ => self.pow_raw(base, e),
        }
    }

    pub fn neg(&mut self, x: Id) -> Id {
        let m = self.constant(-1.0);
        self.mul(&[m, x])
    }

    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        let nb = self.neg(b);
        self.add(&[a, nb])
    }

    pub fn div(&mut self, a: Id, b: Id) -> Id {
        let ib = self.pow(b, -1);
        self.mul(&[a, ib])
    }

    pub fn call(&mut self, f: Func, x: Id) -> Id {
        if let Some(c) = self.const_value(x) {
            return self.constant(f.eval(c));
        }
        self.intern(Node::Call(f, x))
    }

    pub fn select_ge(&mut self, lhs: Id, rhs: Id, then: Id, otherwise: Id) -> Id {
        if then == otherwise {
            return then;
        }
        self.intern(Node::SelectGe(lhs, rhs, then, otherwise))
    }

    pub fn copysign(&mut self, x: Id, sign: Id) -> Id {
        self.intern(Node::CopySign(x, sign))
    }

    /// Rebuilds `root` with the symbols in `subst` replaced, simplifying as it goes.
    pub fn substitute(&mut self, root: Id, subst: &HashMap<String, Id>) -> Id {
        let mut memo = HashMap::new();
        self.subst_rec(root, subst, &mut memo)
    }

    fn subst_rec(&mut self, id: Id, subst: &HashMap<String, Id>, memo: &mut HashMap<Id, Id>) -> Id {
        if let Some(&r) = memo.get(&id) {
            return r;
        }
        let r = match self.node(id).clone() {
            Node::Const(_) => id,
            Node::Sym(s) => subst.get(&s).copied().unwrap_or(id),
            Node::Add(ts) => {
                let ts: Vec<Id> = ts.iter().map(|&t| self.subst_rec(t, subst, memo)).collect();
                self.add(&ts)
            }
            Node::Mul(fs) => {
                let fs: Vec<Id> = fs.iter().map(|&t| self.subst_rec(t, subst, memo)).collect();
                self.mul(&fs)
            }
            Node::Pow(b, e) => {
                let b = self.subst_rec(b, subst, memo);
                self.pow(b, e)
            }
            Node::Call(f, x) => {
                let x = self.subst_rec(x, subst, memo);
                self.call(f, x)
            }
            Node::SelectGe(a, b, t, o) => {
                let a = self.subst_rec(a, subst, memo);
                let b = self.subst_rec(b, subst, memo);
                let t = self.subst_rec(t, subst, memo);
                let o = self.subst_rec(o, subst, memo);
                self.select_ge(a, b, t, o)
            }
            Node::CopySign(x, s) => {
                let x = self.subst_rec(x, subst, memo);
                let s = self.subst_rec(s, subst, memo);
                self.copysign(x, s)
            }
        };
        memo.insert(id, r);
        r
    }

    /// Rebuilds `root` with whole nodes replaced (`map` from node to replacement).
    pub fn replace_nodes(&mut self, root: Id, map: &HashMap<Id, Id>) -> Id {
        let mut memo: HashMap<Id, Id> = map.clone();
        self.subst_rec(root, &HashMap::new(), &mut memo)
    }

    /// Evaluates `root` numerically in f64 with the given symbol values.
    pub fn eval(&self, root: Id, env: &HashMap<String, f64>) -> Result<f64, String> {
        let mut memo = HashMap::new();
        self.eval_rec(root, env, &mut memo)
    }

    fn eval_rec(
        &self,
        id: Id,
        env: &HashMap<String, f64>,
        memo: &mut HashMap<Id, f64>,
    ) -> Result<f64, String> {
        if let Some(&v) = memo.get(&id) {
            return Ok(v);
        }
        let v = match self.node(id) {
            Node::Const(b) => f64::from_bits(*b),
            Node::Sym(s) => *env
                .get(s)
                .ok_or_else(|| format!("no value for symbol `{s}`"))?,
            Node::Add(ts) => {
                let mut acc = 0.0;
                for &t in ts {
                    acc += self.eval_rec(t, env, memo)?;
                }
                acc
            }
            Node::Mul(fs) => {
                let mut acc = 1.0;
                for &f in fs {
                    acc *= self.eval_rec(f, env, memo)?;
                }
                acc
            }
            Node::Pow(b, e) => self.eval_rec(*b, env, memo)?.powi(*e),
            Node::Call(f, x) => f.eval(self.eval_rec(*x, env, memo)?),
            Node::SelectGe(a, b, t, o) => {
                if self.eval_rec(*a, env, memo)? >= self.eval_rec(*b, env, memo)? {
                    self.eval_rec(*t, env, memo)?
                } else {
                    self.eval_rec(*o, env, memo)?
                }
            }
            Node::CopySign(x, s) => self
                .eval_rec(*x, env, memo)?
                .copysign(self.eval_rec(*s, env, memo)?),
        };
        memo.insert(id, v);
        Ok(v)
    }

    /// The children of a node.
    pub fn children(&self, id: Id) -> Vec<Id> {
        match self.node(id) {
            Node::Const(_) | Node::Sym(_) => vec![],
            Node::Add(v) | Node::Mul(v) => v.clone(),
            Node::Pow(b, _) => vec![*b],
            Node::Call(_, x) => vec![*x],
            Node::SelectGe(a, b, t, o) => vec![*a, *b, *t, *o],
            Node::CopySign(x, s) => vec![*x, *s],
        }
    }

    /// Whether the symbol `name` occurs below `root`.
    pub fn depends_on(&self, root: Id, name: &str) -> bool {
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![root];
        while let Some(id) = stack.pop() {
            if !seen.insert(id) {
                continue;
            }
            if let Node::Sym(s) = self.node(id) {
                if s == name {
                    return true;
                }
            }
            stack.extend(self.children(id));
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bind_is_the_identity_and_keeps_its_product_whole() {
        let mut g = Graph::new();
        let (x, y, z) = (g.sym("x"), g.sym("y"), g.sym("z"));
        let xy = g.mul(&[x, y]);
        let b = g.call(Func::Bind, xy);
        let p = g.mul(&[b, z]);
        // Not flattened into `x y z`: the bound product is one factor.
        assert!(matches!(g.node(p), Node::Mul(fs) if fs.len() == 2 && fs.contains(&b)));
        let env: HashMap<String, f64> =
            [("x".into(), 3.0), ("y".into(), 5.0), ("z".into(), 7.0)].into();
        assert_eq!(g.eval(p, &env), Ok(105.0));
        assert!(!Func::Bind.is_transcendental());
    }

    #[test]
    fn hash_consing_makes_equal_expressions_one_node() {
        let mut g = Graph::new();
        let (x, y) = (g.sym("x"), g.sym("y"));
        let a = g.add(&[x, y]);
        let b = g.add(&[y, x]);
        assert_eq!(a, b);
        let p = g.mul(&[a, x]);
        let q = g.mul(&[x, b]);
        assert_eq!(p, q);
    }

    #[test]
    fn folding_collects_like_terms_and_powers() {
        let mut g = Graph::new();
        let x = g.sym("x");
        let two = g.constant(2.0);
        let x2 = g.mul(&[two, x]);
        let s = g.sub(x2, x);
        assert_eq!(s, x);
        let xx = g.mul(&[x, x]);
        assert_eq!(g.node(xx), &Node::Pow(x, 2));
        let one = g.div(xx, xx);
        assert_eq!(g.const_value(one), Some(1.0));
        let zero = g.sub(x, x);
        assert_eq!(g.const_value(zero), Some(0.0));
    }

    #[test]
    fn substitution_folds_constants() {
        let mut g = Graph::new();
        let (x, y) = (g.sym("x"), g.sym("y"));
        let xy = g.mul(&[x, y]);
        let e = g.add(&[xy, x]);
        let zero = g.constant(0.0);
        let s = g.substitute(e, &[("y".to_string(), zero)].into_iter().collect());
        assert_eq!(s, x);
    }

    #[test]
    fn evaluation_matches_arithmetic() {
        let mut g = Graph::new();
        let (x, y) = (g.sym("x"), g.sym("y"));
        let c = g.call(Func::Cosh, x);
        let q = g.div(c, y);
        let env = [("x".to_string(), 0.5), ("y".to_string(), 3.0)]
            .into_iter()
            .collect();
        assert!((g.eval(q, &env).unwrap() - 0.5f64.cosh() / 3.0).abs() < 1e-15);
    }
}

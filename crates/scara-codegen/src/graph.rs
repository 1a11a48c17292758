//! The expression graph a generated function is built in: every value one
//! node, made once (a node asked for twice is the same node), constants
//! folded as the node is made, so that the structural zeros and ones of a
//! robot never become operations.
//!
//! Nodes are numbered in the order they are made, which is an order in
//! which every operand comes before its use: the emitters print them in that
//! order, so that the same robot always gives the same text. The map that
//! finds an existing node is only looked up, never iterated.

use std::collections::HashMap;

/// A node of the graph, by its number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Id(pub u32);

/// An argument array of a generated function that is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Input {
    /// q.
    Position,
    /// q̇.
    Velocity,
    /// q̈.
    Acceleration,
    /// τ.
    Torque,
}

/// One value of the graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Node {
    /// A constant, by its bits (so that it can be hashed).
    Constant(u64),
    /// Entry `index` of an input array.
    Input(Input, usize),
    /// sin of joint `index`'s q.
    Sin(usize),
    /// cos of joint `index`'s q.
    Cos(usize),
    Add(Id, Id),
    Sub(Id, Id),
    Mul(Id, Id),
    Div(Id, Id),
    Neg(Id),
    /// The Coulomb torque at speed `x`: the first constant moving forward,
    /// the second moving back, 0 at rest.
    Coulomb(Id, u64, u64),
}

impl Node {
    /// The nodes this one reads.
    pub(crate) fn operands(&self) -> impl Iterator<Item = Id> {
        let (a, b) = match *self {
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => (Some(a), Some(b)),
            Node::Neg(a) | Node::Coulomb(a, ..) => (Some(a), None),
            Node::Constant(_) | Node::Input(..) | Node::Sin(_) | Node::Cos(_) => (None, None),
        };
        a.into_iter().chain(b)
    }
}

/// The graph of one generated function, and the section (a comment such as
/// `link 1 "j2": angular velocity`) each node was made in.
#[derive(Debug, Default)]
pub(crate) struct Graph {
    nodes: Vec<Node>,
    section_of: Vec<u32>,
    sections: Vec<String>,
    index: HashMap<Node, Id>,
    /// Whether every operation is made as asked, nothing folded or shared:
    /// the recursion as a loop over links runs it.
    verbatim: bool,
}

impl Graph {
    pub(crate) fn new() -> Self {
        Graph::default()
    }

    /// A graph that folds and shares nothing, for counting what the
    /// recursion costs unspecialised.
    pub(crate) fn verbatim() -> Self {
        Graph { verbatim: true, ..Graph::default() }
    }

    /// Whether the graph folds and shares nothing.
    pub(crate) fn is_verbatim(&self) -> bool {
        self.verbatim
    }

    /// Nodes made from now on belong to `title`, until the next section.
    pub(crate) fn section(&mut self, title: impl Into<String>) {
        self.sections.push(title.into());
    }

    pub(crate) fn node(&self, id: Id) -> Node {
        self.nodes[id.0 as usize]
    }

    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The title of the section node `id` was made in.
    pub(crate) fn section_title(&self, id: Id) -> Option<&str> {
        let at = self.section_of[id.0 as usize];
        (at > 0).then(|| self.sections[at as usize - 1].as_str())
    }

    /// The number of the section node `id` was made in (0 before any).
    pub(crate) fn section_number(&self, id: Id) -> u32 {
        self.section_of[id.0 as usize]
    }

    /// The node, made if it is new.
    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = self.push(node);
        self.index.insert(node, id);
        id
    }

    /// A new node, whether or not the same was made before (a verbatim
    /// graph's operations: never looked up, so never indexed).
    fn push(&mut self, node: Node) -> Id {
        let id = Id(u32::try_from(self.nodes.len()).expect("fewer than 2³² nodes"));
        self.nodes.push(node);
        self.section_of.push(u32::try_from(self.sections.len()).expect("fewer than 2³² sections"));
        id
    }

    /// The node `node`, if it was made.
    pub(crate) fn find(&self, node: Node) -> Option<Id> {
        self.index.get(&node).copied()
    }

    /// The constant value of `id`, if it is one.
    pub(crate) fn constant_value(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Constant(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    pub(crate) fn constant(&mut self, value: f64) -> Id {
        // −0 and 0 are one constant: no generated function distinguishes them.
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Constant(value.to_bits()))
    }

    pub(crate) fn zero(&mut self) -> Id {
        self.constant(0.0)
    }

    pub(crate) fn input(&mut self, input: Input, index: usize) -> Id {
        self.intern(Node::Input(input, index))
    }

    pub(crate) fn sin(&mut self, joint: usize) -> Id {
        self.intern(Node::Sin(joint))
    }

    pub(crate) fn cos(&mut self, joint: usize) -> Id {
        self.intern(Node::Cos(joint))
    }

    fn is(&self, id: Id, value: f64) -> bool {
        self.constant_value(id) == Some(value)
    }

    /// (d, y) of a sum d + y or a difference y − d of a constant d (as −d).
    fn offset(&self, id: Id) -> Option<(f64, Id)> {
        match self.node(id) {
            Node::Add(a, b) => match (self.constant_value(a), self.constant_value(b)) {
                (Some(d), None) => Some((d, b)),
                (None, Some(d)) => Some((d, a)),
                _ => None,
            },
            Node::Sub(a, b) => self.constant_value(b).map(|d| (-d, a)),
            _ => None,
        }
    }

    /// (c, x) of a product c·x of a constant, (1, x) of anything else.
    fn scaled(&self, id: Id) -> Option<(f64, Id)> {
        match self.node(id) {
            Node::Mul(c, x) => Some(self.constant_value(c).map_or((1.0, id), |c| (c, x))),
            Node::Constant(_) => None,
            _ => Some((1.0, id)),
        }
    }

    /// c·x ± d·x as (c ± d)·x (`sign` ±1), if a and b are multiples of one x.
    fn combined(&mut self, a: Id, b: Id, sign: f64) -> Option<Id> {
        let ((c, x), (d, y)) = (self.scaled(a)?, self.scaled(b)?);
        if x != y {
            return None;
        }
        let factor = self.constant(c + sign * d);
        Some(self.mul(factor, x))
    }

    fn negated(&self, id: Id) -> Option<Id> {
        match self.node(id) {
            Node::Neg(a) => Some(a),
            _ => None,
        }
    }

    pub(crate) fn neg(&mut self, a: Id) -> Id {
        if self.verbatim {
            return self.push(Node::Neg(a));
        }
        if let Some(v) = self.constant_value(a) {
            return self.constant(-v);
        }
        match self.node(a) {
            Node::Neg(x) => x,
            Node::Sub(x, y) => self.intern(Node::Sub(y, x)),
            _ => self.intern(Node::Neg(a)),
        }
    }

    pub(crate) fn add(&mut self, a: Id, b: Id) -> Id {
        if self.verbatim {
            return self.push(Node::Add(a, b));
        }
        // c + (d + y) is (c + d) + y.
        let (c, other) = match (self.constant_value(a), self.constant_value(b)) {
            (Some(c), None) => (Some(c), b),
            (None, Some(c)) => (Some(c), a),
            _ => (None, a),
        };
        if let (Some(c), Some((d, y))) = (c, self.offset(other)) {
            let sum = self.constant(c + d);
            return self.add(sum, y);
        }
        match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(0.0), None) => return b,
            (None, Some(0.0)) => return a,
            // x + (−c) is x − c, read as it is meant.
            (None, Some(y)) if y < 0.0 => {
                let c = self.constant(-y);
                return self.sub(a, c);
            }
            (Some(x), None) if x < 0.0 => {
                let c = self.constant(-x);
                return self.sub(b, c);
            }
            _ => {}
        }
        match (self.negated(a), self.negated(b)) {
            (Some(x), Some(y)) => {
                let sum = self.add(x, y);
                self.neg(sum)
            }
            (None, Some(y)) => self.sub(a, y),
            (Some(x), None) => self.sub(b, x),
            (None, None) => {
                if let Some(sum) = self.combined(a, b, 1.0) {
                    return sum;
                }
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Add(a, b))
            }
        }
    }

    pub(crate) fn sub(&mut self, a: Id, b: Id) -> Id {
        if self.verbatim {
            return self.push(Node::Sub(a, b));
        }
        // (d + y) − c is (d − c) + y; c − (d + y) is (c − d) − y.
        match (self.constant_value(a), self.constant_value(b)) {
            (None, Some(c)) => {
                if let Some((d, y)) = self.offset(a) {
                    let sum = self.constant(d - c);
                    return self.add(sum, y);
                }
            }
            (Some(c), None) => {
                if let Some((d, y)) = self.offset(b) {
                    let difference = self.constant(c - d);
                    return self.sub(difference, y);
                }
            }
            _ => {}
        }
        if a == b {
            return self.zero();
        }
        match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x - y),
            (Some(0.0), None) => return self.neg(b),
            (None, Some(0.0)) => return a,
            (None, Some(y)) if y < 0.0 => {
                let c = self.constant(-y);
                return self.add(a, c);
            }
            _ => {}
        }
        match (self.negated(a), self.negated(b)) {
            (_, Some(y)) => self.add(a, y),
            (Some(x), None) => {
                let sum = self.add(x, b);
                self.neg(sum)
            }
            (None, None) => self.combined(a, b, -1.0).unwrap_or_else(|| self.intern(Node::Sub(a, b))),
        }
    }

    /// a·b, with constants multiplied out and signs drawn out into a
    /// negation, so that m·x and −m·x are one product.
    pub(crate) fn mul(&mut self, a: Id, b: Id) -> Id {
        if self.verbatim {
            return self.push(Node::Mul(a, b));
        }
        let (a, b) = match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x * y),
            (None, Some(_)) => (b, a),
            _ => (a, b),
        };
        if let Some(x) = self.constant_value(a) {
            if x == 0.0 {
                return self.zero();
            }
            if x == 1.0 {
                return b;
            }
            if x < 0.0 {
                let positive = self.constant(-x);
                let product = self.mul(positive, b);
                return self.neg(product);
            }
            // c·(d·y) is (c d)·y.
            if let Node::Mul(inner, y) = self.node(b) {
                if let Some(d) = self.constant_value(inner) {
                    let cd = self.constant(x * d);
                    return self.mul(cd, y);
                }
            }
        }
        match (self.negated(a), self.negated(b)) {
            (Some(x), Some(y)) => self.mul(x, y),
            (Some(x), None) => {
                let product = self.mul(x, b);
                self.neg(product)
            }
            (None, Some(y)) => {
                let product = self.mul(a, y);
                self.neg(product)
            }
            (None, None) => {
                // A constant first, otherwise the operands in order.
                let (a, b) = if self.constant_value(a).is_some() || a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Mul(a, b))
            }
        }
    }

    /// a / b (b never a constant zero in the algorithms that divide).
    pub(crate) fn div(&mut self, a: Id, b: Id) -> Id {
        if self.verbatim {
            return self.push(Node::Div(a, b));
        }
        if self.is(b, 1.0) {
            return a;
        }
        match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x / y),
            (Some(0.0), None) => return self.zero(),
            (None, Some(y)) => {
                let inverse = self.constant(1.0 / y);
                return self.mul(inverse, a);
            }
            _ => {}
        }
        self.intern(Node::Div(a, b))
    }

    /// The Coulomb torque at speed `x`: `forward` when x > 0, `back` when x < 0, 0 at rest.
    pub(crate) fn coulomb(&mut self, x: Id, [forward, back]: [f64; 2]) -> Id {
        if forward == 0.0 && back == 0.0 {
            return self.zero();
        }
        if let Some(v) = self.constant_value(x) {
            let value = if v > 0.0 {
                forward
            } else if v < 0.0 {
                back
            } else {
                0.0
            };
            return self.constant(value);
        }
        self.intern(Node::Coulomb(x, forward.to_bits(), back.to_bits()))
    }

    /// Σ aᵢ·bᵢ.
    pub(crate) fn dot(&mut self, a: &[Id], b: &[Id]) -> Id {
        let mut sum = None;
        for (&x, &y) in a.iter().zip(b) {
            let product = self.mul(x, y);
            sum = Some(match sum {
                Some(s) => self.add(s, product),
                None => product,
            });
        }
        sum.unwrap_or_else(|| self.zero())
    }

    /// Which nodes the outputs need, by number: dead code is what is not.
    pub(crate) fn live(&self, outputs: impl IntoIterator<Item = Id>) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        for id in outputs {
            live[id.0 as usize] = true;
        }
        // Operands come before their uses, so one pass from the end reaches them all.
        for at in (0..self.nodes.len()).rev() {
            if live[at] {
                for operand in self.nodes[at].operands() {
                    live[operand.0 as usize] = true;
                }
            }
        }
        live
    }
}

impl Graph {
    /// The constants the nodes marked `live` write, those of Coulomb terms included.
    pub(crate) fn constants<'a>(&'a self, live: &'a [bool]) -> impl Iterator<Item = f64> + 'a {
        self.nodes.iter().zip(live).filter(|(_, &l)| l).flat_map(|(node, _)| {
            let bits = match *node {
                Node::Constant(bits) => [Some(bits), None],
                Node::Coulomb(_, forward, back) => [Some(forward), Some(back)],
                _ => [None, None],
            };
            bits.into_iter().flatten().map(f64::from_bits)
        })
    }
}

/// The operations of one generated function, as counted on its graph after
/// folding, sharing and dead-code removal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Additions and subtractions.
    pub additions: usize,
    /// Multiplications.
    pub multiplications: usize,
    /// Divisions.
    pub divisions: usize,
    /// Negations (a sign flip, often merged into an addition by the compiler).
    pub negations: usize,
    /// Sines.
    pub sines: usize,
    /// Cosines.
    pub cosines: usize,
    /// Coulomb friction terms: two comparisons and a selection each.
    pub selections: usize,
}

impl Counts {
    /// Every arithmetic operation counted, sines and cosines as one each.
    pub fn total(&self) -> usize {
        self.additions
            + self.multiplications
            + self.divisions
            + self.negations
            + self.sines
            + self.cosines
            + self.selections
    }
}

impl Graph {
    /// The operations that the nodes marked `live` take.
    pub(crate) fn counts(&self, live: &[bool]) -> Counts {
        let mut counts = Counts::default();
        for (node, _) in self.nodes.iter().zip(live).filter(|(_, &l)| l) {
            match node {
                Node::Add(..) | Node::Sub(..) => counts.additions += 1,
                Node::Mul(..) => counts.multiplications += 1,
                Node::Div(..) => counts.divisions += 1,
                Node::Neg(_) => counts.negations += 1,
                Node::Sin(_) => counts.sines += 1,
                Node::Cos(_) => counts.cosines += 1,
                Node::Coulomb(..) => counts.selections += 1,
                Node::Constant(_) | Node::Input(..) => {}
            }
        }
        counts
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folds_what_is_known() {
        let mut g = Graph::new();
        let x = g.input(Input::Position, 0);
        let (zero, one, two, three) = (g.zero(), g.constant(1.0), g.constant(2.0), g.constant(3.0));
        // Constants summed across a sum: 2 + (3 + x) and (x + 3) − 1 are 5 + x and 2 + x.
        let three_x = g.add(three, x);
        let five = g.constant(5.0);
        assert_eq!(g.add(two, three_x), g.add(five, x));
        assert_eq!(g.sub(three_x, one), g.add(x, two));
        assert_eq!(g.mul(x, zero), zero);
        assert_eq!(g.mul(one, x), x);
        assert_eq!(g.add(x, zero), x);
        assert_eq!(g.sub(x, x), zero);
        let minus = g.neg(x);
        assert_eq!(g.neg(minus), x);
        assert_eq!(g.add(two, three), g.constant(5.0));
        let two_x = g.mul(two, x);
        let six_x = g.mul(three, two_x);
        let six = g.constant(6.0);
        assert_eq!(six_x, g.mul(x, six));
        // −2·x is the negation of 2·x, one product.
        let minus_two = g.constant(-2.0);
        assert_eq!(g.mul(minus_two, x), g.neg(two_x));
        // 6·x + 2·x and 6·x − 2·x are one product each, 2·x − 6·x a negated one.
        let (eight, four) = (g.constant(8.0), g.constant(4.0));
        assert_eq!(g.add(six_x, two_x), g.mul(eight, x));
        assert_eq!(g.sub(six_x, two_x), g.mul(four, x));
        let four_x = g.mul(four, x);
        assert_eq!(g.sub(two_x, six_x), g.neg(four_x));
        assert_eq!(g.sub(two_x, x), x);
        // a + b and b + a are one node.
        let y = g.input(Input::Velocity, 1);
        assert_eq!(g.add(x, y), g.add(y, x));
        assert_eq!(g.add(x, minus), zero);
        let no_friction = g.coulomb(y, [0.0, 0.0]);
        assert_eq!(no_friction, zero);
    }

    #[test]
    fn dead_code_is_not_live() {
        let mut g = Graph::new();
        let x = g.input(Input::Position, 0);
        let y = g.input(Input::Position, 1);
        let used = g.mul(x, y);
        let unused = g.add(x, y);
        let live = g.live([used]);
        assert!(live[used.0 as usize] && live[x.0 as usize] && !live[unused.0 as usize]);
        assert_eq!(g.counts(&live), Counts { multiplications: 1, ..Counts::default() });
    }
}

//! Common-subexpression elimination.
//!
//! Hash-consing already made equal subexpressions one node; this pass decides which nodes the
//! emitter binds to a `let`: every node used more than once by the kernel's outputs, every
//! function call (so the transcendental calls are visible in the code), and every node
//! named by the plan. The schedule is a topological order, so the emitted code is
//! straight-line.

use crate::ir::{Graph, Id, Node};
use std::collections::{HashMap, HashSet};

/// The `let` bindings of one kernel, in order.
#[derive(Debug, Clone, Default)]
pub struct Schedule {
    /// Nodes bound to a `let`, in evaluation order.
    pub order: Vec<Id>,
    /// The set of the same nodes.
    pub bound: HashSet<Id>,
}

/// Schedules the nodes below `roots`; `named` nodes are always bound.
pub fn schedule(g: &Graph, roots: &[Id], named: &HashSet<Id>) -> Schedule {
    let mut uses: HashMap<Id, usize> = HashMap::new();
    let mut seen = HashSet::new();
    let mut stack: Vec<Id> = roots.to_vec();
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        for c in g.children(id) {
            *uses.entry(c).or_default() += 1;
            stack.push(c);
        }
    }
    let trivial = |id: Id| matches!(g.node(id), Node::Const(_) | Node::Sym(_));
    let is_bound = |id: Id| {
        !trivial(id)
            && (named.contains(&id)
                || uses.get(&id).copied().unwrap_or(0) > 1
                || matches!(g.node(id), Node::Call(..)))
    };
    // Post-order DFS gives a topological order.
    let mut order = Vec::new();
    let mut done = HashSet::new();
    for &r in roots {
        post_order(g, r, &mut done, &mut order);
    }
    let order: Vec<Id> = order.into_iter().filter(|&id| is_bound(id)).collect();
    let bound = order.iter().copied().collect();
    Schedule { order, bound }
}

fn post_order(g: &Graph, root: Id, done: &mut HashSet<Id>, out: &mut Vec<Id>) {
    // Iterative to survive the deep sums of the series regime.
    let mut stack = vec![(root, false)];
    while let Some((id, expanded)) = stack.pop() {
        if done.contains(&id) {
            continue;
        }
        if expanded {
            done.insert(id);
            out.push(id);
        } else {
            stack.push((id, true));
            for c in g.children(id).into_iter().rev() {
                if !done.contains(&c) {
                    stack.push((c, false));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::Func;

    #[test]
    fn shared_subexpressions_and_calls_are_bound_once_in_dependency_order() {
        let mut g = Graph::new();
        let (x, y) = (g.sym("x"), g.sym("y"));
        let s = g.add(&[x, y]);
        let c = g.call(Func::Cos, s);
        let a = g.mul(&[s, c]);
        let b = g.mul(&[s, y]);
        let sch = schedule(&g, &[a, b], &HashSet::new());
        assert!(sch.bound.contains(&s) && sch.bound.contains(&c));
        assert!(!sch.bound.contains(&a));
        let pos = |id| sch.order.iter().position(|&o| o == id).unwrap();
        assert!(pos(s) < pos(c));
    }
}

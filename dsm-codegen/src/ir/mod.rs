//! The generator's intermediate representation: a hash-consed expression DAG.

mod graph;

pub use graph::{Func, Graph, Id, Node};

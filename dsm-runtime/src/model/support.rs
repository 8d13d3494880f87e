//! Rigid supports.

/// How a rigid support holds its node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SupportKind {
    /// Fixes both displacements `X`, `Y`; the slopes are free.
    Pinned,
    /// Fixes both displacements and both slopes.
    Clamped,
}

/// A rigid support at a node: its degrees of freedom are eliminated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Support {
    /// The node it holds.
    pub node: usize,
    /// Pinned or clamped.
    pub kind: SupportKind,
}

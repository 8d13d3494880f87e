//! How each rotor shaft element is cut into finite elements.

use super::FeError;

/// Subdivision of every rotor shaft element into equal finite elements.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Mesh {
    /// Every rotor element is cut into the same number of equal finite elements.
    Uniform(usize),
    /// Rotor element `i` is cut into `counts[i]` equal finite elements.
    PerElement(Vec<usize>),
}

impl Mesh {
    /// The subdivision count of each of `elements` rotor elements.
    pub fn counts(&self, elements: usize) -> Result<Vec<usize>, FeError> {
        let counts = match self {
            Mesh::Uniform(n) => vec![*n; elements],
            Mesh::PerElement(c) => c.clone(),
        };
        if counts.len() != elements || counts.contains(&0) {
            return Err(FeError::Mesh {
                given: counts.len(),
                elements,
            });
        }
        Ok(counts)
    }
}

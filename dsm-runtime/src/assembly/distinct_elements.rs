//! The distinct elements of a rotor and their matrices at one speed.
//!
//! Elements with the same beam theory and bit-identical section constants have the same
//! dynamic stiffness at every speed, so a sweep needs one kernel call a distinct element and
//! point: a uniform shaft cut into 10000 equal elements costs one call a point, not 10000.

use super::error::AssemblyError;
use crate::kernels::{self, ElementMatrix4, ElementPrologue, SectionConstants, Theory};
use crate::model::{BeamTheory, Rotor};
use std::collections::HashMap;

/// Which distinct element every element of a rotor is, with storage for one matrix of each.
///
/// Built once per rotor ([`ElementCache::new`], allocates); `evaluate_complex` and
/// `evaluate_plane` (crate-internal) then fill the matrices at a speed without allocating.
#[derive(Debug, Clone)]
pub struct ElementCache {
    /// Distinct element of every element.
    of_element: Vec<usize>,
    /// Theory, section constants and first element index of every distinct element.
    distinct: Vec<(BeamTheory, SectionConstants, usize)>,
    /// The axial force \[N\] of every distinct element (0 without one).
    axial: Vec<f64>,
    /// Whether any element carries an axial force (then every speed takes the axial front
    /// doors, which are the plain kernels bit for bit for the elements without one).
    any_axial: bool,
    /// How many elements each distinct element stands for.
    multiplicity: Vec<usize>,
    /// The element constants of every distinct element ([`kernels::prologue`]): computed
    /// here once, not at every speed point.
    prologue: Vec<ElementPrologue>,
    /// The beam theory of every element, if it is one for the whole rotor.
    theory: Option<BeamTheory>,
    /// `Kf(lambda, omega)` of every distinct element.
    forward: Vec<ElementMatrix4>,
    /// `Kb(lambda, omega) = Kf(-lambda, omega)` (real-plane form only): with `Kf` all Eq. 31
    /// needs, at a quarter of the storage and none of the complex zeros of the 8x8 matrix.
    backward: Vec<ElementMatrix4>,
}

impl ElementCache {
    /// The distinct elements of `rotor` (storage for both forms).
    pub fn new(rotor: &Rotor) -> Self {
        let mut index: HashMap<(BeamTheory, [u64; 6]), usize> = HashMap::new();
        let mut distinct = Vec::new();
        let mut axial = Vec::new();
        let of_element = rotor
            .elements
            .iter()
            .enumerate()
            .map(|(e, el)| {
                let s = el.section_constants();
                let key = (
                    el.theory,
                    [s.l, s.ej, s.rho_a, s.rho_j, s.shear_c, el.axial_force].map(f64::to_bits),
                );
                *index.entry(key).or_insert_with(|| {
                    distinct.push((el.theory, s, e));
                    axial.push(el.axial_force);
                    distinct.len() - 1
                })
            })
            .collect();
        let d = distinct.len();
        let mut multiplicity = vec![0; d];
        for &k in &of_element {
            multiplicity[k] += 1;
        }
        let prologue = distinct
            .iter()
            .map(|(t, s, _)| kernels::prologue(*t, s))
            .collect();
        let theory = match distinct.first() {
            Some(&(t, _, _)) if distinct.iter().all(|d| d.0 == t) => Some(t),
            _ => None,
        };
        let any_axial = axial.iter().any(|&p| p != 0.0);
        ElementCache {
            axial,
            any_axial,
            of_element,
            multiplicity,
            prologue,
            theory,
            forward: vec![[[0.0; 4]; 4]; d],
            backward: vec![[[0.0; 4]; 4]; d],
            distinct,
        }
    }

    /// Number of distinct elements.
    pub fn distinct_count(&self) -> usize {
        self.distinct.len()
    }

    /// Every distinct element: beam theory, section constants and how many elements of the
    /// rotor are equal to it.
    pub fn distinct(&self) -> impl Iterator<Item = (BeamTheory, &SectionConstants, usize)> + '_ {
        self.distinct
            .iter()
            .zip(&self.multiplicity)
            .map(|((t, s, _), &m)| (*t, s, m))
    }

    /// Every distinct element as [`Self::distinct`] with its axial force \[N\].
    pub fn distinct_with_axial_force(
        &self,
    ) -> impl Iterator<Item = (BeamTheory, &SectionConstants, f64, usize)> + '_ {
        self.distinct()
            .zip(&self.axial)
            .map(|((t, s, m), &p)| (t, s, p, m))
    }

    /// Number of elements of the rotor it was made for.
    pub fn element_count(&self) -> usize {
        self.of_element.len()
    }

    /// Evaluates the 4x4 forward matrix of every distinct element at whirl `lambda` [rad/s]
    /// and spin `omega` [rad/s]. The general kernel at every `lambda`, also at `lambda =
    /// +-omega`: through the synchronous kernels the first ten critical speeds of the
    /// Raffa-Vatta Fig. 4 rotor (isotropic bearings: this form) took 0.5 % more instructions
    /// (`dsm critical rotors/raffa-vatta-fig4.toml --count 10`).
    pub(crate) fn evaluate_complex(
        &mut self,
        lambda: f64,
        omega: f64,
    ) -> Result<(), AssemblyError> {
        for ((k, &(theory, s, first)), &p) in
            self.forward.iter_mut().zip(&self.distinct).zip(&self.axial)
        {
            *k = kernels::k4_axial(theory, &s, lambda, omega, p);
            check_finite(k, first, lambda, omega)?;
        }
        Ok(())
    }

    /// Evaluates the forward and backward 4x4 matrices of every distinct element at whirl
    /// `lambda` [rad/s] and spin `omega` [rad/s], the two halves of its Eq. 31 8x8 matrix
    /// (the same fused kernel call [`kernels::k8`] makes); at `lambda = +-omega` the
    /// synchronous pair ([`kernels::k4_sync_pair_prepared`]).
    pub(crate) fn evaluate_plane(&mut self, lambda: f64, omega: f64) -> Result<(), AssemblyError> {
        if self.any_axial {
            return self.fill_plane_axial(lambda, omega);
        }
        // One theory for the whole rotor (the usual case): its kernel inlined into the loop,
        // no call and no copy of the returned pair; otherwise through the front door.
        match self.theory {
            Some(theory) if lambda == omega => kernels::with_theory!(theory, T => self
            .fill_plane::<{ T::SYMMETRIC_LAYOUT }>(
                |_, e, _, o, kf, kb| T::k4_sync_pair_prepared_into(e, o, kf, kb),
                lambda,
                omega,
            )),
            Some(theory) if lambda == -omega => kernels::with_theory!(theory, T => self
            .fill_plane::<{ T::SYMMETRIC_LAYOUT }>(
                |_, e, _, o, kf, kb| T::k4_sync_pair_prepared_into(e, o, kb, kf),
                lambda,
                omega,
            )),
            Some(theory) => kernels::with_theory!(theory, T => self
            .fill_plane::<{ T::SYMMETRIC_LAYOUT }>(
                |_, e, l, o, kf, kb| T::k4_pair_prepared_into(e, l, o, kf, kb),
                lambda,
                omega,
            )),
            None if lambda == omega => self.fill_plane::<false>(
                |t, e, _, o, kf, kb| (*kf, *kb) = kernels::k4_sync_pair_prepared(t, e, o),
                lambda,
                omega,
            ),
            None if lambda == -omega => self.fill_plane::<false>(
                |t, e, _, o, kf, kb| (*kb, *kf) = kernels::k4_sync_pair_prepared(t, e, o),
                lambda,
                omega,
            ),
            None => self.fill_plane::<false>(
                |t, e, l, o, kf, kb| (*kf, *kb) = kernels::k4_pair_prepared(t, e, l, o),
                lambda,
                omega,
            ),
        }
    }

    /// The loop of [`Self::evaluate_plane`] with the pair kernel `pair(theory, prologue,
    /// lambda, omega, kf, kb)` writing `Kf`, `Kb` in place. `SYMMETRIC`: the kernels
    /// are of the symmetric layout ([`kernels::Theory::SYMMETRIC_LAYOUT`],
    /// [`symmetric_entries_finite`]), so their six distinct entries are all the check has to see.
    #[inline(always)]
    fn fill_plane<const SYMMETRIC: bool>(
        &mut self,
        pair: impl Fn(BeamTheory, &ElementPrologue, f64, f64, &mut ElementMatrix4, &mut ElementMatrix4),
        lambda: f64,
        omega: f64,
    ) -> Result<(), AssemblyError> {
        let pairs = self.forward.iter_mut().zip(self.backward.iter_mut());
        let elements = self.distinct.iter().zip(&self.prologue);
        for ((kf, kb), (&(theory, _, first), e)) in pairs.zip(elements) {
            pair(theory, e, lambda, omega, kf, kb);
            let finite = if SYMMETRIC {
                symmetric_entries_finite(kf, kb)
            } else {
                all_finite(kf, kb)
            };
            if !finite {
                return Err(AssemblyError::NonFiniteElement {
                    element: first,
                    lambda,
                    omega,
                });
            }
        }
        Ok(())
    }

    /// [`Self::evaluate_plane`] for a rotor with axial forces: every distinct element through
    /// the axial front door (the plain front door, bit for bit, where its force is 0).
    fn fill_plane_axial(&mut self, lambda: f64, omega: f64) -> Result<(), AssemblyError> {
        let pairs = self.forward.iter_mut().zip(self.backward.iter_mut());
        let elements = self.distinct.iter().zip(&self.prologue).zip(&self.axial);
        for ((kf, kb), ((&(theory, s, first), e), &p)) in pairs.zip(elements) {
            (*kf, *kb) = if p != 0.0 {
                kernels::k4_pair_axial(theory, &s, lambda, omega, p)
            } else if lambda == omega {
                kernels::k4_sync_pair_prepared(theory, e, omega)
            } else if lambda == -omega {
                let (f, b) = kernels::k4_sync_pair_prepared(theory, e, omega);
                (b, f)
            } else {
                kernels::k4_pair_prepared(theory, e, lambda, omega)
            };
            if !all_finite(kf, kb) {
                return Err(AssemblyError::NonFiniteElement {
                    element: first,
                    lambda,
                    omega,
                });
            }
        }
        Ok(())
    }

    /// Which distinct element element `e` is (an index below [`Self::distinct_count`]).
    pub(crate) fn distinct_of(&self, e: usize) -> usize {
        self.of_element[e]
    }

    /// The last evaluated forward 4x4 matrix of element `e`.
    pub(crate) fn forward(&self, e: usize) -> &ElementMatrix4 {
        &self.forward[self.of_element[e]]
    }

    /// The last evaluated backward 4x4 matrix of element `e` (real-plane evaluation only).
    pub(crate) fn backward(&self, e: usize) -> &ElementMatrix4 {
        &self.backward[self.of_element[e]]
    }
}

/// Whether every entry of both matrices is finite, without a branch per entry: `x * 0` is
/// (+-)0 for a finite `x` and NaN for an infinite or NaN one, and a sum of zeros stays finite
/// while one NaN makes it NaN. Four lane sums so the compiler can keep them in vector registers
/// (it may not reorder one floating-point sum).
fn all_finite(kf: &ElementMatrix4, kb: &ElementMatrix4) -> bool {
    let mut lanes = [0.0f64; 4];
    for (f, b) in kf.iter().zip(kb) {
        for j in 0..4 {
            lanes[j] += f[j] * 0.0 + b[j] * 0.0;
        }
    }
    (lanes[0] + lanes[1] + lanes[2] + lanes[3]).is_finite()
}

/// [`all_finite`] for two matrices of the symmetric layout of the theories with shear,
/// `[[k00, k01, k02, k03], [k01, k11, -k03, k13], [k02, -k03, k00, -k01], [k03, k13, -k01, k11]]`
/// (reciprocity and mirror symmetry, written so by the generator: every other entry is a copy
/// or a negation of one of these six, finite exactly when it is; tested by
/// `shear_theory_kernels_have_the_symmetric_layout`): only row 0 and `[1][1]`, `[1][3]` are
/// looked at.
fn symmetric_entries_finite(kf: &ElementMatrix4, kb: &ElementMatrix4) -> bool {
    let mut lanes = [0.0f64; 4];
    for j in 0..4 {
        lanes[j] = kf[0][j] * 0.0 + kb[0][j] * 0.0;
    }
    lanes[0] += kf[1][1] * 0.0;
    lanes[1] += kf[1][3] * 0.0;
    lanes[2] += kb[1][1] * 0.0;
    lanes[3] += kb[1][3] * 0.0;
    (lanes[0] + lanes[1] + lanes[2] + lanes[3]).is_finite()
}

fn check_finite(
    k: &ElementMatrix4,
    element: usize,
    lambda: f64,
    omega: f64,
) -> Result<(), AssemblyError> {
    if k.iter().flatten().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(AssemblyError::NonFiniteElement {
            element,
            lambda,
            omega,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Material, ShaftElement};

    /// Finite entries from the extremes of the range (and a signed zero).
    const FINITE: [[f64; 4]; 4] = [
        [1.0e300, -2.0, 0.0, -0.0],
        [3.0; 4],
        [-1.0e-300; 4],
        [f64::MAX; 4],
    ];

    #[test]
    fn finiteness_check_sees_every_entry() {
        let good = FINITE;
        assert!(all_finite(&good, &good));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..4 {
                for j in 0..4 {
                    let mut k = good;
                    k[i][j] = bad;
                    assert!(!all_finite(&k, &good), "forward [{i}][{j}] = {bad}");
                    assert!(!all_finite(&good, &k), "backward [{i}][{j}] = {bad}");
                }
            }
        }
    }

    #[test]
    fn symmetric_check_sees_the_six_distinct_entries() {
        let good = FINITE;
        assert!(symmetric_entries_finite(&good, &good));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for (i, j) in [(0, 0), (0, 1), (0, 2), (0, 3), (1, 1), (1, 3)] {
                let mut k = good;
                k[i][j] = bad;
                assert!(!symmetric_entries_finite(&k, &good), "forward [{i}][{j}]");
                assert!(!symmetric_entries_finite(&good, &k), "backward [{i}][{j}]");
            }
        }
    }

    /// The layout `symmetric_entries_finite` relies on: the generated matrices of the theories
    /// with shear, in all three regimes (transfer, hyperbolic, trigonometric) and both whirls,
    /// are copies and negations of row 0 and `[1][1]`, `[1][3]`, bit for bit.
    #[test]
    fn shear_theory_kernels_have_the_symmetric_layout() {
        let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let mut regimes = Vec::new();
        let symmetric = BeamTheory::ALL
            .into_iter()
            .filter(|&t| kernels::with_theory!(t, T => T::SYMMETRIC_LAYOUT));
        for theory in symmetric {
            for (l, d) in [(0.0127, 0.04), (0.3, 0.02), (1.5, 0.05)] {
                let el = ShaftElement::new(l, d, 0.0, steel, None, theory).unwrap();
                let e = kernels::prologue(theory, &el.section_constants());
                for (lambda, omega) in [
                    (700.0, 700.0),
                    (3000.0, 1500.0),
                    (1.0e6, 0.0),
                    (-5.0e4, 2.0e4),
                ] {
                    let s = el.section_constants();
                    for whirl in [lambda, -lambda] {
                        let regime = kernels::invariants(theory, &s, whirl, omega).1;
                        if !regimes.contains(&regime) {
                            regimes.push(regime);
                        }
                    }
                    let (f, b) = kernels::k4_pair_prepared(theory, &e, lambda, omega);
                    for k in [f, b] {
                        let [k00, k01, k02, k03] = k[0];
                        let (k11, k13) = (k[1][1], k[1][3]);
                        let want = [
                            [k00, k01, k02, k03],
                            [k01, k11, -k03, k13],
                            [k02, -k03, k00, -k01],
                            [k03, k13, -k01, k11],
                        ];
                        let bits = |m: [[f64; 4]; 4]| m.map(|r| r.map(f64::to_bits));
                        assert_eq!(bits(k), bits(want), "{theory} l {l} at {lambda} {omega}");
                    }
                }
            }
        }
        assert_eq!(regimes.len(), 3, "all three regimes seen: {regimes:?}");
    }

    /// A rotor of one theory takes the inlined kernel of that theory: the same matrices, bit
    /// for bit, as the front door (mixed theories, `equal_elements_share_one_matrix`).
    #[test]
    fn one_theory_rotors_get_the_front_door_matrices() {
        let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        for theory in [
            BeamTheory::EulerBernoulli,
            BeamTheory::Shear,
            BeamTheory::Rayleigh,
            BeamTheory::Timoshenko,
        ] {
            let els: Vec<ShaftElement> = [(0.1, 0.05), (0.02, 0.04), (0.4, 0.03)]
                .iter()
                .map(|&(l, d)| ShaftElement::new(l, d, 0.0, steel, None, theory).unwrap())
                .collect();
            let rotor = Rotor::new("one", els, vec![], vec![], vec![], vec![]).unwrap();
            let mut cache = ElementCache::new(&rotor);
            assert_eq!(cache.theory, Some(theory));
            for (lambda, omega) in [(700.0, 700.0), (-3000.0, 1500.0), (9000.0, 0.0)] {
                cache.evaluate_plane(lambda, omega).unwrap();
                for (e, el) in rotor.elements.iter().enumerate() {
                    let s = el.section_constants();
                    let (f, b) = front_door_pair(theory, &s, lambda, omega);
                    assert_eq!(cache.forward(e), &f, "{theory} {lambda} {omega}");
                    assert_eq!(cache.backward(e), &b, "{theory} {lambda} {omega}");
                }
            }
        }
    }

    /// The front door the cache's pair at `(lambda, omega)` equals bit for bit: the
    /// synchronous pair at `lambda = +-omega`, the general one elsewhere.
    fn front_door_pair(
        theory: BeamTheory,
        s: &SectionConstants,
        lambda: f64,
        omega: f64,
    ) -> (ElementMatrix4, ElementMatrix4) {
        let e = kernels::prologue(theory, s);
        if lambda == omega {
            kernels::k4_sync_pair_prepared(theory, &e, omega)
        } else if lambda == -omega {
            let (f, b) = kernels::k4_sync_pair_prepared(theory, &e, omega);
            (b, f)
        } else {
            kernels::k4_pair(theory, s, lambda, omega)
        }
    }

    #[test]
    fn equal_elements_share_one_matrix() {
        let steel = Material::with_poisson(2.1e11, 7800.0, 0.3).unwrap();
        let a = ShaftElement::new(0.1, 0.05, 0.0, steel, None, BeamTheory::Timoshenko).unwrap();
        let b = ShaftElement::new(0.2, 0.05, 0.0, steel, None, BeamTheory::Timoshenko).unwrap();
        let c = ShaftElement::new(0.1, 0.05, 0.0, steel, None, BeamTheory::Rayleigh).unwrap();
        let rotor =
            Rotor::new("mixed", vec![a, b, a, c, b], vec![], vec![], vec![], vec![]).unwrap();
        let mut cache = ElementCache::new(&rotor);
        assert_eq!(cache.distinct_count(), 3);
        assert_eq!(cache.element_count(), 5);
        let m: Vec<usize> = cache.distinct().map(|(_, _, m)| m).collect();
        assert_eq!(m, [2, 2, 1]);
        for (lambda, omega) in [(700.0, 700.0), (-700.0, 700.0), (900.0, 700.0)] {
            cache.evaluate_plane(lambda, omega).unwrap();
            for (e, el) in rotor.elements.iter().enumerate() {
                let (f, b) = front_door_pair(el.theory, &el.section_constants(), lambda, omega);
                assert_eq!(cache.forward(e), &f);
                assert_eq!(cache.backward(e), &b);
            }
            cache.evaluate_complex(lambda, omega).unwrap();
            for (e, el) in rotor.elements.iter().enumerate() {
                assert_eq!(cache.forward(e), &el.forward(lambda, omega));
            }
        }
    }
}

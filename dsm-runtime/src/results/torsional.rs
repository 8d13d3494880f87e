//! Torsional (and axial) natural frequencies of the shaft train and their exact mode shapes:
//! [`torsional_modes`], [`axial_modes`] (docs/theory.md section 11).

use crate::analyses::torsional::{rod_modes, RawRodMode};
use crate::analyses::{RodModesError, RodQuery};
use crate::assembly::rod_chain::RodChain;
use crate::assembly::RodMotion;
use crate::kernels::{rod, RodSection};
use crate::model::Rotor;

/// Points a shaft element is sampled at in a mode shape (both ends included).
pub const TRAIN_SAMPLES: usize = 12;

/// One point of a train mode shape: the exact field of the rod at `position`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrainStation {
    /// Axial position [m] from the left end (a coupling's two halves share one).
    pub position: f64,
    /// The shaft element the point is in.
    pub element: usize,
    /// Angle of twist [rad] (torsion) or axial displacement \[m\] (axial), scaled so that the
    /// largest over the train is 1.
    pub displacement: f64,
    /// Shaft torque [N m] (torsion) or axial force \[N\] (axial) of the scaled mode: the torque
    /// per unit (maximum) twist [N m/rad], the force per unit displacement [N/m].
    pub load: f64,
}

/// One natural frequency of the train with its mode shape.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainMode {
    /// 1-based index in ascending order (the rigid-body mode, if any, is 1).
    pub index: usize,
    /// Natural frequency [rad/s]; 0 for the rigid-body mode.
    pub frequency: f64,
    /// Whether it is the rigid-body mode of a free train.
    pub rigid_body: bool,
    /// The nodal values of the scaled mode, one a node; a coupling node has its left and
    /// right halves `(left, right)` (equal elsewhere) [rad or m].
    pub nodes: Vec<(f64, f64)>,
    /// The exact shape along every element, [`TRAIN_SAMPLES`] points an element.
    pub stations: Vec<TrainStation>,
}

/// The natural frequencies of one rod motion of a shaft train.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainModes {
    /// Torsion or axial.
    pub motion: RodMotion,
    /// Ascending.
    pub modes: Vec<TrainMode>,
}

/// The torsional natural frequencies and mode shapes of the shaft train of `rotor`: every shaft
/// element an exact rod of twist (`G J`, `rho J`, `J` the polar second moment), disks' polar
/// inertias `Ip`, couplings' springs and hub inertias, torsional supports. Certified by the
/// Wittrick-Williams count: none missed. Lateral parts (bearings, lateral supports) do not
/// act on the twist; the natural frequencies are undamped.
pub fn torsional_modes(rotor: &Rotor, query: RodQuery) -> Result<TrainModes, RodModesError> {
    modes(rotor, RodMotion::Torsion, query)
}

/// The axial natural frequencies and mode shapes of the shaft train of `rotor` (`E A`,
/// `rho A`, disks' and hubs' masses; couplings axially rigid; `[[thrust]]` bearings the axial
/// springs or rigid restraints to ground, their damping left out: undamped natural frequencies).
/// Without a thrust bearing nothing holds the train axially and its first mode is the
/// rigid-body mode. Certified by the Wittrick-Williams count as the torsional ones.
pub fn axial_modes(rotor: &Rotor, query: RodQuery) -> Result<TrainModes, RodModesError> {
    modes(rotor, RodMotion::Axial, query)
}

fn modes(rotor: &Rotor, motion: RodMotion, query: RodQuery) -> Result<TrainModes, RodModesError> {
    let chain = RodChain::new(rotor, motion);
    let raw = rod_modes(&chain, query)?;
    let modes = raw
        .into_iter()
        .enumerate()
        .map(|(i, m)| package(&chain, i + 1, m))
        .collect();
    Ok(TrainModes { motion, modes })
}

/// The exact shape of a raw mode along the train, scaled to a largest displacement of 1.
fn package(chain: &RodChain, index: usize, m: RawRodMode) -> TrainMode {
    let w = m.frequency;
    let mut stations = Vec::with_capacity(chain.sections.len() * TRAIN_SAMPLES);
    for (e, s) in chain.sections.iter().enumerate() {
        let a = chain.element_dof(e);
        let (ua, ub) = (m.dofs[a], m.dofs[a + 1]);
        let k = rod::k2_rod(s, w);
        // End load at end 0 is -N(0).
        let n0 = -(k[0][0] * ua + k[0][1] * ub);
        for j in 0..TRAIN_SAMPLES {
            let x = s.l * j as f64 / (TRAIN_SAMPLES - 1) as f64;
            let part = RodSection { l: x, ..*s };
            let t = rod::t2_rod(&part, w);
            let (u, n) = if j + 1 == TRAIN_SAMPLES {
                // The far end exactly at the node value; the force from the element's K.
                (ub, k[1][0] * ua + k[1][1] * ub)
            } else {
                (t[0][0] * ua + t[0][1] * n0, t[1][0] * ua + t[1][1] * n0)
            };
            stations.push(TrainStation {
                position: chain.positions[e] + x,
                element: e,
                displacement: u,
                load: n,
            });
        }
    }
    let big = stations
        .iter()
        .fold(0.0f64, |b, s| b.max(s.displacement.abs()));
    let scale = if big > 0.0 && big.is_finite() {
        1.0 / big
    } else {
        1.0
    };
    for s in &mut stations {
        s.displacement *= scale;
        s.load *= scale;
    }
    let nodes = chain
        .node_dofs
        .iter()
        .map(|&(l, r)| (m.dofs[l] * scale, m.dofs[r] * scale))
        .collect();
    TrainMode {
        index,
        frequency: w,
        rigid_body: m.rigid_body,
        nodes,
        stations,
    }
}

/// A crossing of a natural frequency with an excitation order line `frequency = order speed`
/// of an interference (Campbell) diagram: the speed at which the order excites the mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrderCrossing {
    /// The excitation order [-] (1 = once a revolution).
    pub order: f64,
    /// The [`TrainMode::index`] of the mode.
    pub mode: usize,
    /// The spin speed of the crossing [rad/s].
    pub speed: f64,
    /// The natural frequency [rad/s].
    pub frequency: f64,
}

impl TrainModes {
    /// The crossings of every elastic natural frequency with every order line `order * speed`
    /// for speeds in `[min_speed, max_speed]` [rad/s], by speed (the torsional natural
    /// frequencies of the train do not depend on the spin). Orders must be positive; others are
    /// skipped.
    pub fn order_crossings(
        &self,
        orders: &[f64],
        min_speed: f64,
        max_speed: f64,
    ) -> Vec<OrderCrossing> {
        let mut out = Vec::new();
        for &order in orders.iter().filter(|k| k.is_finite() && **k > 0.0) {
            for m in self.modes.iter().filter(|m| !m.rigid_body) {
                let speed = m.frequency / order;
                if speed >= min_speed && speed <= max_speed {
                    out.push(OrderCrossing {
                        order,
                        mode: m.index,
                        speed,
                        frequency: m.frequency,
                    });
                }
            }
        }
        out.sort_by(|a, b| a.speed.total_cmp(&b.speed));
        out
    }
}

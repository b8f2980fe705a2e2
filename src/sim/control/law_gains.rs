//! The parameter values of the registered laws ([`super::registry`]) inside a
//! [`super::gains::ControllerGains`]: a fixed table, so the gain set stays `Copy`. A value not
//! set reads as the law's declared default.

use super::registry::{self, LawId};
use crate::sim::channels::Channel;

/// At most this many laws register.
pub const MAX_LAWS: usize = 8;
/// At most this many parameters a registered law declares.
pub const MAX_PARAMS: usize = 8;

/// The registered laws' parameters, per law and channel; unset values are the declared defaults.
#[derive(Clone, Copy, Debug)]
pub struct LawGains {
    values: [[[f64; MAX_PARAMS]; 4]; MAX_LAWS],
    set: [[u8; 4]; MAX_LAWS],
}

impl Default for LawGains {
    /// Every value at its declared default.
    fn default() -> Self {
        LawGains { values: [[[0.0; MAX_PARAMS]; 4]; MAX_LAWS], set: [[0; 4]; MAX_LAWS] }
    }
}

impl LawGains {
    /// Parameter `p` of law `id` on channel `c`: the value set, else the default (0 for a
    /// parameter the law does not declare).
    pub fn get(&self, id: LawId, c: Channel, p: usize) -> f64 {
        let (l, ci) = (id.index(), c as usize);
        if l < MAX_LAWS && p < MAX_PARAMS && self.set[l][ci] & (1 << p) != 0 {
            self.values[l][ci][p]
        } else {
            registry::spec(id).and_then(|s| s.params.get(p)).map_or(0.0, |q| q.default_for(c))
        }
    }

    /// Sets parameter `p` of law `id` on channel `c` (ignored beyond the table).
    pub fn set(&mut self, id: LawId, c: Channel, p: usize, v: f64) {
        let (l, ci) = (id.index(), c as usize);
        if l < MAX_LAWS && p < MAX_PARAMS {
            self.values[l][ci][p] = v;
            self.set[l][ci] |= 1 << p;
        }
    }

    /// Every declared parameter of law `id` on channel `c`, in declaration order.
    pub fn params(&self, id: LawId, c: Channel) -> Vec<f64> {
        let n = registry::spec(id).map_or(0, |s| s.params.len());
        (0..n).map(|p| self.get(id, c, p)).collect()
    }
}

impl PartialEq for LawGains {
    /// Equal when every registered law's parameters read the same, bit for bit.
    fn eq(&self, other: &Self) -> bool {
        registry::laws().iter().all(|(id, _)| {
            Channel::ALL.iter().all(|&c| {
                let (a, b) = (self.params(*id, c), other.params(*id, c));
                a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits())
            })
        })
    }
}

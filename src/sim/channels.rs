//! Named per-channel and per-output containers, so no code indexes raw arrays by number.
//!
//! Conventions (written once, spec §3.1): inertial z up, ZYX Euler angles (φ roll, θ pitch,
//! ψ yaw); the four control channels are `z, φ, θ, ψ` (spec §1); rotors are numbered 1..4 as in
//! spec §3.2 (1/3 on the pitch arm, 2/4 on the roll arm).

use serde::Serialize;

/// One of the four inner-loop control channels (spec §1, §5.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Altitude, input u_z (total thrust, N).
    Z,
    /// Roll, input u_φ (N m).
    Phi,
    /// Pitch, input u_θ (N m).
    Theta,
    /// Yaw, input u_ψ (N m).
    Psi,
}

impl Channel {
    /// The four channels in the order z, φ, θ, ψ (actuator 1..4 of the channel fault site).
    pub const ALL: [Channel; 4] = [Channel::Z, Channel::Phi, Channel::Theta, Channel::Psi];

    /// The short ASCII name used in files, JSON and tables: `z`, `phi`, `theta`, `psi`.
    pub fn name(self) -> &'static str {
        match self {
            Channel::Z => "z",
            Channel::Phi => "phi",
            Channel::Theta => "theta",
            Channel::Psi => "psi",
        }
    }
}

/// A value per control channel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Channels<T> {
    /// Altitude channel.
    pub z: T,
    /// Roll channel.
    pub phi: T,
    /// Pitch channel.
    pub theta: T,
    /// Yaw channel.
    pub psi: T,
}

impl<T> Channels<T> {
    /// Builds a value per channel from a function of the channel.
    pub fn from_fn(mut f: impl FnMut(Channel) -> T) -> Self {
        Channels { z: f(Channel::Z), phi: f(Channel::Phi), theta: f(Channel::Theta), psi: f(Channel::Psi) }
    }

    /// The value of one channel.
    pub fn get(&self, c: Channel) -> &T {
        match c {
            Channel::Z => &self.z,
            Channel::Phi => &self.phi,
            Channel::Theta => &self.theta,
            Channel::Psi => &self.psi,
        }
    }

    /// The value of one channel, mutably.
    pub fn get_mut(&mut self, c: Channel) -> &mut T {
        match c {
            Channel::Z => &mut self.z,
            Channel::Phi => &mut self.phi,
            Channel::Theta => &mut self.theta,
            Channel::Psi => &mut self.psi,
        }
    }

    /// Applies `f` to each channel's value.
    pub fn map<U>(&self, mut f: impl FnMut(&T) -> U) -> Channels<U> {
        Channels { z: f(&self.z), phi: f(&self.phi), theta: f(&self.theta), psi: f(&self.psi) }
    }

    /// The values as an array in the order z, φ, θ, ψ.
    pub fn to_array(&self) -> [T; 4]
    where
        T: Copy,
    {
        [self.z, self.phi, self.theta, self.psi]
    }
}

/// One of the six tracked outputs whose errors the indices integrate (spec §6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Output {
    /// Position x (m).
    X,
    /// Position y (m).
    Y,
    /// Altitude z (m).
    Z,
    /// Roll φ (rad).
    Phi,
    /// Pitch θ (rad).
    Theta,
    /// Yaw ψ (rad).
    Psi,
}

impl Output {
    /// The six outputs in the paper's table order x, y, z, φ, θ, ψ.
    pub const ALL: [Output; 6] = [Output::X, Output::Y, Output::Z, Output::Phi, Output::Theta, Output::Psi];

    /// The short ASCII name used in files, JSON and tables.
    pub fn name(self) -> &'static str {
        match self {
            Output::X => "x",
            Output::Y => "y",
            Output::Z => "z",
            Output::Phi => "phi",
            Output::Theta => "theta",
            Output::Psi => "psi",
        }
    }
}

/// A value per tracked output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Outputs<T> {
    /// x (m).
    pub x: T,
    /// y (m).
    pub y: T,
    /// z (m).
    pub z: T,
    /// φ (rad).
    pub phi: T,
    /// θ (rad).
    pub theta: T,
    /// ψ (rad).
    pub psi: T,
}

impl<T> Outputs<T> {
    /// Builds a value per output from a function of the output.
    pub fn from_fn(mut f: impl FnMut(Output) -> T) -> Self {
        Outputs {
            x: f(Output::X),
            y: f(Output::Y),
            z: f(Output::Z),
            phi: f(Output::Phi),
            theta: f(Output::Theta),
            psi: f(Output::Psi),
        }
    }

    /// The value of one output.
    pub fn get(&self, o: Output) -> &T {
        match o {
            Output::X => &self.x,
            Output::Y => &self.y,
            Output::Z => &self.z,
            Output::Phi => &self.phi,
            Output::Theta => &self.theta,
            Output::Psi => &self.psi,
        }
    }

    /// The value of one output, mutably.
    pub fn get_mut(&mut self, o: Output) -> &mut T {
        match o {
            Output::X => &mut self.x,
            Output::Y => &mut self.y,
            Output::Z => &mut self.z,
            Output::Phi => &mut self.phi,
            Output::Theta => &mut self.theta,
            Output::Psi => &mut self.psi,
        }
    }

    /// Applies `f` to each output's value.
    pub fn map<U>(&self, mut f: impl FnMut(&T) -> U) -> Outputs<U> {
        Outputs::from_fn(|o| f(self.get(o)))
    }
}

/// A rotor number 1..4 (spec §3.2), validated at construction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Rotor(u8);

impl Rotor {
    /// The rotor numbered `n`, or `None` when `n` is not in 1..=4.
    pub fn new(n: u8) -> Option<Rotor> {
        (1..=4).contains(&n).then_some(Rotor(n))
    }

    /// The rotor number, 1..=4.
    pub fn number(self) -> u8 {
        self.0
    }

    /// The zero-based index 0..=3 used by the per-rotor arrays.
    pub fn index(self) -> usize {
        usize::from(self.0 - 1)
    }
}

//! Vehicle parameters (spec §2.1, paper Table A1) and the plant's true parameters (spec §2.2).

/// Physical parameters of the quadrotor: the controllers' nominal model (spec §2.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle {
    /// Gravity g (m/s²).
    pub gravity_mps2: f64,
    /// Mass m (kg).
    pub mass_kg: f64,
    /// Moment of inertia about body x, I_x (kg m²).
    pub ix_kgm2: f64,
    /// Moment of inertia about body y, I_y (kg m²).
    pub iy_kgm2: f64,
    /// Moment of inertia about body z, I_z (kg m²).
    pub iz_kgm2: f64,
    /// Rotor inertia J_r (kg m²).
    pub rotor_inertia_kgm2: f64,
    /// Arm length ℓ, centre to rotor axis (m).
    pub arm_m: f64,
    /// Thrust coefficient b (N s²): thrust = b Ω².
    pub thrust_coeff: f64,
    /// Drag-torque coefficient p (N m s²): reaction torque = p Ω² (spec ).
    pub drag_coeff: f64,
}

impl Vehicle {
    /// The paper's Table A1 column (the default, spec §2.1).
    pub const PAPER: Vehicle = Vehicle {
        gravity_mps2: 9.81,
        mass_kg: 1.0,
        ix_kgm2: 8.1e-3,
        iy_kgm2: 8.1e-3,
        iz_kgm2: 14e-3,
        rotor_inertia_kgm2: 90e-6,
        arm_m: 0.24,
        thrust_coeff: 54e-6,
        drag_coeff: 1.1e-6,
    };

    /// The canonical source column (Bresciani 2008), spec §2.1.
    pub const CANONICAL: Vehicle = Vehicle {
        gravity_mps2: 9.81,
        mass_kg: 1.0,
        ix_kgm2: 8.1e-3,
        iy_kgm2: 8.1e-3,
        iz_kgm2: 14.2e-3,
        rotor_inertia_kgm2: 104e-6,
        arm_m: 0.24,
        thrust_coeff: 54.2e-6,
        drag_coeff: 1.1e-6,
    };

    /// Rotor speed at which four equal rotors hold this vehicle's weight (rad/s).
    pub fn hover_rotor_speed_radps(&self) -> f64 {
        (self.mass_kg * self.gravity_mps2 / (4.0 * self.thrust_coeff)).sqrt()
    }
}

/// The rotational part of the equations of motion (spec §3.4) that the plant integrates with the
/// true parameters and the controllers cancel with the nominal ones (spec §5.1): one definition,
/// so the two cannot drift apart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerDynamics {
    a_phi: f64,
    j_phi: f64,
    a_theta: f64,
    j_theta: f64,
    a_psi: f64,
}

impl EulerDynamics {
    /// The coefficients `(I_y − I_z)/I_x`, `J/I_x`, … of vehicle `v`.
    pub fn of(v: &Vehicle) -> Self {
        EulerDynamics {
            a_phi: (v.iy_kgm2 - v.iz_kgm2) / v.ix_kgm2,
            j_phi: v.rotor_inertia_kgm2 / v.ix_kgm2,
            a_theta: (v.iz_kgm2 - v.ix_kgm2) / v.iy_kgm2,
            j_theta: v.rotor_inertia_kgm2 / v.iy_kgm2,
            a_psi: (v.ix_kgm2 - v.iy_kgm2) / v.iz_kgm2,
        }
    }

    /// The angular accelerations without inputs and disturbances (rad/s²): the inertial
    /// coupling of the Euler rates `w = (φ̇, θ̇, ψ̇)` and the gyroscopic term of the residual rotor
    /// speed `omega_r_radps` ([R-5]: + for φ̈, − for θ̈).
    #[inline]
    pub fn drift(&self, w: &nalgebra::Vector3<f64>, omega_r_radps: f64) -> [f64; 3] {
        [
            self.a_phi * w.y * w.z + self.j_phi * w.y * omega_r_radps,
            self.a_theta * w.x * w.z - self.j_theta * w.x * omega_r_radps,
            self.a_psi * w.x * w.y,
        ]
    }
}

/// Parametric mismatch between the nominal model and the plant (spec §2.2, [R-14]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uncertainty {
    /// Plant mass / nominal mass (default 1.10).
    pub mass_scale: f64,
    /// Plant inertias / nominal inertias, all three axes (default 1.10).
    pub inertia_scale: f64,
    /// Translational linear drag k_t (N s/m, default 0).
    pub linear_drag_nspm: f64,
}

impl Default for Uncertainty {
    fn default() -> Self {
        Uncertainty { mass_scale: 1.10, inertia_scale: 1.10, linear_drag_nspm: 0.0 }
    }
}

impl Uncertainty {
    /// The plant's true parameters: nominal mass and inertias scaled, J, ℓ, b, p nominal.
    pub fn true_vehicle(&self, nominal: &Vehicle) -> Vehicle {
        Vehicle {
            mass_kg: nominal.mass_kg * self.mass_scale,
            ix_kgm2: nominal.ix_kgm2 * self.inertia_scale,
            iy_kgm2: nominal.iy_kgm2 * self.inertia_scale,
            iz_kgm2: nominal.iz_kgm2 * self.inertia_scale,
            ..*nominal
        }
    }
}

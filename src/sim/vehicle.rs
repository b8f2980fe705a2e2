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

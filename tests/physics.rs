//! Physics invariants of the plant (spec §3): hover trim, free fall, torque-free rotation.

use approx::assert_relative_eq;
use nalgebra::Vector3;
use quadlab::sim::channels::Channels;
use quadlab::sim::disturbance::Disturbance;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::mixer::Mixer;
use quadlab::sim::plant::{Actuation, Plant, actuate, euler_trig};
use quadlab::sim::state::State;
use quadlab::sim::vehicle::Vehicle;

const NO_DIST: Disturbance = Disturbance { enabled: false, amplitude_scale: 1.0, frequency_scale: 1.0 };

fn integrate(plant: &Plant, x0: State, a: &Actuation, h: f64, n: usize) -> State {
    let mut x = x0;
    for k in 0..n {
        x = plant.rk4(&x, &euler_trig(&x), a, k as f64 * h, h);
    }
    x
}

#[test]
fn hover_trim_holds_on_the_nominal_plant() {
    // u = (m g, 0, 0, 0) through the mixer gives equal rotors and exactly zero acceleration.
    let v = Vehicle::PAPER;
    let mixer = Mixer::new(&v, None);
    let u = Channels { z: v.mass_kg * v.gravity_mps2, phi: 0.0, theta: 0.0, psi: 0.0 };
    let a = actuate(&mixer, FaultSite::Rotor, &u, &[1.0; 4]);
    let plant = Plant::new(&v, 0.0, NO_DIST);
    let x0 = State { position_m: Vector3::new(1.0, -2.0, 3.0), ..State::default() };
    let x = integrate(&plant, x0, &a, 1e-3, 10_000);
    assert!((x.position_m - x0.position_m).norm() < 1e-9);
    assert_relative_eq!(x.velocity_mps.norm(), 0.0, epsilon = 1e-9);
    assert_eq!(x.euler_rad, Vector3::zeros());
}

#[test]
fn free_fall_follows_minus_g_t_squared_over_two() {
    // With no thrust z̈ = −g; RK4 is exact on a quadratic, so only round-off remains.
    let v = Vehicle::PAPER;
    let mixer = Mixer::new(&v, None);
    let a = actuate(&mixer, FaultSite::Rotor, &Channels::default(), &[1.0; 4]);
    let plant = Plant::new(&v, 0.0, NO_DIST);
    let x = integrate(&plant, State::default(), &a, 1e-3, 2000);
    let t = 2.0;
    assert_relative_eq!(x.position_m.z, -0.5 * v.gravity_mps2 * t * t, max_relative = 1e-9);
    assert_relative_eq!(x.velocity_mps.z, -v.gravity_mps2 * t, max_relative = 1e-9);
    assert_eq!(x.position_m.x, 0.0);
}

#[test]
fn linear_drag_gives_terminal_velocity() {
    // z̈ = −g − (k_t/m) ż  ⇒  ż → −g m / k_t.
    let v = Vehicle::PAPER;
    let mixer = Mixer::new(&v, None);
    let a = actuate(&mixer, FaultSite::Rotor, &Channels::default(), &[1.0; 4]);
    let plant = Plant::new(&v, 2.0, NO_DIST);
    let x = integrate(&plant, State::default(), &a, 1e-3, 20_000);
    assert_relative_eq!(x.velocity_mps.z, -v.gravity_mps2 * v.mass_kg / 2.0, max_relative = 1e-6);
}

#[test]
fn torque_free_rotation_conserves_energy_and_momentum() {
    // With zero torques the Euler-rate model keeps ½ Σ I ω² and Σ (I ω)² constant (the
    // coupling coefficients sum to zero); a spin about one axis stays at its rate.
    let v = Vehicle::PAPER;
    let plant = Plant::new(&v, 0.0, NO_DIST);
    let a = Actuation { applied: Channels::default(), rotor_speed_radps: [0.0; 4], residual_speed_radps: 0.0 };
    let w0 = Vector3::new(0.7, -0.4, 1.1);
    let x0 = State { euler_rate_radps: w0, ..State::default() };
    let inertia = Vector3::new(v.ix_kgm2, v.iy_kgm2, v.iz_kgm2);
    let energy = |w: &Vector3<f64>| 0.5 * inertia.component_mul(&w.component_mul(w)).sum();
    let momentum = |w: &Vector3<f64>| inertia.component_mul(w).norm_squared();
    let x = integrate(&plant, x0, &a, 1e-4, 50_000);
    assert!(x.is_finite());
    assert_relative_eq!(energy(&x.euler_rate_radps), energy(&w0), max_relative = 1e-9);
    assert_relative_eq!(momentum(&x.euler_rate_radps), momentum(&w0), max_relative = 1e-9);
    assert!((x.euler_rate_radps - w0).norm() > 1e-3, "the rates must actually exchange");

    let spin = State { euler_rate_radps: Vector3::new(0.0, 0.0, 2.0), ..State::default() };
    let x = integrate(&plant, spin, &a, 1e-3, 5000);
    assert!((x.euler_rate_radps - spin.euler_rate_radps).norm() < 1e-12);
    assert_relative_eq!(x.euler_rad.z, 10.0, max_relative = 1e-12);
}

#[test]
fn rotor_site_fault_couples_channels_as_spec_4_1_says() {
    // Rotor 2 at l2: u_φ^a = −(1−l2) ℓ u_z/4 + (1+l2)/2 u_φ − (1−l2) bℓ/(4p) u_ψ.
    let v = Vehicle::PAPER;
    let mixer = Mixer::new(&v, None);
    let u = Channels { z: 10.0, phi: 0.05, theta: -0.02, psi: 0.004 };
    let l2 = 0.5;
    let a = actuate(&mixer, FaultSite::Rotor, &u, &[1.0, l2, 1.0, 1.0]);
    let want = -(1.0 - l2) * v.arm_m * u.z / 4.0 + (1.0 + l2) / 2.0 * u.phi
        - (1.0 - l2) * v.thrust_coeff * v.arm_m / (4.0 * v.drag_coeff) * u.psi;
    assert_relative_eq!(a.applied.phi, want, max_relative = 1e-12);
    // Pitch comes from rotors 1 and 3 only: unaffected.
    assert_relative_eq!(a.applied.theta, u.theta, max_relative = 1e-12);

    // The channel site scales the second virtual input and nothing else.
    let c = actuate(&mixer, FaultSite::Channel, &u, &[1.0, l2, 1.0, 1.0]);
    assert_relative_eq!(c.applied.phi, l2 * u.phi, max_relative = 1e-12);
    assert_relative_eq!(c.applied.z, u.z, max_relative = 1e-12);
    assert_relative_eq!(c.applied.psi, u.psi, max_relative = 1e-9);
}

#[test]
fn total_rotor_failure_removes_its_thrust() {
    let v = Vehicle::PAPER;
    let mixer = Mixer::new(&v, None);
    let u = Channels { z: v.mass_kg * v.gravity_mps2, phi: 0.0, theta: 0.0, psi: 0.0 };
    let a = actuate(&mixer, FaultSite::Rotor, &u, &[0.0, 1.0, 1.0, 1.0]);
    assert_relative_eq!(a.applied.z, 0.75 * u.z, max_relative = 1e-12);
    assert!(a.applied.theta < 0.0, "losing rotor 1 pitches the vehicle toward it");
}

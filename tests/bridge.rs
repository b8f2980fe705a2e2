//! The bridge from the simulation to the renderer (`quadlab::bridge`): the rotor layout against
//! the mixer, the thrust band of a run and the attitude quaternion, through its public items.

use glam::Vec3;
use quadlab::bridge::{BridgeOptions, ROTOR_LAYOUT, SPIN_SENSE, SceneTracker, world_from_body};
use quadlab::sim::channels::Channels;
use quadlab::sim::mixer::Mixer;
use quadlab::sim::vehicle::Vehicle;

#[test]
fn rotor_layout_matches_the_mixer_torques() {
    let v = Vehicle::PAPER;
    let mixer = Mixer::new(&v, None);
    for j in 0..4 {
        let mut w = [0.0; 4];
        w[j] = 1.0;
        let u: Channels<f64> = mixer.forward(&w);
        // τ = r × (0, 0, bw) = (y b w, −x b w, 0).
        let [x, y] = ROTOR_LAYOUT[j];
        assert!((u.phi - y * v.arm_m * v.thrust_coeff).abs() < 1e-15, "rotor {}", j + 1);
        assert!((u.theta + x * v.arm_m * v.thrust_coeff).abs() < 1e-15, "rotor {}", j + 1);
        // The reaction torque on the body opposes the rotor's spin.
        assert_eq!(u.psi.signum() as f32, -SPIN_SENSE[j], "rotor {}", j + 1);
    }
}

#[test]
fn the_thrust_range_shows_sign_chattering_and_not_tanh() {
    use quadlab::sim::control::ControllerKind;
    use quadlab::sim::simulator::Sim;
    let s = quadlab::sim::scenario::builtin_default().unwrap_or_else(|e| panic!("{e}"));
    let swing = |kind: ControllerKind| {
        let mut sim = Sim::new(&s, kind).unwrap_or_else(|e| panic!("{e}"));
        let mut tracker = SceneTracker::new(&s, kind.name(), BridgeOptions::default());
        // 10 s of flight: past the start-up transient, before the fault at 20 s.
        for _ in 0..100_000 {
            let Some(x) = sim.step() else { break };
            tracker.observe(&x);
        }
        let scene = tracker.scene().unwrap_or_else(|| panic!("no scene"));
        let v = scene.vehicle.unwrap_or_else(|| panic!("no vehicle"));
        v.rotors.iter().map(|r| (r.thrust_range_n[1] - r.thrust_range_n[0]) / v.hover_thrust_n).fold(0.0, f32::max)
    };
    let (tanh, sign) = (swing(ControllerKind::Abftsmc), swing(ControllerKind::AbftsmcSign));
    assert!(tanh < 0.01, "tanh swings by {tanh} of hover thrust");
    assert!(sign > 1.0, "sign swings by only {sign} of hover thrust");
    assert!(tanh < quadlab::render::draw_list::THRUST_BAND_MIN && sign > quadlab::render::draw_list::THRUST_BAND_MIN);
}

#[test]
fn attitude_quaternion_matches_the_plant_thrust_direction() {
    let e = nalgebra::Vector3::new(0.3, -0.2, 1.1);
    let z = world_from_body(&e) * Vec3::Z;
    let (sf, cf) = e.x.sin_cos();
    let (st, ct) = e.y.sin_cos();
    let (sp, cp) = e.z.sin_cos();
    // Third column of Rz(ψ) Ry(θ) Rx(φ): the thrust direction of the plant (spec §3.4).
    let want = Vec3::new((cp * st * cf + sp * sf) as f32, (sp * st * cf - cp * sf) as f32, (ct * cf) as f32);
    assert!((z - want).length() < 1e-6, "{z} vs {want}");
    let nose = world_from_body(&nalgebra::Vector3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2)) * Vec3::X;
    assert!((nose - Vec3::Y).length() < 1e-6);
}

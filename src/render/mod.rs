//! The 3D renderer: wgpu only, long-lived pipelines, a plain per-frame [`Scene`], and a
//! [`Renderer::encode`] that draws into whatever texture view it is given (DESIGN.md §2, §4.2).
//!
//! This module knows nothing of the simulation or of egui; `crate::bridge` turns simulation state
//! into a [`Scene`]. Conventions, written once here:
//! - world frame: metres, z up, right-handed; the ground is the plane z = 0;
//! - body frame: x forward (the nose), y left, z up; rotors numbered 1-4 as in the spec's mixer
//!   (spec §3.2), placed by `crate::bridge::ROTOR_LAYOUT`;
//! - colours are given in sRGB and converted to linear once ([`palette`]); targets are sRGB.

pub mod camera;
pub mod draw_list;
pub mod gpu;
pub mod gpu_types;
pub mod growable;
pub mod limits;
pub mod mesh;
pub mod palette;
pub mod pipelines;
pub mod policy;
pub mod renderer;
pub mod scene;
pub mod target;
pub mod text;

pub use camera::{Camera, CameraPreset};
pub use gpu::{Gpu, GpuError};
pub use policy::FramePolicy;
pub use renderer::{Renderer, Viewport};
pub use scene::{GhostView, Grid, RotorView, Scene, TrailPoint, VehicleKey, VehicleView};
pub use target::{OffscreenTarget, RgbaImage};

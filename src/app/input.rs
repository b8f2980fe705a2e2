//! Keys and mouse on the 3D view (after egui had its turn).

use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::keyboard::{Key, NamedKey};

use crate::runtime::Command;
use crate::sim::simulator::Edit;

use super::AppOptions;
use super::session::Session;

impl Session {
    /// React to an event egui did not take.
    pub fn on_input(&mut self, event: &WindowEvent, _options: &AppOptions) {
        match event {
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                match &event.logical_key {
                    Key::Named(NamedKey::Space) => {
                        let c = if self.snapshot.paused { Command::Resume } else { Command::Pause };
                        self.send(c);
                    }
                    Key::Named(NamedKey::ArrowRight) if self.lesson.is_some() => {
                        self.lesson_requested(crate::ui::lesson::LessonRequest::Next);
                    }
                    Key::Named(NamedKey::ArrowLeft) if self.lesson.is_some() => {
                        self.lesson_requested(crate::ui::lesson::LessonRequest::Previous);
                    }
                    Key::Named(NamedKey::F12) => {
                        let t = self.snapshot.sample.map_or(0.0, |s| s.t_s);
                        let path = std::path::PathBuf::from(format!("quadlab-{}-t{:07.3}.png", self.scenario.name, t));
                        self.pending_screenshot = Some(path);
                    }
                    Key::Character(s) => match s.as_str() {
                        "." => self.send(Command::Step),
                        "r" | "R" => self.dispatch(Command::Reset),
                        "?" => self.ui.show_help = !self.ui.show_help,
                        "p" | "P" => self.ui.present = !self.ui.present,
                        "f" | "F" => self.inject_scenario_fault(),
                        "s" | "S" => self.ui.requests.save_log = true,
                        "l" | "L" => self.ui.requests.toggle_log_recording = true,
                        "v" | "V" => self.ui.requests.render_video = true,
                        _ => {}
                    },
                    _ => {}
                }
            }
            WindowEvent::MouseInput { state, button, .. } => {
                if *state == ElementState::Pressed && !self.egui_ctx.is_pointer_over_egui() {
                    self.drag = Some((*button, self.cursor));
                } else if *state == ElementState::Released {
                    self.drag = None;
                }
            }
            WindowEvent::CursorMoved { position, .. } => {
                let p = (position.x, position.y);
                if let Some((button, last)) = self.drag {
                    let (dx, dy) = ((p.0 - last.0) as f32, (p.1 - last.1) as f32);
                    let h = self.window().inner_size().height as f32;
                    match button {
                        MouseButton::Left => self.ui.camera.orbit(dx, dy, h),
                        _ => self.ui.camera.pan(dx, dy, h),
                    }
                    self.drag = Some((button, p));
                }
                self.cursor = p;
            }
            WindowEvent::MouseWheel { delta, .. } if !self.egui_ctx.is_pointer_over_egui() => {
                let steps = match delta {
                    MouseScrollDelta::LineDelta(_, y) => *y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                self.ui.camera.zoom(steps);
            }
            _ => {}
        }
    }

    /// `f`: the scenario's first fault, starting now (or a 50 % loss of rotor 1 if it has none).
    fn inject_scenario_fault(&mut self) {
        let now = self.snapshot.time_s;
        let mut fault = self.scenario.faults.first().copied().unwrap_or(self.ui_fault());
        let shift = now - fault.start_s;
        fault.start_s = now;
        fault.end_s = fault.end_s.map(|e| e + shift);
        self.send(Command::Edit(Edit::InjectFault(fault)));
        self.ui.status = Some(format!("fault on actuator {} injected at t = {now:.3} s", fault.actuator.number()));
    }

    fn ui_fault(&self) -> crate::sim::faults::Fault {
        let d = self.ui.fault;
        crate::sim::faults::Fault { actuator: d.actuator, start_s: 0.0, end_s: None, shape: d.shape }
    }
}

//! The window's egui pass (the panels and plots over the run's snapshot), the one UI scale it
//! shares with egui's zoom keys, and the panels' requests carried out after it.

use crate::frame::EguiFrame;
use crate::ui::{AppView, UiOutput, app_ui};

impl super::session::Session {
    /// egui's pass over the panels and plots: what to paint, and what the panels asked for.
    pub(super) fn egui_pass(&mut self) -> (EguiFrame, UiOutput) {
        let raw = self.egui_state.take_egui_input(&self.window);
        let mut commands = UiOutput::default();
        let fps = self.fps.2;
        let output = {
            // app_ui puts the panels' gains, the controller and t̄ in the primary vehicle's.
            self.view.set_primary(self.snapshot.report.controller);
            let vehicles = crate::ui::plots::plot_vehicles(&self.view);
            let run = crate::view::RunState::of(&self.snapshot);
            let lesson = self.lesson_view();
            let view = AppView {
                run: &run,
                vehicles: &vehicles,
                scenario: &self.scenario,
                fps,
                panels_prefilled: true,
                lesson,
                lesson_names: &crate::lesson::builtin::NAMES,
            };
            let ui_state = &mut self.ui;
            self.egui_ctx.run_ui(raw, |ui| commands = app_ui(ui, ui_state, &view))
        };
        self.egui_state.handle_platform_output(&self.window, output.platform_output);
        self.sync_scale();
        let ui = EguiFrame {
            primitives: self.egui_ctx.tessellate(output.shapes, output.pixels_per_point),
            textures: output.textures_delta,
            pixels_per_point: output.pixels_per_point,
        };
        (ui, commands)
    }

    /// One UI scale: the text-size control sets egui's zoom factor (from the next frame), and
    /// egui's own Ctrl+plus, Ctrl+minus and Ctrl+0 move the control.
    fn sync_scale(&mut self) {
        let (lo, hi) = crate::ui::state::UI_SCALE_RANGE;
        let zoom = self.egui_ctx.zoom_factor();
        if (self.ui.ui_scale - self.applied_scale).abs() > 1e-4 {
            self.ui.ui_scale = self.ui.ui_scale.clamp(lo, hi);
            self.egui_ctx.set_zoom_factor(self.ui.ui_scale);
        } else if (zoom - self.applied_scale).abs() > 1e-4 {
            self.ui.ui_scale = zoom.clamp(lo, hi);
            if self.ui.ui_scale != zoom {
                self.egui_ctx.set_zoom_factor(self.ui.ui_scale);
            }
        }
        self.applied_scale = self.ui.ui_scale;
    }

    /// Send the panels' commands, then carry out a load the panel asked for.
    pub(super) fn carry_out(&mut self, requested: UiOutput) {
        for c in requested.commands {
            self.dispatch(c);
        }
        if let Some(request) = requested.load {
            self.load_requested(request);
        }
        if let Some(l) = requested.lesson {
            self.lesson_requested(l);
        }
        match requested.freeze {
            Some(true) => self.view.freeze(),
            Some(false) => self.view.unfreeze(),
            None => {}
        }
        if let Some(request) = requested.robust {
            self.robust_requested(request);
        }
        if let Some(request) = requested.tune {
            self.tune_requested(request);
        }
    }
}

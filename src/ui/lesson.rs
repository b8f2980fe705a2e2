//! A lesson on screen (issue 17, item 1): its caption across the bottom of the 3D view, in
//! large type, with the step count and previous / next; and the lessons menu, a side-panel
//! section that lists the built-in lessons and starts one.

use egui::Ui;

/// What the caption shows of the lesson under way.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonView {
    /// The lesson's title.
    pub title: String,
    /// The step shown (0-based) and how many there are.
    pub step: usize,
    /// How many steps the lesson has.
    pub steps: usize,
    /// The step's caption.
    pub caption: String,
    /// It moves on by itself.
    pub auto: bool,
    /// Offer previous / next (not in a recording).
    pub buttons: bool,
}

/// What the caption's buttons and the lessons menu ask for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LessonRequest {
    /// Start the built-in lesson of this name.
    Start(String),
    /// The next step.
    Next,
    /// The step before.
    Previous,
    /// Leave the lesson.
    Stop,
}

/// The caption over the bottom of `scene` (the 3D view's rectangle, points), if a lesson is
/// under way; the button pressed, if any.
pub fn caption_ui(ctx: &egui::Context, scene: egui::Rect, lesson: &LessonView) -> Option<LessonRequest> {
    let mut asked = None;
    let width = (scene.width() - 32.0).clamp(200.0, 900.0);
    // Above the 3D view's key (its bottom 70 points) where the view is tall enough; large type
    // where it is, the body's size in a small one (a small video's).
    let tall = scene.height() > 300.0;
    let lift = if tall { 76.0 } else { 4.0 };
    let grow = (scene.height() / 300.0).clamp(1.0, 1.45);
    // (No fade-in: a video's first frame of a step shows the caption whole.)
    egui::Area::new(egui::Id::unique("lesson-caption"))
        .fade_in(false)
        .fixed_pos(egui::pos2(scene.center().x - width / 2.0, scene.bottom() - lift))
        .pivot(egui::Align2::LEFT_BOTTOM)
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).fill(egui::Color32::from_rgba_unmultiplied(20, 22, 26, 230)).show(
                ui,
                |ui| {
                    ui.set_width(width);
                    ui.horizontal(|ui| {
                        ui.weak(format!("{}  ·  step {} of {}", lesson.title, lesson.step + 1, lesson.steps));
                        if !lesson.buttons {
                            return;
                        }
                        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                            if ui
                                .add_enabled(lesson.step + 1 < lesson.steps, egui::Button::new("next"))
                                .on_hover_text("→")
                                .clicked()
                            {
                                asked = Some(LessonRequest::Next);
                            }
                            if ui
                                .add_enabled(lesson.step > 0, egui::Button::new("previous"))
                                .on_hover_text("←")
                                .clicked()
                            {
                                asked = Some(LessonRequest::Previous);
                            }
                            if lesson.auto {
                                ui.weak("auto");
                            }
                        });
                    });
                    let size = ui.style().text_styles.get(&egui::TextStyle::Body).map_or(14.0, |f| f.size) * grow;
                    ui.label(egui::RichText::new(&lesson.caption).size(size).color(egui::Color32::WHITE));
                },
            );
        });
    asked
}

/// The lessons menu: each built-in lesson with a start button, and stop for the one under way.
pub fn menu_ui(ui: &mut Ui, names: &[&str], current: Option<&LessonView>) -> Option<LessonRequest> {
    let mut asked = None;
    for name in names {
        ui.horizontal(|ui| {
            if ui.button("start").clicked() {
                asked = Some(LessonRequest::Start((*name).to_string()));
            }
            ui.label(*name);
        });
    }
    if let Some(l) = current {
        ui.horizontal(|ui| {
            ui.label(format!("{}: step {} of {}", l.title, l.step + 1, l.steps));
            if ui.button("stop").clicked() {
                asked = Some(LessonRequest::Stop);
            }
        });
    }
    ui.weak("→ / ← or the caption's buttons move between steps; quadlab lesson NAME --auto plays one by itself");
    asked
}

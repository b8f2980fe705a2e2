//! Off-screen figures: panels of time series drawn by egui_plot into an off-screen texture and
//! read back (the reproduction's figures, like the paper's Figures 2-7). The same plotting as
//! the window, on egui's light theme for documents.

use crate::render::target::offscreen_raw_format;
use crate::render::{Gpu, GpuError, OffscreenTarget, RgbaImage};
use egui_plot::{HLine, Line, Plot, PlotPoints, VLine};

/// One line of a panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// The legend's name.
    pub name: String,
    /// sRGB colour.
    pub colour: [u8; 3],
    /// `[t, value]` points in time order.
    pub points: Vec<[f64; 2]>,
    /// A reference line: drawn thinner (egui's dashes drop out along long lines).
    pub dashed: bool,
}

/// One plot of a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Shown above the plot.
    pub title: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Draw ±band as thin horizontal lines (the barrier ±ε of a surface plot).
    pub band: Option<f64>,
    /// The value range shown, when the data's own range would hide what matters.
    pub y_range: Option<(f64, f64)>,
    /// The value axis' quantity and unit (`z (m)`, `δ_z`).
    pub y_label: String,
    /// Times (s) marked by a vertical line: the fault onsets.
    pub marks: Vec<f64>,
}

/// The fault-onset line's colour (the sweep maps' and the window's fault colour, darker for
/// paper).
const FAULT: egui::Color32 = crate::ui::plots::colour(crate::colours::FAULT.light);
/// The ±ε lines' colour (`crate::colours::EPSILON`), apart from the fault's red.
const BAND: egui::Color32 = crate::ui::plots::colour(crate::colours::EPSILON.light);

/// A figure: a title, a caption, and panels laid out in rows of `columns`.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The heading.
    pub title: String,
    /// One line under the heading.
    pub caption: String,
    /// Panels per row (at least 1).
    pub columns: usize,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
}

/// Draw `figure` at `width × height` px on `gpu` and read it back.
pub fn render_figure(gpu: &Gpu, figure: &Figure, width: u32, height: u32) -> Result<RgbaImage, GpuError> {
    let target = OffscreenTarget::new(gpu, width, height)?;
    let ctx = egui::Context::default();
    ctx.set_visuals(egui::Visuals::light());
    let raw = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(width as f32, height as f32))),
        max_texture_side: Some(gpu.device.limits().max_texture_dimension_2d as usize),
        ..Default::default()
    };
    // The first pass lays the fonts out; the second draws with them in place.
    let mut output = ctx.run_ui(raw.clone(), |ui| figure_ui(ui, figure));
    let mut textures = output.textures_delta;
    output = ctx.run_ui(raw, |ui| figure_ui(ui, figure));
    textures.append(output.textures_delta);
    let primitives = ctx.tessellate(output.shapes, output.pixels_per_point);

    let mut renderer =
        egui_wgpu::Renderer::new(&gpu.device, offscreen_raw_format(gpu), egui_wgpu::RendererOptions::default());
    for (id, deltas) in &textures.set {
        for delta in deltas {
            renderer.update_texture(&gpu.device, &gpu.queue, *id, delta);
        }
    }
    let screen = egui_wgpu::ScreenDescriptor { size_in_pixels: [width, height], pixels_per_point: 1.0 };
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    let extra = renderer.update_buffers(&gpu.device, &gpu.queue, &mut encoder, &primitives, &screen);
    {
        let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("figure"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target.raw_view(),
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::WHITE), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let mut pass = pass.forget_lifetime();
        renderer.render(&mut pass, &primitives, &screen);
    }
    target.encode_copy(&mut encoder);
    gpu.queue.submit(extra.into_iter().chain([encoder.finish()]));
    let image = target.read(gpu);
    for id in &textures.free {
        renderer.free_texture(id);
    }
    // Applied above: clear before the delta drops (egui asserts that none goes unhandled).
    textures.clear();
    gpu.check()?;
    image
}

/// The panel's key, outside the plot (over the curves it would hide the newest data): a
/// coloured dash and name per line, then the ±ε and fault marks it draws.
fn key_ui(ui: &mut egui::Ui, panel: &Panel) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 6.0;
        let item = |ui: &mut egui::Ui, colour: egui::Color32, name: &str| {
            // A short thick dash in the line's colour (painted: the font has no box-drawing dash).
            let (rect, _) = ui.allocate_exact_size(egui::vec2(16.0, 10.0), egui::Sense::hover());
            ui.painter().line_segment([rect.left_center(), rect.right_center()], egui::Stroke::new(3.0, colour));
            ui.label(egui::RichText::new(name).small());
        };
        for s in &panel.series {
            let [r, g, b] = s.colour;
            item(ui, egui::Color32::from_rgb(r, g, b), &s.name);
        }
        if panel.band.is_some() {
            item(ui, BAND, "±ε");
        }
        if !panel.marks.is_empty() {
            item(ui, FAULT, "fault");
        }
    });
}

fn figure_ui(ui: &mut egui::Ui, figure: &Figure) {
    // Dark text: egui's light theme draws tick labels too faint for print.
    ui.visuals_mut().override_text_color = Some(egui::Color32::from_gray(20));
    egui::CentralPanel::default().show(ui, |ui| {
        ui.heading(&figure.title);
        ui.label(&figure.caption);
        let columns = figure.columns.max(1);
        let rows = figure.panels.len().div_ceil(columns).max(1);
        // Room under each plot for its time axis' labels (egui_plot draws them below it) and
        // above it for the title and the key.
        let height = ((ui.available_height() - 8.0) / rows as f32 - 72.0).max(60.0);
        for (r, row) in figure.panels.chunks(columns).enumerate() {
            ui.columns(columns, |cols| {
                for (c, panel) in row.iter().enumerate() {
                    cols[c].label(egui::RichText::new(&panel.title).strong());
                    key_ui(&mut cols[c], panel);
                    let id = format!("panel-{r}-{c}");
                    let plot = Plot::new(id)
                        .height(height)
                        .allow_drag(false)
                        .allow_zoom(false)
                        .allow_scroll(false)
                        // The ticks' numbers are faint on egui's light theme: the axis label gives
                        // the span too.
                        .x_axis_label(axis_label(panel))
                        .y_axis_label(panel.y_label.clone())
                        .x_axis_formatter(|m, _| format!("{:.0}", m.value))
                        .x_grid_spacer(egui_plot::uniform_grid_spacer(time_steps));
                    // Explicit bounds: the whole run in time, the data (or the asked range) in value.
                    let (t0, t1) = time_span(panel);
                    let (lo, hi) = panel.y_range.unwrap_or_else(|| value_span(panel));
                    plot.show(&mut cols[c], |p| {
                        p.set_plot_bounds(egui_plot::PlotBounds::from_min_max([t0, lo], [t1, hi]));
                        for s in &panel.series {
                            let [r, g, b] = s.colour;
                            let mut line = Line::new(s.name.clone(), PlotPoints::from(s.points.clone()))
                                .color(egui::Color32::from_rgb(r, g, b))
                                .width(1.2);
                            if s.dashed {
                                // egui's dashes drop out along a long polyline: a thin grey line.
                                line = line.width(0.8);
                            }
                            p.line(line);
                        }
                        if let Some(b) = panel.band {
                            for v in [b, -b] {
                                p.hline(HLine::new("±ε", v).color(BAND).width(0.8));
                            }
                        }
                        for &t in &panel.marks {
                            p.vline(VLine::new("fault", t).color(FAULT).width(1.0));
                        }
                    });
                }
            });
        }
    });
}

/// The time grid's steps: 1, 5 and 25 times a step of about a sixtieth of the span shown (1, 2
/// or 5 times a power of ten): on a 60 s run lines every 1, 5 and 25 s, labels every 10 s.
fn time_steps(input: egui_plot::GridInput) -> [f64; 3] {
    let span = (input.bounds.1 - input.bounds.0).abs().max(1e-9);
    let raw = span / 60.0;
    let power = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * power).find(|s| *s >= raw).unwrap_or(10.0 * power);
    [step, step * 5.0, step * 25.0]
}

/// The time axis' label: its span in seconds.
fn axis_label(panel: &Panel) -> String {
    let (t0, t1) = time_span(panel);
    format!("t (s), {t0:.0} to {t1:.0}")
}

/// The values' range with a 5 % margin (a flat line gets ±1 around it).
fn value_span(panel: &Panel) -> (f64, f64) {
    let vs = panel.series.iter().flat_map(|s| s.points.iter().map(|p| p[1])).filter(|v| v.is_finite());
    let (lo, hi) = vs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    (lo - pad, hi + pad)
}

fn time_span(panel: &Panel) -> (f64, f64) {
    let ts = panel.series.iter().flat_map(|s| s.points.iter().map(|p| p[0]));
    let (lo, hi) = ts.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| (lo.min(t), hi.max(t)));
    if lo.is_finite() && hi > lo { (lo, hi) } else { (0.0, 1.0) }
}

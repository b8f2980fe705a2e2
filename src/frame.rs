//! The composite frame: the 3D scene into the area between the panels, then egui on top, into
//! any texture view. The window passes its surface texture; screenshots and (later) videos pass
//! an off-screen texture: the same pixels the user sees (DESIGN.md §3).

use crate::render::{Camera, FramePolicy, Renderer, Scene, Viewport};

/// The 3D view's rectangle in a `target` (w, h px) frame of the window's layout: the frame less
/// the side panel and the plot panel (their sizes in points, from `ui::layout`).
pub fn scene_viewport(target: (u32, u32), pixels_per_point: f32) -> Viewport {
    let (width, height) = target;
    let left = (crate::ui::layout::SIDE_PANEL_WIDTH * pixels_per_point) as u32;
    let bottom = (crate::ui::layout::PLOT_PANEL_HEIGHT * pixels_per_point) as u32;
    Viewport {
        x: left.min(width.saturating_sub(1)),
        y: 0,
        width: width.saturating_sub(left).max(1),
        height: height.saturating_sub(bottom).max(1),
    }
}

/// The 3D view's rectangle in a `target` (w, h px) frame: `rect` (points, the area the panels
/// left this frame) at `pixels_per_point`, held inside the frame and at least 1 × 1.
pub fn viewport_in(target: (u32, u32), rect: egui::Rect, pixels_per_point: f32) -> Viewport {
    let (width, height) = target;
    let px = |v: f32| (v * pixels_per_point).round().max(0.0) as u32;
    let x = px(rect.min.x).min(width.saturating_sub(1));
    let y = px(rect.min.y).min(height.saturating_sub(1));
    Viewport {
        x,
        y,
        width: px(rect.max.x).min(width).saturating_sub(x).max(1),
        height: px(rect.max.y).min(height).saturating_sub(y).max(1),
    }
}

/// The 3D view's text scale for UI scale `ui_scale`: the caption follows egui's text. In
/// presentation mode the 3D view is the frame's upper half, and its text (sized by the view's
/// height) is brought back to the frame's `frame_h` scale: large type for the back of the hall.
pub fn text_scale(ui_scale: f32, present: bool, frame_h: u32, view_h: u32) -> f32 {
    if present { ui_scale * frame_h as f32 / view_h.max(1) as f32 } else { ui_scale }
}

/// An egui context drawing as `policy` says (feathering off on a CPU rasteriser).
pub fn egui_context(policy: &FramePolicy) -> egui::Context {
    let ctx = egui::Context::default();
    if !policy.feathering {
        ctx.tessellation_options_mut(|o| o.feathering = false);
    }
    ctx
}

/// egui's output of one frame, ready to paint.
pub struct EguiFrame {
    /// Tessellated shapes.
    pub primitives: Vec<egui::ClippedPrimitive>,
    /// Textures to upload and to free.
    pub textures: egui::TexturesDelta,
    /// Physical pixels per egui point.
    pub pixels_per_point: f32,
}

/// The 3D renderer and egui's renderer. The 3D pass writes linear colour through an sRGB view;
/// egui writes gamma-encoded colour through a plain view of the same texture where the target
/// allows it (on Mesa's CPU rasteriser the sRGB path costs egui two `pow` per pixel and halved
/// the window's frame rate).
pub struct FrameRenderer {
    /// The 3D pass.
    pub scene: Renderer,
    egui: egui_wgpu::Renderer,
}

impl FrameRenderer {
    /// The 3D pass into views of `scene_format` with `samples` MSAA samples, egui into views of
    /// `egui_format` (the same format, or its non-sRGB twin).
    pub fn new(
        device: &wgpu::Device,
        scene_format: wgpu::TextureFormat,
        egui_format: wgpu::TextureFormat,
        samples: u32,
    ) -> FrameRenderer {
        FrameRenderer {
            scene: Renderer::new(device, scene_format, samples),
            egui: egui_wgpu::Renderer::new(device, egui_format, egui_wgpu::RendererOptions::default()),
        }
    }

    /// The renderer of `policy`'s frames (its MSAA samples), the 3D pass into views of
    /// `scene_format` and egui into views of `egui_format`.
    pub fn with_policy(
        device: &wgpu::Device,
        scene_format: wgpu::TextureFormat,
        egui_format: wgpu::TextureFormat,
        policy: &FramePolicy,
    ) -> FrameRenderer {
        FrameRenderer::new(device, scene_format, egui_format, policy.samples)
    }

    /// Clear the 3D pass to `ctx`'s panel colour, so that egui can leave the panels unfilled
    /// ([`crate::ui::AppView::panels_prefilled`]): on a CPU rasteriser filling them was a third
    /// of egui's cost per frame, and a clear is nearly free.
    pub fn clear_to_panels(&mut self, ctx: &egui::Context) {
        let fill = egui::Rgba::from(crate::ui::layout::panel_fill(ctx));
        self.scene.set_clear_colour([fill.r(), fill.g(), fill.b()].map(f64::from));
    }

    /// Encode one frame (`target` px): the scene in `viewport` through `views.0`, then `ui` over
    /// all through `views.1` (two views of one texture).
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        views: (&wgpu::TextureView, &wgpu::TextureView),
        target: (u32, u32),
        viewport: Viewport,
        scene: &Scene,
        camera: &Camera,
        ui: &EguiFrame,
    ) {
        let (scene_view, view) = views;
        self.scene.encode_viewport(device, queue, encoder, scene_view, target, viewport, scene, camera);
        for (id, deltas) in &ui.textures.set {
            for delta in deltas {
                self.egui.update_texture(device, queue, *id, delta);
            }
        }
        let screen =
            egui_wgpu::ScreenDescriptor { size_in_pixels: [target.0, target.1], pixels_per_point: ui.pixels_per_point };
        let extra = self.egui.update_buffers(device, queue, encoder, &ui.primitives, &screen);
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Load, store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let mut pass = pass.forget_lifetime();
            self.egui.render(&mut pass, &ui.primitives, &screen);
        }
        if !extra.is_empty() {
            queue.submit(extra);
        }
    }

    /// Upload egui's texture changes without drawing (a renderer that did not draw this frame
    /// must still see every texture egui made, or its next frame lacks the font).
    pub fn sync_textures(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, ui: &EguiFrame) {
        for (id, deltas) in &ui.textures.set {
            for delta in deltas {
                self.egui.update_texture(device, queue, *id, delta);
            }
        }
    }

    /// Free the textures egui no longer needs (after the frame was submitted).
    pub fn free_textures(&mut self, ui: &EguiFrame) {
        for id in &ui.textures.free {
            self.egui.free_texture(id);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_3d_view_is_the_rect_the_panels_left_in_pixels_held_inside_the_frame() {
        let rect = egui::Rect::from_min_max(egui::pos2(300.0, 0.0), egui::pos2(1280.0, 490.0));
        let v = viewport_in((1920, 1080), rect, 1.5);
        assert_eq!((v.x, v.y, v.width, v.height), (450, 0, 1470, 735));
        // A rect past the frame is cut to it, and never empty.
        let past = egui::Rect::from_min_max(egui::pos2(2000.0, 900.0), egui::pos2(3000.0, 2000.0));
        let v = viewport_in((1280, 720), past, 1.0);
        assert!(v.x < 1280 && v.y < 720 && v.width >= 1 && v.height >= 1, "{v:?}");
    }

    #[test]
    fn the_3d_text_follows_the_ui_scale_and_in_presentation_mode_the_whole_frame() {
        assert_eq!(text_scale(1.5, false, 720, 490), 1.5);
        assert_eq!(text_scale(1.5, true, 720, 360), 3.0);
        assert!(text_scale(1.0, true, 720, 0).is_finite());
    }
}

//! Vertex buffers that grow as their content does.

/// A vertex buffer that grows to the largest content seen, never past the device's buffer limit.
pub struct Growable {
    label: &'static str,
    /// The buffer, once something was uploaded.
    pub buffer: Option<wgpu::Buffer>,
    capacity_bytes: u64,
}

impl Growable {
    /// An empty buffer named `label`.
    pub fn new(label: &'static str) -> Growable {
        Growable { label, buffer: None, capacity_bytes: 0 }
    }

    /// Upload whole items of `item_bytes` each; returns how many were dropped because the
    /// device's `max_buffer_size` cannot hold them all.
    pub fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8], item_bytes: usize) -> usize {
        let limit = device.limits().max_buffer_size;
        let fit = (limit / item_bytes as u64) as usize * item_bytes;
        let kept = &bytes[..bytes.len().min(fit)];
        let dropped = (bytes.len() - kept.len()) / item_bytes.max(1);
        let needed = kept.len() as u64;
        if needed == 0 {
            return dropped;
        }
        if needed > self.capacity_bytes || self.buffer.is_none() {
            let capacity = needed.next_power_of_two().max(4096).min(fit as u64).max(needed);
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(self.label),
                size: capacity,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
            self.capacity_bytes = capacity;
        }
        if let Some(b) = &self.buffer {
            queue.write_buffer(b, 0, kept);
        }
        dropped
    }
}

//! The GPU context: instance, adapter, device and queue, with wgpu's panicking default error
//! handler replaced by one that records errors for the caller to report (DESIGN.md §5).
//!
//! Adapter choice: `WGPU_BACKEND` limits the backends (wgpu's own variable); `WGPU_ADAPTER_NAME`
//! picks the first adapter whose name contains it (case-insensitive) and is an error when none
//! does. Otherwise a real GPU (discrete, integrated, virtual) is preferred over a CPU driver
//! (Mesa's lavapipe or llvmpipe), and Vulkan over GL among equals.

use std::sync::{Arc, Mutex, PoisonError};

/// What can go wrong with the GPU, each with what to do about it.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// No adapter on any enabled backend.
    #[error(
        "no usable GPU adapter (backends tried: {backends}). Install a GPU driver, or Mesa's CPU \
         drivers: `apt-get install mesa-vulkan-drivers libvulkan1` (Vulkan, lavapipe) or \
         `libegl1 libgl1-mesa-dri` (GL, llvmpipe); WGPU_BACKEND limits the backends tried"
    )]
    NoAdapter {
        /// The backends searched.
        backends: String,
    },
    /// `WGPU_ADAPTER_NAME` matched nothing.
    #[error("WGPU_ADAPTER_NAME={wanted:?} matches no adapter; available: {available}")]
    NoAdapterNamed {
        /// The requested name.
        wanted: String,
        /// The adapters that exist.
        available: String,
    },
    /// The adapter refused to give a device.
    #[error("the adapter {adapter} gave no device: {reason}")]
    Device {
        /// The adapter's name.
        adapter: String,
        /// wgpu's message.
        reason: String,
    },
    /// A frame size of zero or beyond a limit of the device (see `limits`).
    #[error("frame size {width}x{height} is not allowed on {adapter}: {limit}")]
    Size {
        /// Requested width (px).
        width: u32,
        /// Requested height (px).
        height: u32,
        /// The limit it breaks.
        limit: super::limits::SizeLimit,
        /// The adapter's name.
        adapter: String,
    },
    /// wgpu reported a validation or out-of-memory error, or lost the device.
    #[error("GPU error on {adapter}: {message}")]
    Runtime {
        /// The adapter's name.
        adapter: String,
        /// What wgpu said (the first error, and how many followed).
        message: String,
    },
    /// Reading a frame back failed.
    #[error("reading the frame back from {adapter} failed: {reason}")]
    Readback {
        /// The adapter's name.
        adapter: String,
        /// Why.
        reason: String,
    },
}

/// Errors reported asynchronously by wgpu, kept until [`Gpu::check`] collects them.
#[derive(Debug, Default)]
struct ErrorLog {
    messages: Vec<String>,
    lost: bool,
}

/// An adapter, its device and queue, and the error log they report into.
pub struct Gpu {
    /// The wgpu instance (a window creates its surface from it).
    pub instance: wgpu::Instance,
    /// The chosen adapter.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// What the adapter says it is.
    pub info: wgpu::AdapterInfo,
    errors: Arc<Mutex<ErrorLog>>,
}

/// Rank of an adapter type: lower is preferred.
fn type_rank(t: wgpu::DeviceType) -> u8 {
    match t {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Cpu => 3,
        wgpu::DeviceType::Other => 4,
    }
}

fn backend_rank(b: wgpu::Backend) -> u8 {
    match b {
        wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12 => 0,
        wgpu::Backend::Gl => 1,
        _ => 2,
    }
}

/// A one-line description of an adapter: name, type, backend.
pub fn describe(info: &wgpu::AdapterInfo) -> String {
    format!("{} ({:?}, {:?})", info.name, info.device_type, info.backend)
}

impl Gpu {
    /// A device without a window, on the preferred adapter (see the module doc and
    /// `headless_adapter`).
    pub fn headless() -> Result<Gpu, GpuError> {
        let (instance, adapter) = headless_adapter()?;
        Gpu::with_adapter(instance, adapter)
    }

    /// A device on `adapter` of `instance`, with the error handlers installed.
    pub fn with_adapter(instance: wgpu::Instance, adapter: wgpu::Adapter) -> Result<Gpu, GpuError> {
        let info = adapter.get_info();
        let desc = wgpu::DeviceDescriptor {
            label: Some("quadlab"),
            required_features: wgpu::Features::empty(),
            required_limits: device_limits(&adapter),
            ..Default::default()
        };
        let (device, queue) = pollster::block_on(adapter.request_device(&desc))
            .map_err(|e| GpuError::Device { adapter: describe(&info), reason: e.to_string() })?;
        let errors = Arc::new(Mutex::new(ErrorLog::default()));
        let sink = Arc::clone(&errors);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            let mut log = sink.lock().unwrap_or_else(PoisonError::into_inner);
            if log.messages.len() < 64 {
                log.messages.push(e.to_string());
            }
        }));
        let sink = Arc::clone(&errors);
        device.set_device_lost_callback(move |reason, message| {
            let mut log = sink.lock().unwrap_or_else(PoisonError::into_inner);
            log.lost = true;
            log.messages.push(format!("device lost ({reason:?}): {message}"));
        });
        Ok(Gpu { instance, adapter, device, queue, info, errors })
    }

    /// The adapter's one-line description.
    pub fn adapter_name(&self) -> String {
        describe(&self.info)
    }

    /// Refuse a frame size of zero or beyond the device's limits (`limits::check_frame_size`).
    pub fn check_size(&self, width: u32, height: u32) -> Result<(), GpuError> {
        super::limits::check_frame_size(&self.device.limits(), width, height).map_err(|limit| GpuError::Size {
            width,
            height,
            limit,
            adapter: self.adapter_name(),
        })
    }

    /// Whether textures can be seen through views of another format (the sRGB twin of a plain
    /// format). Mesa's GL driver cannot (`DownlevelFlags::VIEW_FORMATS`).
    pub fn has_view_formats(&self) -> bool {
        self.adapter.get_downlevel_capabilities().flags.contains(wgpu::DownlevelFlags::VIEW_FORMATS)
    }

    /// The errors wgpu reported since the last check, as one error; `Ok` when there were none.
    pub fn check(&self) -> Result<(), GpuError> {
        let mut log = self.errors.lock().unwrap_or_else(PoisonError::into_inner);
        if log.messages.is_empty() {
            return Ok(());
        }
        let n = log.messages.len();
        let mut message = log.messages.remove(0);
        if n > 1 {
            message.push_str(&format!(" (and {} more)", n - 1));
        }
        log.messages.clear();
        Err(GpuError::Runtime { adapter: self.adapter_name(), message })
    }

    /// Whether the device has been lost (it cannot be used again).
    pub fn is_lost(&self) -> bool {
        self.errors.lock().unwrap_or_else(PoisonError::into_inner).lost
    }

    /// The largest MSAA sample count up to `wanted` that `format` supports here (1 = off).
    pub fn msaa_samples(&self, format: wgpu::TextureFormat, wanted: u32) -> u32 {
        let flags = self.adapter.get_texture_format_features(format).flags;
        [16, 8, 4, 2].into_iter().find(|&n| n <= wanted && flags.sample_count_supported(n)).unwrap_or(1)
    }
}

/// The limits a device on `adapter` is asked for: wgpu's downlevel defaults (what every
/// backend, GL included, offers; buffers up to 256 MiB) with the adapter's own texture sizes.
pub fn device_limits(adapter: &wgpu::Adapter) -> wgpu::Limits {
    wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits())
}

/// The instance and adapter [`Gpu::headless`] uses.
///
/// Without `WGPU_BACKEND`, the native backends (Vulkan, Metal, DX12) are tried first and GL
/// only when they have no adapter: GL's EGL start-up probes for a display and prints noise on
/// a headless machine.
fn headless_adapter() -> Result<(wgpu::Instance, wgpu::Adapter), GpuError> {
    let explicit = std::env::var_os("WGPU_BACKEND").is_some();
    let desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    let all = desc.backends;
    let native = all & (wgpu::Backends::VULKAN | wgpu::Backends::METAL | wgpu::Backends::DX12);
    if !explicit && !native.is_empty() {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor { backends: native, ..desc });
        if let Ok(adapter) = pick_adapter(&instance, native, None) {
            return Ok((instance, adapter));
        }
    }
    let desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    let instance = wgpu::Instance::new(desc);
    let adapter = pick_adapter(&instance, all, None)?;
    Ok((instance, adapter))
}

/// Check a `width × height` frame against the limits of the adapter [`Gpu::headless`] would
/// choose, without making a device: what `render`, `record` and `reproduce` do before any
/// work, so that a bad size is refused at once.
pub fn check_headless_size(width: u32, height: u32) -> Result<(), GpuError> {
    let (_, adapter) = headless_adapter()?;
    super::limits::check_frame_size(&device_limits(&adapter), width, height).map_err(|limit| GpuError::Size {
        width,
        height,
        limit,
        adapter: describe(&adapter.get_info()),
    })
}

/// Choose an adapter of `instance` on `backends`, compatible with `surface` when given.
pub fn pick_adapter(
    instance: &wgpu::Instance,
    backends: wgpu::Backends,
    surface: Option<&wgpu::Surface<'_>>,
) -> Result<wgpu::Adapter, GpuError> {
    let mut adapters: Vec<wgpu::Adapter> = pollster::block_on(instance.enumerate_adapters(backends))
        .into_iter()
        .filter(|a| surface.is_none_or(|s| a.is_surface_supported(s)))
        .collect();
    if let Ok(wanted) = std::env::var("WGPU_ADAPTER_NAME") {
        let needle = wanted.to_lowercase();
        let available = adapters.iter().map(|a| describe(&a.get_info())).collect::<Vec<_>>().join("; ");
        return adapters
            .into_iter()
            .find(|a| a.get_info().name.to_lowercase().contains(&needle))
            .ok_or(GpuError::NoAdapterNamed { wanted, available });
    }
    adapters.sort_by_key(|a| {
        let i = a.get_info();
        (type_rank(i.device_type), backend_rank(i.backend))
    });
    adapters.into_iter().next().ok_or_else(|| GpuError::NoAdapter { backends: format!("{backends:?}") })
}

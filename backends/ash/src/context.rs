//! Instance, validation messenger, device, queue and allocator: the state
//! every buffer and kernel shares and outlives them through an `Arc`.

use crate::conversions::{api, poisoned};
use crate::validation::{self, gpu_assisted, on_message, VALIDATION_LAYER};
use ash::vk;
use ddgi::backend::BackendError;
use gpu_allocator::vulkan::{Allocator, AllocatorCreateDesc};
use std::ffi::{c_void, CStr};
use std::sync::Mutex;

pub(crate) struct Context {
    /// Keeps the Vulkan loader library loaded.
    _entry: ash::Entry,
    pub instance: ash::Instance,
    pub device: ash::Device,
    pub queue: Mutex<vk::Queue>,
    pub command_pool: Mutex<vk::CommandPool>,
    pub allocator: Mutex<Option<Allocator>>,
    pub properties: vk::PhysicalDeviceProperties,
    pub timestamp_valid_bits: u32,
    /// When the last submission left the host (for host-time measurement).
    pub submitted_at: Mutex<Option<std::time::Instant>>,
    debug: Option<(ash::ext::debug_utils::Instance, vk::DebugUtilsMessengerEXT)>,
    /// Validation messages since the last check; boxed so the messenger's
    /// user-data pointer stays valid.
    pub messages: Box<Mutex<Vec<String>>>,
    /// False for a device the caller lent us: then only what we created
    /// (command pool, allocator) is destroyed with the Context.
    owns_device: bool,
    /// Set once a call returned VK_ERROR_DEVICE_LOST: the device is gone
    /// for good, so every later call fails at once with the same reason.
    pub lost: Mutex<Option<String>>,
    /// Fault injection (tests only): the next submission reports a loss.
    #[cfg(feature = "fault-injection")]
    pub inject_loss: std::sync::atomic::AtomicBool,
}

/// A Vulkan device that an engine already has, lent to ddgi.
pub struct ExistingDevice {
    /// A clone of the engine's Entry: ddgi's copy keeps the loader loaded
    /// only as long as ddgi needs it, so the engine keeps its own.
    pub entry: ash::Entry,
    pub instance: ash::Instance,
    pub physical: vk::PhysicalDevice,
    pub device: ash::Device,
    /// A family with COMPUTE; ddgi uses its queue 0 (the caller must not
    /// use that queue from another thread while ddgi runs).
    pub queue_family: u32,
}

// SAFETY: every Vulkan handle that is externally synchronised (queue,
// command pool, allocator) sits behind a Mutex; the rest are thread-safe.
unsafe impl Send for Context {}
unsafe impl Sync for Context {}

fn has_extension(instance: &ash::Instance, physical: vk::PhysicalDevice, name: &CStr) -> bool {
    // SAFETY: a query on a valid physical device.
    unsafe { instance.enumerate_device_extension_properties(physical) }
        .map(|all| all.iter().any(|e| e.extension_name_as_c_str() == Ok(name)))
        .unwrap_or(false)
}

impl Context {
    /// Drain validation messages: any at all is an error.
    pub fn check_validation(&self) -> Result<(), BackendError> {
        validation::drain(&self.messages)
    }

    pub fn new(validation: bool, device_filter: &str) -> Result<Self, BackendError> {
        // SAFETY: loading the system Vulkan loader; its absence is an error.
        let entry = unsafe { ash::Entry::load() }.map_err(|e| {
            BackendError::NoDevice(format!(
                "no Vulkan loader ({e}): apt-get install libvulkan1 mesa-vulkan-drivers"
            ))
        })?;
        let messages = Box::new(Mutex::new(Vec::new()));
        let mut layers = Vec::new();
        let mut extensions = Vec::new();
        if validation {
            // SAFETY: plain enumeration through a loaded entry.
            let available = unsafe { entry.enumerate_instance_layer_properties() }
                .map_err(api("enumerate layers"))?;
            if !available
                .iter()
                .any(|l| l.layer_name_as_c_str() == Ok(VALIDATION_LAYER))
            {
                return Err(BackendError::NoDevice(
                    "the Khronos validation layer is missing: apt-get install vulkan-validationlayers"
                        .into(),
                ));
            }
            layers.push(VALIDATION_LAYER.as_ptr());
            extensions.push(ash::ext::debug_utils::NAME.as_ptr());
            if gpu_assisted() {
                // The layer itself provides this instance extension.
                extensions.push(ash::ext::validation_features::NAME.as_ptr());
            }
        }
        // GPU-assisted checks, plus the descriptor-set slot they bind their
        // output buffer to reserved so that they never displace ours.
        let enables = [
            vk::ValidationFeatureEnableEXT::GPU_ASSISTED,
            vk::ValidationFeatureEnableEXT::GPU_ASSISTED_RESERVE_BINDING_SLOT,
        ];
        let mut features =
            vk::ValidationFeaturesEXT::default().enabled_validation_features(&enables);
        let app = vk::ApplicationInfo::default()
            .application_name(c"ddgi")
            .api_version(vk::API_VERSION_1_1);
        let mut messenger_info = vk::DebugUtilsMessengerCreateInfoEXT::default()
            .message_severity(
                vk::DebugUtilsMessageSeverityFlagsEXT::WARNING
                    | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR,
            )
            .message_type(
                vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                    | vk::DebugUtilsMessageTypeFlagsEXT::GENERAL,
            )
            .pfn_user_callback(Some(on_message))
            .user_data(&*messages as *const Mutex<Vec<String>> as *mut c_void);
        let mut create = vk::InstanceCreateInfo::default()
            .application_info(&app)
            .enabled_layer_names(&layers)
            .enabled_extension_names(&extensions);
        if validation {
            // Also catches messages from instance creation itself.
            create = create.push_next(&mut messenger_info);
            if gpu_assisted() {
                create = create.push_next(&mut features);
            }
        }
        // SAFETY: the create info and everything it points to live here.
        let instance = unsafe { entry.create_instance(&create, None) }.map_err(|e| {
            BackendError::NoDevice(format!(
                "vkCreateInstance: {e}: is a Vulkan driver installed?"
            ))
        })?;
        let debug = if validation {
            let utils = ash::ext::debug_utils::Instance::new(&entry, &instance);
            // SAFETY: valid instance with the extension enabled.
            let messenger = unsafe { utils.create_debug_utils_messenger(&messenger_info, None) }
                .map_err(api("create messenger"))?;
            Some((utils, messenger))
        } else {
            None
        };
        match Self::open_device(&instance, device_filter) {
            Ok((physical, device, queue_family, properties, timestamp_valid_bits)) => Self::finish(
                entry,
                instance,
                debug,
                messages,
                (
                    physical,
                    device,
                    queue_family,
                    properties,
                    timestamp_valid_bits,
                ),
            ),
            Err(e) => {
                // SAFETY: nothing else was created from this instance.
                unsafe {
                    if let Some((utils, messenger)) = &debug {
                        utils.destroy_debug_utils_messenger(*messenger, None);
                    }
                    instance.destroy_instance(None);
                }
                Err(e)
            }
        }
    }

    #[allow(clippy::type_complexity)]
    fn open_device(
        instance: &ash::Instance,
        device_filter: &str,
    ) -> Result<
        (
            vk::PhysicalDevice,
            ash::Device,
            u32,
            vk::PhysicalDeviceProperties,
            u32,
        ),
        BackendError,
    > {
        // SAFETY: queries on a valid instance.
        let physicals =
            unsafe { instance.enumerate_physical_devices() }.map_err(api("enumerate devices"))?;
        for physical in physicals {
            // SAFETY: `physical` came from this instance.
            let properties = unsafe { instance.get_physical_device_properties(physical) };
            let name = properties
                .device_name_as_c_str()
                .map_or_else(|_| String::new(), |n| n.to_string_lossy().into_owned());
            if !name.contains(device_filter) || properties.api_version < vk::API_VERSION_1_1 {
                continue;
            }
            // SAFETY: as above.
            let families =
                unsafe { instance.get_physical_device_queue_family_properties(physical) };
            let Some((family, props)) = families
                .iter()
                .enumerate()
                .find(|(_, f)| f.queue_flags.contains(vk::QueueFlags::COMPUTE))
            else {
                continue;
            };
            let family = family as u32;
            let priorities = [1.0];
            let queues = [vk::DeviceQueueCreateInfo::default()
                .queue_family_index(family)
                .queue_priorities(&priorities)];
            // GPU-assisted validation checks buffer bounds only on a device
            // with descriptor indexing enabled (the layer's
            // docs/gpu_validation.md). lavapipe 22.3 lacks the extension,
            // so there the layer instruments shaders but checks no bounds.
            let indexing = [ash::ext::descriptor_indexing::NAME.as_ptr()];
            let mut create = vk::DeviceCreateInfo::default().queue_create_infos(&queues);
            if gpu_assisted()
                && has_extension(instance, physical, ash::ext::descriptor_indexing::NAME)
            {
                create = create.enabled_extension_names(&indexing);
            }
            // SAFETY: valid physical device and create info.
            let device = unsafe { instance.create_device(physical, &create, None) }
                .map_err(api("vkCreateDevice"))?;
            return Ok((
                physical,
                device,
                family,
                properties,
                props.timestamp_valid_bits,
            ));
        }
        Err(BackendError::NoDevice(format!(
            "no Vulkan 1.1 device with a compute queue matching \"{device_filter}\": apt-get install mesa-vulkan-drivers"
        )))
    }

    #[allow(clippy::type_complexity)]
    fn finish(
        entry: ash::Entry,
        instance: ash::Instance,
        debug: Option<(ash::ext::debug_utils::Instance, vk::DebugUtilsMessengerEXT)>,
        messages: Box<Mutex<Vec<String>>>,
        (physical, device, queue_family, properties, timestamp_valid_bits): (
            vk::PhysicalDevice,
            ash::Device,
            u32,
            vk::PhysicalDeviceProperties,
            u32,
        ),
    ) -> Result<Self, BackendError> {
        // SAFETY: the family was requested with one queue.
        let queue = unsafe { device.get_device_queue(queue_family, 0) };
        let mut context = Self {
            _entry: entry,
            instance,
            device,
            queue: Mutex::new(queue),
            command_pool: Mutex::new(vk::CommandPool::null()),
            allocator: Mutex::new(None),
            properties,
            timestamp_valid_bits,
            submitted_at: Mutex::new(None),
            debug,
            messages,
            owns_device: true,
            lost: Mutex::new(None),
            #[cfg(feature = "fault-injection")]
            inject_loss: Default::default(),
        };
        // From here on a failure drops `context`, which frees what exists.
        let pool_info = vk::CommandPoolCreateInfo::default()
            .queue_family_index(queue_family)
            .flags(vk::CommandPoolCreateFlags::TRANSIENT);
        // SAFETY: valid device.
        let pool = unsafe { context.device.create_command_pool(&pool_info, None) }
            .map_err(api("vkCreateCommandPool"))?;
        *context.command_pool.get_mut().map_err(poisoned)? = pool;
        let allocator = Allocator::new(&AllocatorCreateDesc {
            instance: context.instance.clone(),
            device: context.device.clone(),
            physical_device: physical,
            debug_settings: Default::default(),
            buffer_device_address: false,
            allocation_sizes: Default::default(),
        })
        .map_err(|e| BackendError::Api(format!("allocator: {e}")))?;
        *context.allocator.get_mut().map_err(poisoned)? = Some(allocator);
        Ok(context)
    }

    /// Wrap a caller's device: no validation messenger, and the device and
    /// instance stay the caller's to destroy (after every ddgi object).
    pub fn existing(lent: ExistingDevice) -> Result<Self, BackendError> {
        let ExistingDevice {
            entry,
            instance,
            physical,
            device,
            queue_family,
        } = lent;
        // SAFETY: queries on the caller's valid handles.
        let (properties, families) = unsafe {
            (
                instance.get_physical_device_properties(physical),
                instance.get_physical_device_queue_family_properties(physical),
            )
        };
        let family = families
            .get(queue_family as usize)
            .filter(|f| f.queue_flags.contains(vk::QueueFlags::COMPUTE))
            .ok_or_else(|| {
                BackendError::NoDevice(format!("queue family {queue_family} has no compute queue"))
            })?;
        let bits = family.timestamp_valid_bits;
        let mut context = Self::finish(
            entry,
            instance,
            None,
            Box::new(Mutex::new(Vec::new())),
            (physical, device, queue_family, properties, bits),
        )?;
        context.owns_device = false;
        Ok(context)
    }
}

impl Drop for Context {
    fn drop(&mut self) {
        // SAFETY: every buffer and kernel holds an Arc<Context>, so nothing
        // created from this device is alive any more.
        unsafe {
            let _ = self.device.device_wait_idle();
            if let Ok(mut a) = self.allocator.lock() {
                a.take();
            }
            if let Ok(pool) = self.command_pool.lock() {
                if *pool != vk::CommandPool::null() {
                    self.device.destroy_command_pool(*pool, None);
                }
            }
            if !self.owns_device {
                return;
            }
            self.device.destroy_device(None);
            if let Some((utils, messenger)) = &self.debug {
                utils.destroy_debug_utils_messenger(*messenger, None);
            }
            self.instance.destroy_instance(None);
        }
    }
}

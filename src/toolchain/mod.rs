//! The kernel toolchain: compose WGSL, validate it with naga, resolve
//! overrides, translate to SPIR-V 1.3, GLSL 450 / ES 310 and MSL 2.1, and
//! reflect the bindings and workgroup size that a backend needs.

mod compose;
pub mod snapshot;
pub mod spvasm;
mod translate;

pub use compose::{compose, Composed};

use crate::kernels::{self, KernelId};
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// What can go wrong turning a WGSL file into runnable kernels. Every
/// variant that points into source names the original file and line.
#[derive(Debug, thiserror::Error)]
pub enum KernelError {
    #[error("{0}: no such kernel file")]
    UnknownFile(String),
    #[error("{file}:{line}: cannot include \"{target}\": no such kernel file")]
    Include {
        file: String,
        line: usize,
        target: String,
    },
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    #[error("{file}:{line}: invalid: {message}")]
    Validation {
        file: String,
        line: usize,
        message: String,
    },
    #[error("{kernel}: no compute entry point named `{kernel}`")]
    NoEntryPoint { kernel: String },
    #[error("{kernel}: override: {message}")]
    Override { kernel: String, message: String },
    #[error("{kernel}: {target} writer: {message}")]
    Translate {
        kernel: String,
        target: &'static str,
        message: String,
    },
}

/// How a kernel uses one resource binding.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BindingKind {
    Uniform,
    StorageRead,
    StorageReadWrite,
}

/// One resource binding of a kernel, as reflected from the naga module.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Binding {
    pub group: u32,
    pub binding: u32,
    pub kind: BindingKind,
    /// Bytes of the fixed part (one element for a runtime-sized array).
    pub min_size: u64,
    /// The Vulkan binding number in the SPIR-V we write: the entry point's
    /// bindings of each group numbered 0, 1, ... in binding order. wgpu's
    /// Vulkan backend compacts descriptor bindings this way, so passthrough
    /// SPIR-V must already use these numbers; ash uses them too.
    pub slot: u32,
}

/// A kernel ready for every backend: one entry point, overrides resolved.
#[derive(Clone, Debug)]
pub struct CompiledKernel {
    pub id: KernelId,
    /// Composed WGSL, what the wgpu WGSL path compiles itself.
    pub wgsl: String,
    /// The override values this kernel was compiled with (WGSL path input).
    pub constants: Vec<(String, f64)>,
    pub spirv: Vec<u32>,
    /// Desktop GLSL 450, bindings numbered the way wgpu's GL backend assigns
    /// slots, so it can run through wgpu-gl passthrough.
    pub glsl: String,
    pub glsl_es: String,
    pub msl: String,
    /// The bindings the entry point uses, sorted by (group, binding).
    pub bindings: Vec<Binding>,
    pub workgroup_size: [u32; 3],
}

/// Compile an embedded kernel with the given override values.
pub fn compile(id: KernelId, overrides: &[(&str, f64)]) -> Result<CompiledKernel, KernelError> {
    let lookup = |path: &str| match id.text {
        Some(text) if path == id.file => Some(text),
        _ => kernels::source(path),
    };
    let composed = compose(id.file, &lookup)?;
    compile_composed(id, &composed, overrides)
}

/// A user's own WGSL with each `// #include "lib/..."` line replaced by
/// ddgi's embedded library, e.g. lib/irradiance.wgsl for the sampling
/// function (which then expects the volume at bindings 14..17).
pub fn compose_user_wgsl(source: &str) -> Result<String, KernelError> {
    let lookup = |path: &str| {
        if path == USER_FILE {
            Some(source)
        } else {
            kernels::source(path)
        }
    };
    Ok(compose(USER_FILE, &lookup)?.text)
}

/// A user's own WGSL compute entry point, composed as
/// [`compose_user_wgsl`] does and compiled like ddgi's kernels (SPIR-V,
/// GLSL, MSL and its binding reflection), for any [`crate::Backend`].
pub fn compile_user_wgsl(
    source: &str,
    entry: &'static str,
    overrides: &[(&str, f64)],
) -> Result<CompiledKernel, KernelError> {
    let lookup = |path: &str| {
        if path == USER_FILE {
            Some(source)
        } else {
            kernels::source(path)
        }
    };
    let composed = compose(USER_FILE, &lookup)?;
    compile_composed(KernelId::new(USER_FILE, entry), &composed, overrides)
}

/// The name a user's source goes by in include errors.
const USER_FILE: &str = "<user shader>";

/// Parse and validate one composed file (all of its entry points).
pub fn check_file(path: &str) -> Result<(), KernelError> {
    let composed = compose(path, &kernels::source)?;
    parse_and_validate(&composed).map(|_| ())
}

fn parse_and_validate(
    composed: &Composed,
) -> Result<(naga::Module, naga::valid::ModuleInfo), KernelError> {
    let module = naga::front::wgsl::parse_str(&composed.text).map_err(|e| {
        let (line, column) = e.location(&composed.text).map_or((0, 0), |l| {
            (l.line_number as usize, l.line_position as usize)
        });
        let (file, line) = composed.origin(line);
        KernelError::Parse {
            file: file.to_string(),
            line,
            column,
            message: e.message().to_string(),
        }
    })?;
    // pack2x16float needs SHADER_FLOAT16_IN_FLOAT32 (all of Vulkan, GL 4.2+, ES 3.1).
    let capabilities = Capabilities::default() | Capabilities::SHADER_FLOAT16_IN_FLOAT32;
    let info = Validator::new(ValidationFlags::all(), capabilities)
        .validate(&module)
        .map_err(|e| {
            // The last span is the innermost: the statement, not its function.
            let line = e.spans().last().map_or(0, |(span, _)| {
                span.location(&composed.text).line_number as usize
            });
            let (file, line) = composed.origin(line);
            KernelError::Validation {
                file: file.to_string(),
                line,
                message: error_chain(e.as_inner()),
            }
        })?;
    Ok((module, info))
}

fn compile_composed(
    id: KernelId,
    composed: &Composed,
    overrides: &[(&str, f64)],
) -> Result<CompiledKernel, KernelError> {
    let (module, info) = parse_and_validate(composed)?;
    let mut constants = naga::back::PipelineConstants::default();
    for (name, value) in overrides {
        constants.insert(name.to_string(), *value);
    }
    let (module, info) = naga::back::pipeline_constants::process_overrides(
        &module,
        &info,
        Some((naga::ShaderStage::Compute, id.entry)),
        &constants,
    )
    .map_err(|e| KernelError::Override {
        kernel: id.to_string(),
        message: error_chain(&e),
    })?;
    let entry_index = module
        .entry_points
        .iter()
        .position(|ep| ep.name == id.entry && ep.stage == naga::ShaderStage::Compute)
        .ok_or_else(|| KernelError::NoEntryPoint {
            kernel: id.to_string(),
        })?;
    let bindings = reflect_bindings(&module, info.get_entry_point(entry_index));
    let workgroup_size = module.entry_points[entry_index].workgroup_size;
    let targets = translate::all(id, &module, &info, &bindings)?;
    Ok(CompiledKernel {
        id,
        wgsl: composed.text.clone(),
        constants: overrides.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        spirv: targets.spirv,
        glsl: targets.glsl,
        glsl_es: targets.glsl_es,
        msl: targets.msl,
        bindings,
        workgroup_size,
    })
}

fn reflect_bindings(module: &naga::Module, uses: &naga::valid::FunctionInfo) -> Vec<Binding> {
    let mut bindings: Vec<Binding> = module
        .global_variables
        .iter()
        .filter(|(handle, _)| !uses[*handle].is_empty())
        .filter_map(|(_, var)| {
            let rb = var.binding.as_ref()?;
            let kind = match var.space {
                naga::AddressSpace::Uniform => BindingKind::Uniform,
                naga::AddressSpace::Storage { access } => {
                    if access.contains(naga::StorageAccess::STORE) {
                        BindingKind::StorageReadWrite
                    } else {
                        BindingKind::StorageRead
                    }
                }
                _ => return None,
            };
            Some(Binding {
                group: rb.group,
                binding: rb.binding,
                kind,
                min_size: u64::from(module.types[var.ty].inner.size(module.to_ctx())),
                slot: 0,
            })
        })
        .collect();
    bindings.sort_by_key(|b| (b.group, b.binding));
    for i in 0..bindings.len() {
        let group = bindings[i].group;
        bindings[i].slot = bindings[..i].iter().filter(|b| b.group == group).count() as u32;
    }
    bindings
}

/// naga's errors put the useful detail in their `source()` chain.
fn error_chain(e: &dyn std::error::Error) -> String {
    let mut message = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        message.push_str(": ");
        message.push_str(&s.to_string());
        source = s.source();
    }
    message
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A conformance kernel (their table lives in ddgi-conformance).
    fn octahedral(entry: &'static str) -> KernelId {
        let text = include_str!("../../kernels/conform/octahedral.wgsl");
        KernelId::embedded("conform/octahedral.wgsl", entry, text)
    }

    #[test]
    fn every_kernel_compiles_and_reflects() {
        for id in kernels::ALL {
            let k = compile(*id, &[]).unwrap_or_else(|e| panic!("{e}"));
            // blend: a tile per workgroup; budget: one workgroup in all.
            let expected = match id.file {
                "blend.wgsl" => [8, 8, 1],
                "budget.wgsl" => [256, 1, 1],
                _ => [64, 1, 1],
            };
            assert_eq!(k.workgroup_size, expected, "{id}");
            assert!(!k.bindings.is_empty(), "{id}");
            assert_eq!(k.spirv[0], 0x0723_0203, "{id}: SPIR-V magic");
        }
    }

    #[test]
    fn override_sets_the_reflected_workgroup_size() {
        let k = compile(octahedral("encode"), &[("WORKGROUP_SIZE", 128.0)]).unwrap();
        assert_eq!(k.workgroup_size, [128, 1, 1]);
    }

    #[test]
    fn reflection_lists_only_the_bindings_an_entry_point_uses() {
        let encode = compile(octahedral("encode"), &[]).unwrap();
        let kinds: Vec<_> = encode
            .bindings
            .iter()
            .map(|b| (b.binding, b.kind))
            .collect();
        assert_eq!(
            kinds,
            [
                (0, BindingKind::StorageRead),
                (1, BindingKind::StorageReadWrite)
            ]
        );
        let texel = compile(octahedral("texel_direction"), &[]).unwrap();
        assert!(texel
            .bindings
            .iter()
            .any(|b| b.kind == BindingKind::Uniform));
    }

    fn compile_text(text: &'static str) -> KernelError {
        let lookup = |p: &str| match p {
            "user.wgsl" => Some(text),
            other => kernels::source(other),
        };
        let composed = compose("user.wgsl", &lookup).unwrap();
        compile_composed(KernelId::new("user.wgsl", "main"), &composed, &[]).unwrap_err()
    }

    fn origin(err: &KernelError) -> (&str, usize) {
        match err {
            KernelError::Parse { file, line, .. } | KernelError::Validation { file, line, .. } => {
                (file, *line)
            }
            other => panic!("not a located error: {other}"),
        }
    }

    #[test]
    fn syntax_error_names_the_file_and_line() {
        let err = compile_text("// #include \"lib/float.wgsl\"\n\nfn broken( {\n");
        assert_eq!(origin(&err), ("user.wgsl", 3), "{err}");
    }

    #[test]
    fn type_error_after_an_include_names_the_file_and_line() {
        let err = compile_text(
            "// #include \"lib/float.wgsl\"\nfn f() -> u32 {\n    return f32_is_finite(1.0);\n}\n",
        );
        assert_eq!(origin(&err), ("user.wgsl", 3), "{err}");
    }
}

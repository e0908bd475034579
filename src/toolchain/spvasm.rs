//! A small SPIR-V disassembler: the readable, diffable text of the SPIR-V
//! snapshots in kernels/out/ (`<stem>.spvasm`), written without an
//! external tool so the text is the same on every machine.
//!
//! The syntax follows `spirv-dis --raw-id` (ids as `%N`, opcode and enum
//! names from the SPIR-V grammar through the `spirv` crate naga itself
//! uses), but the text is ours, not byte-identical to spirv-dis: floats
//! print as Rust's shortest round-trip form, masks as `A|B` in the
//! grammar's names. Every opcode naga writes for our kernels has its
//! operands decoded (ids, literals, strings, enums); an opcode without a
//! known layout prints its operand words as plain numbers and the line
//! ends in [`UNDECODED`], which a test forbids in the snapshots.

use spirv::Op;
use std::collections::HashMap;
use std::fmt::Write as _;

/// Ends the line of an instruction whose operands were printed as raw words.
pub const UNDECODED: &str = "; operands not decoded";

/// The column a result id's `=` aligns to, as spirv-dis does.
const RESULT_WIDTH: usize = 12;

#[derive(Clone, Copy)]
enum Scalar {
    Int { width: u32, signed: bool },
    Float { width: u32 },
}

/// The disassembly of a SPIR-V module. Malformed input (a bad header, an
/// instruction running past the end) is reported in a comment line, never
/// a panic.
pub fn disassemble(words: &[u32]) -> String {
    let mut out = String::new();
    if words.len() < 5 || words[0] != spirv::MAGIC_NUMBER {
        out.push_str("; not a SPIR-V module (bad magic number or header)\n");
        return out;
    }
    let version = words[1];
    let _ = writeln!(out, "; SPIR-V");
    let _ = writeln!(
        out,
        "; Version: {}.{}",
        (version >> 16) & 0xff,
        (version >> 8) & 0xff
    );
    let _ = writeln!(out, "; Generator: {:#010x}", words[2]);
    let _ = writeln!(out, "; Bound: {}", words[3]);
    let _ = writeln!(out, "; Schema: {}", words[4]);
    let mut state = State::default();
    let mut at = 5;
    while at < words.len() {
        let count = (words[at] >> 16) as usize;
        let opcode = words[at] & 0xffff;
        if count == 0 || at + count > words.len() {
            let _ = writeln!(
                out,
                "; truncated instruction at word {at}: opcode {opcode}, {count} words"
            );
            break;
        }
        state.instruction(opcode, &words[at + 1..at + count], &mut out);
        at += count;
    }
    out
}

#[derive(Default)]
struct State {
    /// Scalar types by id, for the width and kind of constants' literals.
    scalars: HashMap<u32, Scalar>,
    /// The result type of each value, for OpSwitch's literal width.
    value_types: HashMap<u32, u32>,
    /// Extended instruction sets by id (GLSL.std.450's names are decoded).
    ext_sets: HashMap<u32, String>,
}

/// Operand words of one instruction, read front to back.
struct Operands<'a> {
    words: &'a [u32],
    text: String,
}

impl Operands<'_> {
    fn next(&mut self) -> Option<u32> {
        let (first, rest) = self.words.split_first()?;
        self.words = rest;
        Some(*first)
    }

    fn push(&mut self, item: impl std::fmt::Display) {
        let _ = write!(self.text, " {item}");
    }

    fn id(&mut self) -> Option<u32> {
        let id = self.next()?;
        self.push(format_args!("%{id}"));
        Some(id)
    }

    fn ids(&mut self) {
        while self.id().is_some() {}
    }

    fn literal(&mut self) -> Option<u32> {
        let n = self.next()?;
        self.push(n);
        Some(n)
    }

    fn literals(&mut self) {
        while self.literal().is_some() {}
    }

    /// A nul-terminated UTF-8 string packed little-endian into words.
    fn string(&mut self) -> Option<String> {
        let mut bytes = Vec::new();
        loop {
            let word = self.next()?;
            let chunk = word.to_le_bytes();
            if let Some(end) = chunk.iter().position(|b| *b == 0) {
                bytes.extend_from_slice(&chunk[..end]);
                break;
            }
            bytes.extend_from_slice(&chunk);
        }
        let s = String::from_utf8_lossy(&bytes).into_owned();
        self.push(format_args!("{s:?}"));
        Some(s)
    }

    /// An enumerant by its grammar name, or its number if unknown.
    fn named<T: std::fmt::Debug>(&mut self, decode: fn(u32) -> Option<T>) -> Option<u32> {
        let n = self.next()?;
        match decode(n) {
            Some(v) => self.push(format_args!("{v:?}")),
            None => self.push(n),
        }
        Some(n)
    }

    /// A bit mask as `A|B` in the grammar's CamelCase names, `None` for 0.
    fn mask<'n>(&mut self, names: impl Iterator<Item = (&'n str, u32)>) -> Option<u32> {
        let n = self.next()?;
        let mut parts = Vec::new();
        let mut known = 0;
        for (name, bit) in names {
            if bit != 0 && n & bit == bit {
                parts.push(camel_case(name));
                known |= bit;
            }
        }
        if n & !known != 0 {
            parts.push(format!("{:#x}", n & !known));
        }
        if parts.is_empty() {
            parts.push("None".into());
        }
        self.push(parts.join("|"));
        Some(n)
    }

    fn memory_access(&mut self) {
        if let Some(mask) = self.mask(
            spirv::MemoryAccess::all()
                .iter_names()
                .map(|(n, f)| (n, f.bits())),
        ) {
            if mask & spirv::MemoryAccess::ALIGNED.bits() != 0 {
                self.literal();
            }
            self.ids();
        }
    }

    /// A literal of the given scalar type: one word, or two for 64 bits.
    fn typed_literal(&mut self, scalar: Option<Scalar>) {
        let wide = matches!(
            scalar,
            Some(Scalar::Int { width: 64, .. } | Scalar::Float { width: 64 })
        );
        let Some(low) = self.next() else { return };
        let high = if wide { self.next().unwrap_or(0) } else { 0 };
        let bits = u64::from(low) | (u64::from(high) << 32);
        match scalar {
            Some(Scalar::Float { width: 32 }) => {
                let v = f32::from_bits(low);
                self.push(float(v, v.is_finite()));
            }
            Some(Scalar::Float { width: 64 }) => {
                let v = f64::from_bits(bits);
                self.push(float(v, v.is_finite()));
            }
            Some(Scalar::Int {
                width: 32,
                signed: true,
            }) => self.push(low as i32),
            Some(Scalar::Int {
                width: 64,
                signed: true,
            }) => self.push(bits as i64),
            Some(Scalar::Int { .. }) => self.push(bits),
            // Half floats and unknown types: the bits.
            _ => self.push(format_args!("{bits:#x}")),
        }
    }
}

/// A float in Rust's shortest form that reads back to the same bits.
fn float<T: std::fmt::Debug + std::fmt::Display>(v: T, finite: bool) -> String {
    if finite {
        format!("{v:?}")
    } else {
        format!("{v}")
    }
}

/// `DONT_UNROLL` -> `DontUnroll`.
fn camel_case(name: &str) -> String {
    name.split('_')
        .map(|part| {
            let mut chars = part.chars();
            chars.next().map_or(String::new(), |first| {
                first.to_string() + &chars.as_str().to_ascii_lowercase()
            })
        })
        .collect()
}

impl State {
    fn instruction(&mut self, opcode: u32, operands: &[u32], out: &mut String) {
        let op = Op::from_u32(opcode);
        let mut o = Operands {
            words: operands,
            text: String::new(),
        };
        let (result_type, result) = match op {
            Some(op) => self.operands(op, &mut o),
            None => (None, None),
        };
        let decoded = op.is_some_and(has_layout) && o.words.is_empty();
        // Whatever is left (an unknown layout, or trailing words) as numbers.
        o.literals();
        let name = op.map_or_else(|| format!("Op{opcode}"), |op| format!("Op{op:?}"));
        match result {
            Some(r) => {
                let _ = write!(out, "{:>RESULT_WIDTH$} = {name}", format!("%{r}"));
            }
            None => {
                let _ = write!(out, "{:RESULT_WIDTH$}   {name}", "");
            }
        }
        if let Some(t) = result_type {
            let _ = write!(out, " %{t}");
        }
        out.push_str(&o.text);
        if !decoded {
            let _ = write!(out, " {UNDECODED}");
        }
        out.push('\n');
    }

    /// Decode one instruction's operands into `o`; returns its result type
    /// and result id, which print before the opcode and first after it.
    fn operands(&mut self, op: Op, o: &mut Operands) -> (Option<u32>, Option<u32>) {
        if !has_layout(op) {
            return (None, None);
        }
        if typed_ids(op) {
            let (t, r) = (o.next(), o.next());
            if let (Some(t), Some(r)) = (t, r) {
                self.value_types.insert(r, t);
            }
            o.ids();
            return (t, r);
        }
        match op {
            // Mode setting and debug.
            Op::Capability => {
                o.named(spirv::Capability::from_u32);
            }
            Op::Extension | Op::SourceExtension | Op::ModuleProcessed => {
                o.string();
            }
            Op::ExtInstImport | Op::String => {
                let r = o.next();
                if let (Some(r), Some(name)) = (r, o.string()) {
                    self.ext_sets.insert(r, name);
                }
                return (None, r);
            }
            Op::MemoryModel => {
                o.named(spirv::AddressingModel::from_u32);
                o.named(spirv::MemoryModel::from_u32);
            }
            Op::EntryPoint => {
                o.named(spirv::ExecutionModel::from_u32);
                o.id();
                o.string();
                o.ids();
            }
            Op::ExecutionMode => {
                o.id();
                o.named(spirv::ExecutionMode::from_u32);
                o.literals();
            }
            Op::Source => {
                o.named(spirv::SourceLanguage::from_u32);
                o.literal();
                o.id();
                o.string();
            }
            Op::Name => {
                o.id();
                o.string();
            }
            Op::MemberName => {
                o.id();
                o.literal();
                o.string();
            }
            Op::Line => {
                o.id();
                o.literals();
            }
            Op::Decorate => {
                o.id();
                self.decoration(o);
            }
            Op::MemberDecorate => {
                o.id();
                o.literal();
                self.decoration(o);
            }
            // Types.
            Op::TypeVoid | Op::TypeBool | Op::Label => return (None, o.next()),
            Op::TypeInt => {
                let r = o.next();
                let (width, signed) = (o.literal(), o.literal());
                if let (Some(r), Some(width), Some(signed)) = (r, width, signed) {
                    let signed = signed != 0;
                    self.scalars.insert(r, Scalar::Int { width, signed });
                }
                return (None, r);
            }
            Op::TypeFloat => {
                let r = o.next();
                if let (Some(r), Some(width)) = (r, o.literal()) {
                    self.scalars.insert(r, Scalar::Float { width });
                }
                o.literals();
                return (None, r);
            }
            Op::TypeVector | Op::TypeMatrix => {
                let r = o.next();
                o.id();
                o.literal();
                return (None, r);
            }
            Op::TypeArray
            | Op::TypeRuntimeArray
            | Op::TypeStruct
            | Op::TypeFunction
            | Op::TypeSampler
            | Op::TypeSampledImage => {
                let r = o.next();
                o.ids();
                return (None, r);
            }
            Op::TypePointer => {
                let r = o.next();
                o.named(spirv::StorageClass::from_u32);
                o.id();
                return (None, r);
            }
            // Constants, memory, functions.
            Op::Constant | Op::SpecConstant => {
                let (t, r) = (o.next(), o.next());
                self.typed(t, r);
                o.typed_literal(t.and_then(|t| self.scalars.get(&t).copied()));
                return (t, r);
            }
            Op::Variable => {
                let (t, r) = (o.next(), o.next());
                self.typed(t, r);
                o.named(spirv::StorageClass::from_u32);
                o.ids();
                return (t, r);
            }
            Op::Load => {
                let (t, r) = (o.next(), o.next());
                self.typed(t, r);
                o.id();
                o.memory_access();
                return (t, r);
            }
            Op::Store => {
                o.id();
                o.id();
                o.memory_access();
            }
            Op::Function => {
                let (t, r) = (o.next(), o.next());
                self.typed(t, r);
                o.mask(
                    spirv::FunctionControl::all()
                        .iter_names()
                        .map(|(n, f)| (n, f.bits())),
                );
                o.id();
                return (t, r);
            }
            Op::CompositeExtract | Op::ArrayLength => {
                let (t, r) = (o.next(), o.next());
                self.typed(t, r);
                o.id();
                o.literals();
                return (t, r);
            }
            Op::CompositeInsert | Op::VectorShuffle => {
                let (t, r) = (o.next(), o.next());
                self.typed(t, r);
                o.id();
                o.id();
                o.literals();
                return (t, r);
            }
            Op::ExtInst => {
                let (t, r) = (o.next(), o.next());
                self.typed(t, r);
                let set = o.id();
                let glsl = set.and_then(|s| self.ext_sets.get(&s)).map(String::as_str)
                    == Some("GLSL.std.450");
                if glsl {
                    o.named(spirv::GlslStd450Op::from_u32);
                } else {
                    o.literal();
                }
                o.ids();
                return (t, r);
            }
            // Control flow.
            Op::SelectionMerge => {
                o.id();
                o.mask(
                    spirv::SelectionControl::all()
                        .iter_names()
                        .map(|(n, f)| (n, f.bits())),
                );
            }
            Op::LoopMerge => {
                o.id();
                o.id();
                o.mask(
                    spirv::LoopControl::all()
                        .iter_names()
                        .map(|(n, f)| (n, f.bits())),
                );
                o.literals();
            }
            Op::BranchConditional => {
                o.id();
                o.id();
                o.id();
                o.literals();
            }
            Op::Switch => {
                let selector = o.id();
                o.id();
                let scalar = selector
                    .and_then(|s| self.value_types.get(&s))
                    .and_then(|t| self.scalars.get(t))
                    .copied();
                while !o.words.is_empty() {
                    o.typed_literal(scalar);
                    o.id();
                }
            }
            // Everything else with a layout takes ids only (has_layout).
            _ => o.ids(),
        }
        (None, None)
    }

    fn typed(&mut self, t: Option<u32>, r: Option<u32>) {
        if let (Some(t), Some(r)) = (t, r) {
            self.value_types.insert(r, t);
        }
    }

    fn decoration(&mut self, o: &mut Operands) {
        let decoration = o.named(spirv::Decoration::from_u32);
        if decoration == Some(spirv::Decoration::BuiltIn as u32) {
            o.named(spirv::BuiltIn::from_u32);
        } else {
            o.literals();
        }
    }
}

/// Instructions whose operands are a result type, a result id and ids.
fn typed_ids(op: Op) -> bool {
    let n = op as u32;
    // Conversions (less OpGenericCastToPtrExplicit, 123, which takes a
    // storage class), arithmetic, relational and logical, bit, derivative.
    let families = matches!(n, 109..=122 | 124..=152 | 154..=191 | 194..=205 | 207..=215);
    families
        || matches!(
            op,
            Op::Undef
                | Op::ConstantTrue
                | Op::ConstantFalse
                | Op::ConstantComposite
                | Op::ConstantNull
                | Op::SpecConstantTrue
                | Op::SpecConstantFalse
                | Op::SpecConstantComposite
                | Op::FunctionParameter
                | Op::FunctionCall
                | Op::AccessChain
                | Op::InBoundsAccessChain
                | Op::PtrAccessChain
                | Op::CopyObject
                | Op::Transpose
                | Op::CompositeConstruct
                | Op::VectorExtractDynamic
                | Op::VectorInsertDynamic
                | Op::Phi
                | Op::AtomicLoad
                | Op::AtomicExchange
                | Op::AtomicCompareExchange
                | Op::AtomicIIncrement
                | Op::AtomicIDecrement
                | Op::AtomicIAdd
                | Op::AtomicISub
                | Op::AtomicSMin
                | Op::AtomicUMin
                | Op::AtomicSMax
                | Op::AtomicUMax
                | Op::AtomicAnd
                | Op::AtomicOr
                | Op::AtomicXor
        )
}

/// Whether [`State::operands`] knows the instruction's operand layout.
fn has_layout(op: Op) -> bool {
    typed_ids(op)
        || matches!(
            op,
            Op::Nop
                | Op::Capability
                | Op::Extension
                | Op::SourceExtension
                | Op::ModuleProcessed
                | Op::ExtInstImport
                | Op::String
                | Op::MemoryModel
                | Op::EntryPoint
                | Op::ExecutionMode
                | Op::Source
                | Op::Name
                | Op::MemberName
                | Op::Line
                | Op::NoLine
                | Op::Decorate
                | Op::MemberDecorate
                | Op::TypeVoid
                | Op::TypeBool
                | Op::TypeInt
                | Op::TypeFloat
                | Op::TypeVector
                | Op::TypeMatrix
                | Op::TypeArray
                | Op::TypeRuntimeArray
                | Op::TypeStruct
                | Op::TypeFunction
                | Op::TypeSampler
                | Op::TypeSampledImage
                | Op::TypePointer
                | Op::Constant
                | Op::SpecConstant
                | Op::Variable
                | Op::Load
                | Op::Store
                | Op::Function
                | Op::FunctionEnd
                | Op::CompositeExtract
                | Op::CompositeInsert
                | Op::VectorShuffle
                | Op::ArrayLength
                | Op::ExtInst
                | Op::Label
                | Op::SelectionMerge
                | Op::LoopMerge
                | Op::Branch
                | Op::BranchConditional
                | Op::Switch
                | Op::Return
                | Op::ReturnValue
                | Op::Kill
                | Op::Unreachable
                | Op::ControlBarrier
                | Op::MemoryBarrier
                | Op::AtomicStore
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn string_words(s: &str) -> Vec<u32> {
        let mut bytes = s.as_bytes().to_vec();
        bytes.push(0);
        bytes.resize(bytes.len().div_ceil(4) * 4, 0);
        bytes
            .chunks(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect()
    }

    fn inst(op: Op, operands: &[u32]) -> Vec<u32> {
        let mut v = vec![((operands.len() as u32 + 1) << 16) | op as u32];
        v.extend_from_slice(operands);
        v
    }

    #[test]
    fn decodes_types_constants_strings_and_enums() {
        let mut words = vec![spirv::MAGIC_NUMBER, 0x0001_0300, 0x001c_0000, 9, 0];
        words.extend(inst(Op::Capability, &[1]));
        let mut import = vec![1];
        import.extend(string_words("GLSL.std.450"));
        words.extend(inst(Op::ExtInstImport, &import));
        words.extend(inst(Op::TypeFloat, &[2, 32]));
        words.extend(inst(Op::TypeInt, &[3, 32, 1]));
        words.extend(inst(Op::Constant, &[2, 4, 0.5f32.to_bits()]));
        words.extend(inst(Op::Constant, &[3, 5, (-7i32) as u32]));
        words.extend(inst(Op::ExtInst, &[2, 6, 1, 31, 4])); // Sqrt
        words.extend(inst(Op::LoopMerge, &[7, 8, 2]));
        words.extend(inst(Op::Decorate, &[6, 11, 28])); // BuiltIn GlobalInvocationId
        let text = disassemble(&words);
        let body: Vec<&str> = text.lines().skip(5).map(str::trim).collect();
        assert_eq!(
            body,
            [
                "OpCapability Shader",
                "%1 = OpExtInstImport \"GLSL.std.450\"",
                "%2 = OpTypeFloat 32",
                "%3 = OpTypeInt 32 1",
                "%4 = OpConstant %2 0.5",
                "%5 = OpConstant %3 -7",
                "%6 = OpExtInst %2 %1 Sqrt %4",
                "OpLoopMerge %7 %8 DontUnroll",
                "OpDecorate %6 BuiltIn GlobalInvocationId",
            ],
            "{text}"
        );
        assert!(text.starts_with("; SPIR-V\n; Version: 1.3\n"), "{text}");
    }

    #[test]
    fn unknown_layouts_and_truncation_are_marked_not_panics() {
        let mut words = vec![spirv::MAGIC_NUMBER, 0x0001_0300, 0, 4, 0];
        words.extend(inst(Op::ImageFetch, &[1, 2, 3]));
        words.push((5 << 16) | Op::Store as u32);
        let text = disassemble(&words);
        assert!(
            text.contains(&format!("OpImageFetch 1 2 3 {UNDECODED}")),
            "{text}"
        );
        assert!(text.contains("; truncated instruction"), "{text}");
        assert!(disassemble(&[1, 2]).starts_with("; not a SPIR-V module"));
    }
}

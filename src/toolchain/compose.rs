//! Module composition by a small include splicer.
//!
//! A line `// #include "lib/x.wgsl"` is replaced by that file (once per
//! composed kernel, depth first). We chose this over naga_oil because it keeps
//! every identifier as written, so the translated GLSL/MSL snapshots read like
//! the source and diff cleanly, and because a per-line source map gives exact
//! file:line for every naga error. A user's shader imports
//! `lib/irradiance.wgsl` the same way, or pastes [`compose`]'s output.

use super::KernelError;

/// Composed WGSL and, for each of its lines, the file and line it came from.
#[derive(Clone, Debug)]
pub struct Composed {
    pub text: String,
    origins: Vec<(String, usize)>,
}

impl Composed {
    /// The `(file, 1-based line)` of 1-based line `line` of the composed text.
    pub fn origin(&self, line: usize) -> (&str, usize) {
        match line.checked_sub(1).and_then(|i| self.origins.get(i)) {
            Some((file, l)) => (file, *l),
            None => ("<composed>", line),
        }
    }
}

const DIRECTIVE: &str = "// #include ";

/// Compose `path`, looking files up through `lookup` (path -> text).
pub fn compose<'s>(
    path: &str,
    lookup: &dyn Fn(&str) -> Option<&'s str>,
) -> Result<Composed, KernelError> {
    let mut out = Composed {
        text: String::new(),
        origins: Vec::new(),
    };
    let mut included = Vec::new();
    let text = lookup(path).ok_or_else(|| KernelError::UnknownFile(path.to_string()))?;
    splice(path, text, lookup, &mut included, &mut out)?;
    Ok(out)
}

fn splice<'s>(
    path: &str,
    text: &str,
    lookup: &dyn Fn(&str) -> Option<&'s str>,
    included: &mut Vec<String>,
    out: &mut Composed,
) -> Result<(), KernelError> {
    included.push(path.to_string());
    for (index, line) in text.lines().enumerate() {
        let line_number = index + 1;
        if let Some(rest) = line.trim_start().strip_prefix(DIRECTIVE) {
            let target = rest.trim().trim_matches('"');
            if !included.iter().any(|p| p == target) {
                let child = lookup(target).ok_or_else(|| KernelError::Include {
                    file: path.to_string(),
                    line: line_number,
                    target: target.to_string(),
                })?;
                splice(target, child, lookup, included, out)?;
            }
        }
        // Directive lines stay (as comments) so line numbers keep their meaning.
        out.text.push_str(line);
        out.text.push('\n');
        out.origins.push((path.to_string(), line_number));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn files(path: &str) -> Option<&'static str> {
        match path {
            "a.wgsl" => Some("// #include \"b.wgsl\"\n// #include \"c.wgsl\"\nfn a() {}\n"),
            "b.wgsl" => Some("// #include \"c.wgsl\"\nfn b() {}\n"),
            "c.wgsl" => Some("fn c() {}\n"),
            "bad.wgsl" => Some("\n// #include \"missing.wgsl\"\n"),
            _ => None,
        }
    }

    #[test]
    fn includes_each_file_once_depth_first_with_origins() {
        let composed = compose("a.wgsl", &files).unwrap();
        assert_eq!(composed.text.matches("fn c()").count(), 1);
        let c = composed.text.find("fn c()").unwrap();
        let b = composed.text.find("fn b()").unwrap();
        let a = composed.text.find("fn a()").unwrap();
        assert!(c < b && b < a);
        let a_line = composed.text[..a].lines().count() + 1;
        assert_eq!(composed.origin(a_line), ("a.wgsl", 3));
    }

    #[test]
    fn missing_include_names_file_and_line() {
        let err = compose("bad.wgsl", &files).unwrap_err();
        assert_eq!(
            err.to_string(),
            "bad.wgsl:2: cannot include \"missing.wgsl\": no such kernel file"
        );
    }
}

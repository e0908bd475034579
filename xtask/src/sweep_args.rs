//! `cargo xtask bench sweep`'s arguments: --quick, --scene NAME
//! (repeatable, one of SCENES), --time-on all|none|B,..

use ddgi_conformance::Target;

/// The scenes the sweep knows (sweep::run's list).
pub const SCENES: [&str; 3] = ["cornell", "two_rooms", "maze"];

pub struct Options {
    pub quick: bool,
    pub time_on: Vec<Target>,
    pub scenes: Vec<String>,
}

pub fn parse(args: &[&str]) -> Result<Options, String> {
    let mut o = Options {
        quick: false,
        time_on: Target::ALL.to_vec(),
        scenes: Vec::new(),
    };
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        match *flag {
            "--quick" => o.quick = true,
            "--scene" => {
                let name = it.next().ok_or("--scene needs a name")?;
                // An unknown name would leave nothing to sweep, silently.
                if !SCENES.contains(name) {
                    return Err(format!(
                        "--scene {name:?}: must be one of {}",
                        SCENES.join(", ")
                    ));
                }
                o.scenes.push(name.to_string());
            }
            "--time-on" => {
                let list = it.next().ok_or("--time-on needs a value")?;
                o.time_on = match *list {
                    "all" => Target::ALL.to_vec(),
                    "none" => Vec::new(),
                    names => names
                        .split(',')
                        .map(|n| {
                            Target::ALL
                                .iter()
                                .copied()
                                .find(|t| t.name() == n)
                                .ok_or_else(|| {
                                    let all: Vec<_> = Target::ALL.iter().map(|t| t.name()).collect();
                                    format!("--time-on {list:?}: unknown backend {n:?}: one of all, none or {}", all.join(", "))
                                })
                        })
                        .collect::<Result<_, _>>()?,
                };
            }
            other => return Err(format!("unknown option {other:?}")),
        }
    }
    Ok(o)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_scene_names_and_backends_are_refused() {
        assert_eq!(
            parse(&["--scene", "cornel"]).err(),
            Some("--scene \"cornel\": must be one of cornell, two_rooms, maze".into())
        );
        assert_eq!(
            parse(&["--scene", "maze"]).map(|o| o.scenes).ok(),
            Some(vec!["maze".into()])
        );
        let e = parse(&["--time-on", "a,,b"]).err().unwrap_or_default();
        assert!(
            e.starts_with("--time-on \"a,,b\": unknown backend \"a\": one of all, none or "),
            "{e}"
        );
        assert_eq!(
            parse(&["--quick", "--frobnicate"]).err(),
            Some("unknown option \"--frobnicate\"".into())
        );
    }
}

//! `cargo xtask bench sweep`'s arguments: --quick, --scene NAME
//! (repeatable, one of SCENES), --time-on all|none|B,..

use clap::Args;
use ddgi_targets::Target;

/// The scenes the sweep knows (sweep::run's list).
pub const SCENES: [&str; 3] = ["cornell", "two_rooms", "maze"];

#[derive(Args, Debug)]
#[command(args_override_self = true)]
pub struct SweepArgs {
    /// Fewer configurations and truth paths: a smoke run
    #[arg(long)]
    pub quick: bool,
    /// Time on these backends: all, none, or a comma-separated list of backend names
    #[arg(long, value_name = "all|none|B,..", default_value = "all", value_parser = time_on)]
    pub time_on: Backends,
    /// Only this scene (repeatable): cornell, two_rooms or maze [default: all three]
    #[arg(long = "scene", value_name = "NAME", value_parser = scene)]
    pub scenes: Vec<String>,
}

/// The backends `--time-on` names.
#[derive(Clone, Debug)]
pub struct Backends(pub Vec<Target>);

fn scene(name: &str) -> Result<String, String> {
    // An unknown name would leave nothing to sweep, silently.
    if SCENES.contains(&name) {
        Ok(name.to_string())
    } else {
        Err(format!(
            "--scene {name:?}: must be one of {}",
            SCENES.join(", ")
        ))
    }
}

fn time_on(list: &str) -> Result<Backends, String> {
    Ok(Backends(match list {
        "all" => Target::ALL.to_vec(),
        "none" => Vec::new(),
        names => names
            .split(',')
            .map(|n| {
                Target::from_name(n).ok_or_else(|| {
                    let all: Vec<_> = Target::ALL.iter().map(|t| t.name()).collect();
                    format!(
                        "--time-on {list:?}: unknown backend {n:?}: one of all, none or {}",
                        all.join(", ")
                    )
                })
            })
            .collect::<Result<_, _>>()?,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Result<SweepArgs, String> {
        crate::args::parse_flags("sweep", args)
    }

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
        let e = parse(&["--quick", "--frobnicate"])
            .err()
            .unwrap_or_default();
        assert!(e.contains("unexpected argument '--frobnicate'"), "{e}");
    }

    #[test]
    fn defaults_time_on_every_backend_and_the_last_time_on_wins() {
        let o = parse(&[]).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(o.time_on.0, Target::ALL.to_vec());
        assert!(!o.quick && o.scenes.is_empty());
        let o = parse(&["--time-on", "all", "--time-on", "none"]).unwrap_or_else(|e| panic!("{e}"));
        assert!(o.time_on.0.is_empty());
    }
}
